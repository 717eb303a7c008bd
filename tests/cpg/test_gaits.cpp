#include "neurohex/cpg/gait.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "neurohex/core/error.hpp"
#include "neurohex/cpg/gait_analysis.hpp"

namespace neurohex::cpg {
namespace {

constexpr long long kSteps = 3000;

std::size_t idx(Leg leg) {
  return static_cast<std::size_t>(leg_index(leg));
}

/// Circular distance of two phases (fractions of a period), in [0, 0.5].
double phase_distance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 1.0);
  return std::min(d, 1.0 - d);
}

/// Circular mean of phases.
double mean_phase(std::initializer_list<double> phases) {
  double s = 0.0;
  double c = 0.0;
  for (const double p : phases) {
    s += std::sin(2.0 * M_PI * p);
    c += std::cos(2.0 * M_PI * p);
  }
  const double m = std::atan2(s, c) / (2.0 * M_PI);
  return m < 0.0 ? m + 1.0 : m;
}

TEST(Gaits, PresetsHaveTheSpecMiAndNames) {
  EXPECT_EQ(gait_mi(Gait::Wave), 0.04);
  EXPECT_EQ(gait_mi(Gait::Tetrapod), 0.06);
  EXPECT_EQ(gait_mi(Gait::Caterpillar), 0.09);
  EXPECT_EQ(gait_mi(Gait::Tripod), 0.18);
  for (const auto& [gait, name] : enum_names(Gait{})) EXPECT_EQ(parse_gait(name), gait);
}

TEST(Gaits, UnknownNameListsTheValidOnes) {
  try {
    parse_gait("gallop");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gallop"), std::string::npos);
    EXPECT_NE(what.find("wave, tetrapod, caterpillar, tripod"), std::string::npos);
  }
  EXPECT_THROW(require_valid_mi("cli", "--mi", 0.51), InputError);
  EXPECT_THROW(require_valid_mi("cli", "--mi", -0.01), InputError);
  EXPECT_NO_THROW(require_valid_mi("cli", "--mi", 0.5));
}

TEST(Gaits, CaterpillarMovesTheLegsOfEachPairTogether) {
  const GaitMetrics m = measure_gait(CpgParams{}, gait_mi(Gait::Caterpillar), kSteps);
  for (const auto& [r, l] : {std::pair{Leg::R1, Leg::L1}, {Leg::R2, Leg::L2}, {Leg::R3, Leg::L3}}) {
    EXPECT_LE(phase_distance(m.phase[idx(r)], m.phase[idx(l)]), 0.08)
        << leg_name(r) << "/" << leg_name(l);
  }
}

TEST(Gaits, TripodMovesTwoGroupsInAntiphase) {
  const GaitMetrics m = measure_gait(CpgParams{}, gait_mi(Gait::Tripod), kSteps);
  const auto& ph = m.phase;
  const std::array<Leg, 3> a{Leg::R1, Leg::L2, Leg::R3};
  const std::array<Leg, 3> b{Leg::L1, Leg::R2, Leg::L3};
  for (const auto& group : {a, b}) {
    for (const Leg x : group) {
      for (const Leg y : group) {
        EXPECT_LE(phase_distance(ph[idx(x)], ph[idx(y)]), 0.2) << leg_name(x) << leg_name(y);
      }
    }
  }
  const double mean_a = mean_phase({ph[idx(a[0])], ph[idx(a[1])], ph[idx(a[2])]});
  const double mean_b = mean_phase({ph[idx(b[0])], ph[idx(b[1])], ph[idx(b[2])]});
  EXPECT_GE(phase_distance(mean_a, mean_b), 0.38);
}

TEST(Gaits, WaveHasAtMostTwoLegsInSwing) {
  const GaitMetrics m = measure_gait(CpgParams{}, gait_mi(Gait::Wave), kSteps);
  EXPECT_LE(m.max_swing_legs, 2);
  EXPECT_GE(m.max_swing_legs, 1);
}

// The swing is the PCPG rise: ≈ 16 % of the period for every MI (duty factor ≈ 0.84).
class SwingFraction : public ::testing::TestWithParam<double> {};

TEST_P(SwingFraction, IsAboutSixteenPercentForEveryLeg) {
  const GaitMetrics m = measure_gait(CpgParams{}, GetParam(), kSteps);
  for (const Leg leg : kAllLegs) {
    EXPECT_NEAR(1.0 - m.duty_factor[idx(leg)], 0.16, 0.03) << leg_name(leg);
  }
}

INSTANTIATE_TEST_SUITE_P(Mi, SwingFraction,
                         ::testing::Values(0.02, 0.04, 0.06, 0.07, 0.09, 0.12, 0.14, 0.18));

TEST(Gaits, FootfallOrderStartsWithR1AndListsEveryLegOnce) {
  for (const auto& [gait, name] : enum_names(Gait{})) {
    const GaitMetrics m = measure_gait(CpgParams{}, gait_mi(gait), kSteps);
    EXPECT_EQ(m.footfall_order[0], Leg::R1) << name;
    std::array<int, kLegCount> seen{};
    for (const Leg leg : m.footfall_order) ++seen[idx(leg)];
    for (const int s : seen) EXPECT_EQ(s, 1) << name;
  }
}

}  // namespace
}  // namespace neurohex::cpg
