#include "neurohex/robot.hpp"

#include <fmt/format.h>

#include "neurohex/core/validate.hpp"

namespace neurohex {

namespace {
constexpr std::array<std::string_view, kLegCount> kLegNames = {"R1", "R2", "R3", "L1", "L2", "L3"};
constexpr std::array<std::string_view, kJointsPerLeg> kJointNames = {"TC", "CTr", "FTi"};

// Mechanical bounds of the joint limits (degrees): a hinge's range beyond a half turn either
// way (FTi) or a quarter turn (the others) is not a robot these params describe; the least
// width keeps MuJoCo's compiler from refusing a range of zero width with text about the
// generated MJCF instead of the key.
constexpr double kQuarterTurnDeg = 90.0;
constexpr double kHalfTurnDeg = 180.0;
constexpr double kMinRangeWidthDeg = 0.1;

void require_range(std::string_view where, std::string_view key, const std::array<double, 2>& r,
                   double bound) {
  require_in(where, fmt::format("{}[0]", key), r[0], -bound, bound);
  require_in(where, fmt::format("{}[1]", key), r[1], r[0] + kMinRangeWidthDeg, bound);
}
}  // namespace

std::string_view leg_name(Leg leg) {
  return kLegNames[static_cast<std::size_t>(leg)];
}

std::string_view leg_joint_name(LegJoint joint) {
  return kJointNames[static_cast<std::size_t>(joint)];
}

std::string joint_name(int index) {
  if (index == kBackboneJoint) return "BJ";
  const auto leg = static_cast<Leg>(index / kJointsPerLeg);
  const auto joint = static_cast<LegJoint>(index % kJointsPerLeg);
  return std::string(leg_name(leg)) + "." + std::string(leg_joint_name(joint));
}

bool parse_leg(std::string_view name, Leg& leg) {
  for (int i = 0; i < kLegCount; ++i) {
    if (kLegNames[static_cast<std::size_t>(i)] == name) {
      leg = static_cast<Leg>(i);
      return true;
    }
  }
  return false;
}

const std::array<double, 2>& JointLimits::of_joint(int index) const {
  if (index == kBackboneJoint) return bj_deg;
  const auto leg = static_cast<Leg>(index / kJointsPerLeg);
  switch (static_cast<LegJoint>(index % kJointsPerLeg)) {
    case LegJoint::TC:
      return is_middle(leg) ? tc_middle_deg : tc_deg;
    case LegJoint::CTr:
      return ctr_deg;
    case LegJoint::FTi:
      break;
  }
  return fti_deg;
}

void JointLimits::validate(std::string_view where) const {
  require_range(where, "tc_deg", tc_deg, kQuarterTurnDeg);
  require_range(where, "tc_middle_deg", tc_middle_deg, kQuarterTurnDeg);
  require_range(where, "ctr_deg", ctr_deg, kQuarterTurnDeg);
  require_range(where, "fti_deg", fti_deg, kHalfTurnDeg);
  require_range(where, "bj_deg", bj_deg, kQuarterTurnDeg);
}

}  // namespace neurohex
