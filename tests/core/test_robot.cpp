#include "neurohex/robot.hpp"

#include <gtest/gtest.h>

#include <set>

namespace neurohex {
namespace {

TEST(Robot, JointNamesAreUniqueAndOrdered) {
  std::set<std::string> names;
  for (int i = 0; i < kJointCount; ++i) names.insert(joint_name(i));
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kJointCount));
  EXPECT_EQ(joint_name(joint_index(Leg::R1, LegJoint::TC)), "R1.TC");
  EXPECT_EQ(joint_name(joint_index(Leg::L3, LegJoint::FTi)), "L3.FTi");
  EXPECT_EQ(joint_name(kBackboneJoint), "BJ");
}

TEST(Robot, ParseLegRoundTrips) {
  for (const Leg leg : kAllLegs) {
    Leg parsed{};
    ASSERT_TRUE(parse_leg(leg_name(leg), parsed));
    EXPECT_EQ(parsed, leg);
  }
  Leg unused{};
  EXPECT_FALSE(parse_leg("R4", unused));
}

TEST(Robot, LegClassification) {
  EXPECT_TRUE(is_front(Leg::L1));
  EXPECT_TRUE(is_middle(Leg::R2));
  EXPECT_TRUE(is_hind(Leg::L3));
  EXPECT_TRUE(is_left(Leg::L2));
  EXPECT_FALSE(is_left(Leg::R3));
}

}  // namespace
}  // namespace neurohex
