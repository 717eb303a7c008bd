#include "neurohex/robot.hpp"

namespace neurohex {

namespace {
constexpr std::array<std::string_view, kLegCount> kLegNames = {"R1", "R2", "R3", "L1", "L2", "L3"};
constexpr std::array<std::string_view, kJointsPerLeg> kJointNames = {"TC", "CTr", "FTi"};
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

}  // namespace neurohex
