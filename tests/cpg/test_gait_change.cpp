#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "neurohex/cpg/cpg.hpp"

namespace neurohex::cpg {
namespace {

constexpr int kBefore = 1000;     // steps in the first gait (steady)
constexpr int kAfter = 1500;      // steps after the change (transition + new steady state)
constexpr int kSteadySkip = 700;  // start-up transient excluded from the steady reference
/// Numerical tolerance (radians, 0.05°) for the discrete phase sampling at intermediate MIs:
/// the measured excess with the default slew was ≤ 0.004°; an instant switch exceeds by 6°.
constexpr double kTolerance = 0.05 * std::numbers::pi / 180.0;

/// Joint kinds compared: TC, CTr, FTi, BJ.
int kind(int j) {
  return j == kBackboneJoint ? 3 : j % kJointsPerLeg;
}

/// Largest one-step jump per joint kind from step `from` on, walking `a` and switching to `b`
/// at step kBefore.
std::array<double, 4> max_jumps(const CpgParams& params, double a, double b, int from) {
  Cpg cpg(params, a);
  CpgInput in;
  in.mi = a;
  std::array<double, 4> worst{};
  MotorCommand previous;
  for (int t = 0; t < kBefore + kAfter; ++t) {
    if (t == kBefore) in.mi = b;
    const MotorCommand& c = cpg.step(in).command;
    if (t > from) {
      for (int j = 0; j < kJointCount; ++j) {
        const auto k = static_cast<std::size_t>(kind(j));
        const auto i = static_cast<std::size_t>(j);
        worst[k] = std::max(worst[k], std::abs(c.target_rad[i] - previous.target_rad[i]));
      }
    }
    previous = c;
  }
  return worst;
}

/// Largest excess of a gait change's jumps over the steady jumps of either gait.
double worst_excess(const CpgParams& params, double a, double b) {
  const auto steady_a = max_jumps(params, a, a, kSteadySkip);
  const auto steady_b = max_jumps(params, b, b, kSteadySkip);
  const auto change = max_jumps(params, a, b, kBefore - 1);
  double excess = 0.0;
  for (std::size_t k = 0; k < change.size(); ++k) {
    excess = std::max(excess, change[k] - std::max(steady_a[k], steady_b[k]));
  }
  return excess;
}

TEST(GaitChange, NoJumpLargerThanInSteadyWalkingOfEitherGait) {
  const CpgParams params;
  for (const auto& [ga, na] : enum_names(Gait{})) {
    for (const auto& [gb, nb] : enum_names(Gait{})) {
      if (ga == gb) continue;
      EXPECT_LE(worst_excess(params, gait_mi(ga), gait_mi(gb)), kTolerance) << na << " → " << nb;
    }
  }
}

// The test can fail: switching MI at once (no slew) makes the TC jump ≈ 6° too far.
TEST(GaitChange, AnInstantSwitchIsNotSmooth) {
  CpgParams params;
  params.mi_slew_per_step = 0.0;
  EXPECT_GT(worst_excess(params, gait_mi(Gait::Wave), gait_mi(Gait::Tripod)), kTolerance);
}

TEST(GaitChange, EffectiveMiFollowsAtTheSlewRate) {
  const CpgParams params;
  Cpg cpg(params, 0.04);
  CpgInput in;
  in.mi = 0.18;
  const double first = cpg.step(in).mi;
  EXPECT_NEAR(first, 0.04 + params.mi_slew_per_step, 1e-12);
  double mi = first;
  for (int t = 0; t < 1000; ++t) mi = cpg.step(in).mi;
  EXPECT_EQ(mi, 0.18);
}

}  // namespace
}  // namespace neurohex::cpg
