// The compiled robot model: mass, joint limits, actuator limits, model conventions, validation.
#include <gtest/gtest.h>

#include <cmath>

#include "neurohex/sim/mjcf.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::sim {
namespace {

TEST(Model, TotalMassMatchesSpec) {
  World world(WorldParams{});
  const RobotParams r;
  EXPECT_NEAR(world.mass_kg(), r.total_mass_kg(), 1e-9);
  // model.md §1: trunk 3.0 kg + 6 legs × (4 × 0.19 + 0.04) kg.
  EXPECT_NEAR(world.mass_kg(), 3.0 + 6 * (4 * 0.19 + 0.04), 1e-9);
}

TEST(Model, JointRangesAndActuatorLimitsMatchParams) {
  World world(WorldParams{});
  const mjModel* m = world.model();
  const RobotParams r;
  ASSERT_EQ(m->nu, kJointCount);
  for (int i = 0; i < kJointCount; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, mj_joint_name(i).c_str());
    ASSERT_GE(j, 0) << mj_joint_name(i);
    EXPECT_TRUE(m->jnt_limited[j]) << mj_joint_name(i);
    EXPECT_EQ(m->actuator_trnid[2 * i], j);
    const bool bj = i == kBackboneJoint;
    const double tau = bj ? r.bj_torque_limit_nm : r.leg_torque_limit_nm;
    EXPECT_TRUE(m->actuator_forcelimited[i]);
    EXPECT_NEAR(m->actuator_forcerange[2 * i], -tau, 1e-9);
    EXPECT_NEAR(m->actuator_forcerange[2 * i + 1], tau, 1e-9);
    EXPECT_NEAR(m->actuator_gainprm[mjNGAIN * i], bj ? r.bj_kp_nm_per_rad : r.leg_kp_nm_per_rad,
                1e-9);
  }
  auto range_of = [&](const std::string& name) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    return std::pair{rad_to_deg(m->jnt_range[2 * j]), rad_to_deg(m->jnt_range[2 * j + 1])};
  };
  EXPECT_NEAR(range_of("R1_TC").second, 70.0, 1e-6);
  EXPECT_NEAR(range_of("L2_TC").first, -60.0, 1e-6);
  EXPECT_NEAR(range_of("R3_CTr").first, -75.0, 1e-6);
  EXPECT_NEAR(range_of("L1_FTi").first, -130.0, 1e-6);
  EXPECT_NEAR(range_of("L1_FTi").second, -20.0, 1e-6);
  EXPECT_NEAR(range_of("BJ").second, 45.0, 1e-6);
  EXPECT_NEAR(m->opt.timestep * r.substeps, kControlStepS, 1e-12);
}

TEST(Model, LimitsAboveSpecAreRefused) {
  WorldParams p;
  p.robot.leg_torque_limit_nm = 30.0;
  EXPECT_THROW(World{p}, InputError);
  p = {};
  p.robot.max_joint_speed_rad_s = 12.0;
  EXPECT_THROW(World{p}, InputError);
  p = {};
  p.robot.foot_friction = 1.2;
  EXPECT_THROW(World{p}, InputError);
}

// Joint conventions (robot.hpp): + TC moves the foot forward on both sides, + CTr raises it,
// more negative FTi brings the foot down and inward.
TEST(Model, JointConventionsAreMirroredLeftRight) {
  World world(WorldParams{});
  const mjModel* m = world.model();
  mjData* d = world.data();
  auto foot_after = [&](Leg leg, LegJoint joint, double angle) {
    mj_resetData(m, d);
    d->qpos[2] = 1.0;  // lift the robot off the ground; unrotated
    const int j = mj_name2id(m, mjOBJ_JOINT, mj_joint_name(joint_index(leg, joint)).c_str());
    d->qpos[m->jnt_qposadr[j]] = angle;
    mj_kinematics(m, d);
    const int g = mj_name2id(m, mjOBJ_GEOM, (std::string(leg_name(leg)) + "_foot").c_str());
    return std::array<double, 3>{d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                                 d->geom_xpos[3 * g + 2]};
  };
  for (const Leg leg : {Leg::R2, Leg::L2}) {
    const auto zero = foot_after(leg, LegJoint::TC, 0.0);
    EXPECT_NEAR(zero[2], 1.0, 1e-9) << "zero pose: leg horizontal";
    EXPECT_GT(foot_after(leg, LegJoint::TC, 0.3)[0], zero[0] + 0.01) << leg_name(leg);
    EXPECT_GT(foot_after(leg, LegJoint::CTr, 0.3)[2], zero[2] + 0.01) << leg_name(leg);
    EXPECT_LT(foot_after(leg, LegJoint::FTi, -1.0)[2], zero[2] - 0.05) << leg_name(leg);
    const double side = is_left(leg) ? 1.0 : -1.0;
    EXPECT_GT(side * zero[1], 0.2) << "segments point sideways, outward";
  }
}

}  // namespace
}  // namespace neurohex::sim
