#include "neurohex/cpg/heading_keeper.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "neurohex/core/error.hpp"
#include "neurohex/cpg/cpg.hpp"

namespace neurohex::cpg {
namespace {

constexpr double kNoTarget = std::numeric_limits<double>::quiet_NaN();

TEST(HeadingKeeper, LatchesTheFirstYawAndSteersBackTowardIt) {
  const HeadingKeeperParams p;
  HeadingKeeperState s;
  const Steering first = keep_heading(p, 0.3, kNoTarget, {}, s);
  EXPECT_EQ(first.i3, -1.0);
  EXPECT_EQ(first.i4, -1.0);
  // Turned right (yaw fell): must turn left → raise I3 (left), I4 stays clipped at −1.
  const Steering right = keep_heading(p, 0.3 - 0.1, kNoTarget, {}, s);
  EXPECT_NEAR(right.i3, -1.0 + 4.5 * 0.1, 1e-12);
  EXPECT_EQ(right.i4, -1.0);
  const Steering left = keep_heading(p, 0.3 + 0.1, kNoTarget, {}, s);
  EXPECT_EQ(left.i3, -1.0);
  EXPECT_NEAR(left.i4, -1.0 + 4.5 * 0.1, 1e-12);
  const Steering far = keep_heading(p, 0.3 - 2.0, kNoTarget, {}, s);
  EXPECT_EQ(far.i3, 1.0);
}

TEST(HeadingKeeper, WrapsTheErrorAndCanBeTurnedOff) {
  HeadingKeeperParams p;
  HeadingKeeperState s;
  // Target just below +π, yaw just above −π: the error is small, not ≈ 2π.
  const Steering w = keep_heading(p, -std::numbers::pi + 0.05, std::numbers::pi - 0.05, {}, s);
  EXPECT_NEAR(w.i4, -1.0 + 4.5 * 0.1, 1e-9);
  p.enabled = false;
  const Steering off = keep_heading(p, 1.0, 0.0, {-0.7, -0.2}, s);
  EXPECT_EQ(off.i3, -0.7);
  EXPECT_EQ(off.i4, -0.2);
}

TEST(HeadingKeeper, IntegralTermAccumulatesTheErrorAndIsBounded) {
  HeadingKeeperParams p;
  p.gain = 1.0;
  p.integral_gain = 0.01;
  HeadingKeeperState s;
  keep_heading(p, 0.0, kNoTarget, {}, s);  // latches target 0
  Steering st;
  for (int t = 1; t <= 10; ++t) st = keep_heading(p, -0.05, kNoTarget, {}, s);
  EXPECT_NEAR(st.i3, -1.0 + 1.0 * 0.05 + 0.01 * 10 * 0.05, 1e-12) << "P + I·Σe";
  for (int t = 0; t < 100000; ++t) keep_heading(p, -0.5, kNoTarget, {}, s);
  EXPECT_LE(p.integral_gain * s.integral_rad, 2.0 + 1e-12) << "anti-wind-up";
  // Back on target: the bounded integral unwinds within ~2/(I·e) steps, not forever.
  int steps = 0;
  while (keep_heading(p, 0.1, kNoTarget, {}, s).i3 > -1.0 && steps < 100000) ++steps;
  EXPECT_LT(steps, 2.0 / (0.01 * 0.1) + 10);
}

TEST(HeadingKeeper, ZeroIntegralGainIsTheSpecKeeperAndBadGainsAreRefused) {
  HeadingKeeperParams p;
  HeadingKeeperState s;
  keep_heading(p, 0.0, kNoTarget, {}, s);
  for (int t = 0; t < 50; ++t) keep_heading(p, -0.1, kNoTarget, {}, s);
  EXPECT_NEAR(keep_heading(p, -0.1, kNoTarget, {}, s).i3, -1.0 + 4.5 * 0.1, 1e-12);
  p.integral_gain = -0.1;
  EXPECT_THROW(p.validate("heading"), InputError);
  p.integral_gain = 2.0;
  EXPECT_THROW(p.validate("heading"), InputError);
}

/// Peak-to-peak of a leg's TC and FTi signals in steady walking at a constant yaw error.
std::pair<double, double> spans(double yaw, Leg leg) {
  CpgParams params;
  params.heading.tetrapod = HeadingGains{};  // the model's P keeper (4.5)
  Cpg cpg(params, 0.06);
  CpgInput in;
  in.mi = 0.06;
  in.heading_target_rad = 0.0;
  in.yaw_rad = yaw;
  std::array<double, 2> lo{1e9, 1e9};
  std::array<double, 2> hi{-1e9, -1e9};
  const auto i = static_cast<std::size_t>(leg_index(leg));
  for (int t = 0; t < 600; ++t) {
    const LegSignals& s = cpg.step(in).legs[i];
    if (t > 300) {
      lo = {std::min(lo[0], s.tc), std::min(lo[1], s.fti)};
      hi = {std::max(hi[0], s.tc), std::max(hi[1], s.fti)};
    }
  }
  return {hi[0] - lo[0], hi[1] - lo[1]};
}

// Robot turned right (yaw below target): the left side's FTi swing scales with −I3 at once;
// its TC swing shrinks only once I3 nears 0 (the VRN saturates: e ≳ 0.15 rad); the right side
// is unchanged.
TEST(HeadingKeeper, SlowsTheSideItSteersToward) {
  const auto straight_left = spans(0.0, Leg::L3);
  const auto small_left = spans(-0.1, Leg::L3);
  const auto large_left = spans(-0.2, Leg::L3);
  EXPECT_NEAR(small_left.second, straight_left.second * (1.0 - 4.5 * 0.1), 1e-9);
  EXPECT_LT(large_left.first, 0.8 * straight_left.first);
  EXPECT_EQ(spans(-0.2, Leg::R3), spans(0.0, Leg::R3));
}

TEST(HeadingSchedule, EachGaitHasItsGainsAndAnMiUsesTheNearestPreset) {
  const HeadingSchedule h;
  EXPECT_EQ(h.at_mi(gait_mi(Gait::Wave)).gain, 4.5);
  EXPECT_EQ(h.at_mi(gait_mi(Gait::Caterpillar)).gain, 4.5);
  EXPECT_EQ(h.at_mi(gait_mi(Gait::Caterpillar)).integral_gain, 0.0);
  EXPECT_EQ(h.at_mi(gait_mi(Gait::Tetrapod)).gain, 1.0) << "tetrapod: the PI keeper";
  EXPECT_EQ(h.at_mi(gait_mi(Gait::Tetrapod)).integral_gain, 0.005);
  EXPECT_EQ(h.at_mi(0.065).integral_gain, 0.005) << "0.065 is nearest tetrapod (0.06)";
  EXPECT_EQ(h.at_mi(0.08).integral_gain, 0.0) << "0.08 is nearest caterpillar (0.09)";
  HeadingSchedule off = h;
  off.enabled = false;
  EXPECT_FALSE(off.at_mi(0.06).enabled);
}

TEST(HeadingSchedule, TheCpgSteersWithTheGainsOfItsGait) {
  for (const auto& [mi, gain] : {std::pair{0.06, 1.0}, std::pair{0.09, 4.5}}) {
    Cpg cpg(CpgParams{}, mi);
    CpgInput in;
    in.mi = mi;
    in.heading_target_rad = 0.0;
    in.yaw_rad = -0.1;  // turned right: raise I3
    const double i3 = cpg.step(in).steering.i3;
    const double integral = mi == 0.06 ? 0.005 * 0.1 : 0.0;
    EXPECT_NEAR(i3, -1.0 + gain * 0.1 + integral, 1e-12) << "MI " << mi;
  }
}

TEST(HeadingSchedule, ABadGainNamesItsGait) {
  HeadingSchedule h;
  h.caterpillar.integral_gain = 3.0;
  try {
    h.validate("cpg.heading");
    FAIL() << "accepted integral_gain 3";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cpg.heading.caterpillar"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace neurohex::cpg
