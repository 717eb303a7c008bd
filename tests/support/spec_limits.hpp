#pragma once
/// @file spec_limits.hpp
/// The joint limits of model.md §1, written here independently of the library's JointLimits
/// defaults, for tests that check that nothing ever commands a joint outside them.
#include <numbers>
#include <utility>

#include "neurohex/robot.hpp"

namespace neurohex::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;

/// [lo, hi] of joint `j` (robot.hpp order) in radians.
inline std::pair<double, double> spec_limit(int j) {
  if (j == kBackboneJoint) return {-45.0 * kDeg, 45.0 * kDeg};
  const Leg leg = static_cast<Leg>(j / kJointsPerLeg);
  switch (static_cast<LegJoint>(j % kJointsPerLeg)) {
    case LegJoint::TC:
      return is_middle(leg) ? std::pair{-60.0 * kDeg, 60.0 * kDeg}
                            : std::pair{-70.0 * kDeg, 70.0 * kDeg};
    case LegJoint::CTr:
      return {-75.0 * kDeg, 75.0 * kDeg};
    case LegJoint::FTi:
      return {-130.0 * kDeg, -20.0 * kDeg};
  }
  return {0.0, 0.0};
}

/// True when every target is finite and inside its model limit.
inline bool within_spec_limits(const MotorCommand& command) {
  constexpr double kSlack = 1e-12;
  for (int j = 0; j < kJointCount; ++j) {
    const auto [lo, hi] = spec_limit(j);
    const double v = command.target_rad[static_cast<std::size_t>(j)];
    if (!(v >= lo - kSlack && v <= hi + kSlack)) return false;
  }
  return true;
}

}  // namespace neurohex::testing
