#include "neurohex/cpg/so2_oscillator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "neurohex/cpg/gait_analysis.hpp"

namespace neurohex::cpg {
namespace {

struct PeriodCase {
  double mi;
  double period;  // model.md §2.1 table (0.07, 0.12)
};

class OscillatorPeriod : public ::testing::TestWithParam<PeriodCase> {};

TEST_P(OscillatorPeriod, MatchesSpecWithinOneStep) {
  const PeriodCase c = GetParam();
  const GaitMetrics m = measure_gait(CpgParams{}, c.mi, 3000);
  EXPECT_GE(m.cycles, 20);
  EXPECT_NEAR(m.period_steps, c.period, 1.0) << "MI " << c.mi;
  EXPECT_NEAR(m.frequency_hz, 27.0 / c.period, 27.0 / c.period * 0.05);
}

INSTANTIATE_TEST_SUITE_P(Spec, OscillatorPeriod,
                         ::testing::Values(PeriodCase{0.02, 106.6}, PeriodCase{0.04, 75.3},
                                           PeriodCase{0.06, 60.2}, PeriodCase{0.07, 55.1},
                                           PeriodCase{0.09, 47.4}, PeriodCase{0.12, 39.6},
                                           PeriodCase{0.14, 35.9}, PeriodCase{0.18, 30.4}));

TEST(Oscillator, StartsAtInitialOutputAndFollowsTheEquations) {
  const So2Params p;
  So2State s = make_so2_state(p);
  EXPECT_EQ(s.output[0], 0.1);
  EXPECT_EQ(s.output[1], 0.1);
  so2_step(p, 0.05, s);
  EXPECT_DOUBLE_EQ(s.output[0], std::tanh(1.4 * 0.1 + 0.23 * 0.1));
  EXPECT_DOUBLE_EQ(s.output[1], std::tanh(1.4 * 0.1 - 0.23 * 0.1));
}

TEST(Oscillator, PeriodFallsAsMiGrows) {
  double previous = 1e9;
  for (const double mi : {0.01, 0.03, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5}) {
    const double period = measure_gait(CpgParams{}, mi, 2000).period_steps;
    EXPECT_LT(period, previous) << "MI " << mi;
    previous = period;
  }
}

}  // namespace
}  // namespace neurohex::cpg
