#include "neurohex/robot.hpp"

#include <gtest/gtest.h>

#include <set>

#include "neurohex/core/error.hpp"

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

TEST(Robot, JointLimitsOfEveryJoint) {
  const JointLimits l;
  EXPECT_EQ(l.of_joint(joint_index(Leg::R1, LegJoint::TC)), l.tc_deg);
  EXPECT_EQ(l.of_joint(joint_index(Leg::L2, LegJoint::TC)), l.tc_middle_deg);
  EXPECT_EQ(l.of_joint(joint_index(Leg::R3, LegJoint::CTr)), l.ctr_deg);
  EXPECT_EQ(l.of_joint(joint_index(Leg::L1, LegJoint::FTi)), l.fti_deg);
  EXPECT_EQ(l.of_joint(kBackboneJoint), l.bj_deg);
}

TEST(Robot, JointLimitsValidateNamesTheKey) {
  JointLimits l;
  EXPECT_NO_THROW(l.validate("limits"));
  l.ctr_deg = {10.0, 10.05};  // narrower than 0.1°
  EXPECT_THROW(l.validate("limits"), InputError);
  l = {};
  l.fti_deg = {-200.0, -20.0};
  try {
    l.validate("limits");
    FAIL() << "FTi beyond a half turn was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("limits: fti_deg[0] = -200"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace neurohex
