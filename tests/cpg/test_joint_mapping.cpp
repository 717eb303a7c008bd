#include "neurohex/cpg/joint_mapping.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace neurohex::cpg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::array<LegSignals, kLegCount> all_legs(double tc, double ctr, double fti) {
  std::array<LegSignals, kLegCount> legs{};
  for (auto& s : legs) {
    s.tc = tc;
    s.ctr = ctr;
    s.fti = fti;
  }
  return legs;
}

double target(const MotorCommand& c, Leg leg, LegJoint joint) {
  return c.target_rad[static_cast<std::size_t>(joint_index(leg, joint))];
}

TEST(JointMapping, NetworkEndsMapToTheWalkingRanges) {
  const JointMapParams p;
  const std::array<LegOffsets, kLegCount> none{};
  const MotorCommand low = map_to_joints(p, all_legs(-0.91, -1.0, -1.0), none, {}, {});
  const MotorCommand high = map_to_joints(p, all_legs(0.91, 0.96, 1.0), none, {}, {});
  EXPECT_NEAR(target(low, Leg::R1, LegJoint::TC), 0.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(high, Leg::L1, LegJoint::TC), 50.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(low, Leg::R2, LegJoint::TC), -30.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(high, Leg::L3, LegJoint::TC), -10.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(low, Leg::R3, LegJoint::CTr), 45.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(high, Leg::R3, LegJoint::CTr), 75.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(low, Leg::L2, LegJoint::FTi), -130.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(high, Leg::L2, LegJoint::FTi), -120.0 * kDeg, 1e-12);
  EXPECT_NEAR(low.target_rad[kBackboneJoint], -0.05 * 45.0 * kDeg, 1e-12);
}

TEST(JointMapping, ClipsSignalsToTheirNetworkRangeBeforeMapping) {
  const JointMapParams p;
  const std::array<LegOffsets, kLegCount> none{};
  const MotorCommand big = map_to_joints(p, all_legs(3.0, 1.5, 1.5), none, {}, {});
  const MotorCommand edge = map_to_joints(p, all_legs(0.91, 0.96, 1.0), none, {}, {});
  EXPECT_EQ(big.target_rad, edge.target_rad);
}

TEST(JointMapping, HighStancePostureGivesTheSpecRanges) {
  JointMapParams p;
  p.posture = StancePosture::high();
  const std::array<LegOffsets, kLegCount> none{};
  const MotorCommand low = map_to_joints(p, all_legs(0.0, -1.0, -1.0), none, {}, {});
  const MotorCommand high = map_to_joints(p, all_legs(0.0, 0.96, 1.0), none, {}, {});
  EXPECT_NEAR(target(low, Leg::R2, LegJoint::CTr), 20.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(high, Leg::R2, LegJoint::CTr), 75.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(low, Leg::L1, LegJoint::FTi), -105.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(high, Leg::L1, LegJoint::FTi), -95.0 * kDeg, 1e-12);
}

TEST(JointMapping, OffsetsShiftOneLegAndFlagsOverride) {
  const JointMapParams p;
  std::array<LegOffsets, kLegCount> off{};
  auto& r1 = off[static_cast<std::size_t>(leg_index(Leg::R1))];
  r1.shift(LegJoint::CTr, -10.0);
  r1.max_shift_deg[static_cast<std::size_t>(LegJoint::FTi)] = 20.0;
  const auto legs = all_legs(0.0, -1.0, 1.0);
  const MotorCommand c = map_to_joints(p, legs, off, {}, {});
  EXPECT_NEAR(target(c, Leg::R1, LegJoint::CTr), 35.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(c, Leg::R1, LegJoint::FTi), -100.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(c, Leg::R2, LegJoint::CTr), 45.0 * kDeg, 1e-12);

  MotorCommand previous;
  previous.target_rad[static_cast<std::size_t>(joint_index(Leg::L2, LegJoint::TC))] = 0.123;
  std::array<LegOffsets, kLegCount> elevate{};
  auto& l2 = elevate[static_cast<std::size_t>(leg_index(Leg::L2))];
  l2.elevate = true;
  l2.hold_tc = true;
  const MotorCommand e = map_to_joints(p, all_legs(0.5, -1.0, -1.0), elevate, 0.5, previous);
  EXPECT_NEAR(target(e, Leg::L2, LegJoint::CTr), 75.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(e, Leg::L2, LegJoint::FTi), (-130.0 + 0.9 * 10.0) * kDeg, 1e-12);
  EXPECT_EQ(target(e, Leg::L2, LegJoint::TC), 0.123);
  EXPECT_NEAR(e.target_rad[kBackboneJoint], 22.5 * kDeg, 1e-12);
}

TEST(JointMapping, TargetsAreClippedToTheJointLimits) {
  const JointMapParams p;
  std::array<LegOffsets, kLegCount> off{};
  for (auto& o : off) {
    o.shift(LegJoint::TC, 500.0);
    o.shift(LegJoint::CTr, -500.0);
    o.shift(LegJoint::FTi, 500.0);
  }
  const MotorCommand c = map_to_joints(p, all_legs(0.0, 0.0, 0.0), off, 5.0, {});
  EXPECT_NEAR(target(c, Leg::R1, LegJoint::TC), 70.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(c, Leg::R2, LegJoint::TC), 60.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(c, Leg::R2, LegJoint::CTr), -75.0 * kDeg, 1e-12);
  EXPECT_NEAR(target(c, Leg::R2, LegJoint::FTi), -20.0 * kDeg, 1e-12);
  EXPECT_NEAR(c.target_rad[kBackboneJoint], 45.0 * kDeg, 1e-12);
}

}  // namespace
}  // namespace neurohex::cpg
