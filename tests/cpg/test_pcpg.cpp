#include "neurohex/cpg/pcpg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace neurohex::cpg {
namespace {

// A pure sine with a known period drives the post-processing; the step neuron is up while
// sin ≥ 0.85, i.e. for a known fraction of the period.
TEST(Pcpg, MakesAnAsymmetricSawtoothFromTheStepNeuron) {
  const PcpgParams p;
  PcpgState s = make_pcpg_state(p);
  constexpr int kPeriod = 100;
  int up_steps = 0;
  int rising = 0;
  int falling = 0;
  double previous = -1.0;
  for (int t = 0; t < 10 * kPeriod; ++t) {
    const double o = std::sin(2.0 * std::numbers::pi * t / kPeriod);
    const double out = pcpg_step(p, o, s);
    ASSERT_GE(out, -1.0);
    ASSERT_LE(out, 1.0);
    if (t >= 5 * kPeriod) {
      up_steps += s.up ? 1 : 0;
      rising += out > previous ? 1 : 0;
      falling += out < previous ? 1 : 0;
    }
    previous = out;
  }
  // sin ≥ 0.85 for a fraction 0.5 − asin(0.85)/π of the period, twice that over two.
  const double expected_up = 1.0 - 2.0 * std::asin(0.85) / std::numbers::pi;
  EXPECT_NEAR(up_steps / 500.0, expected_up / 2.0, 0.02);
  EXPECT_NEAR(rising / 500.0, expected_up / 2.0, 0.03);
  EXPECT_GT(falling, 3 * rising);
}

TEST(Pcpg, RampEndsAtPlusOneAndMinusOneInSteadyState) {
  const PcpgParams p;
  PcpgState s = make_pcpg_state(p);
  double max_out = -2.0;
  double min_out = 2.0;
  for (int t = 0; t < 1000; ++t) {
    const double out = pcpg_step(p, std::sin(2.0 * std::numbers::pi * t / 60.0), s);
    if (t > 300) {
      max_out = std::max(max_out, out);
      min_out = std::min(min_out, out);
    }
  }
  EXPECT_DOUBLE_EQ(max_out, 1.0);
  EXPECT_DOUBLE_EQ(min_out, -1.0);
}

}  // namespace
}  // namespace neurohex::cpg
