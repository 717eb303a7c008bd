// Fault injection in the simulated robot: what each configured fault does to the
// sensor frame and to the servos, and the clear errors for a bad fault config.
#include "neurohex/sim/faults.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../support/input_error.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::sim {
namespace {

SensorFrame frame_at(double time_s) {
  SensorFrame f;
  f.time_s = time_s;
  f.foot_contact.fill(0.5);
  f.joint_angle_rad.fill(0.1);
  f.range.fill(0.0);
  return f;
}

TEST(FaultInjector, FootFaultActsOnlyOnItsLegsAndOnlyFromItsOnset) {
  FaultParams p;
  p.foot = {{"R1", "L3"}, SensorFaultMode::Stuck, 1.0, 2.0};
  const FaultInjector inj(p);
  SensorFrame before = frame_at(1.9);
  inj.corrupt(before);
  EXPECT_EQ(before.foot_contact[leg_index(Leg::R1)], 0.5) << "not yet";
  SensorFrame after = frame_at(2.0);
  inj.corrupt(after);
  EXPECT_EQ(after.foot_contact[leg_index(Leg::R1)], 1.0);
  EXPECT_EQ(after.foot_contact[leg_index(Leg::L3)], 1.0);
  EXPECT_EQ(after.foot_contact[leg_index(Leg::R2)], 0.5);
}

TEST(FaultInjector, NanInfJointAndRangeFaults) {
  FaultParams p;
  p.joint_sensor = {{"L2"}, "FTi", SensorFaultMode::NaN, 0.0, 0.0};
  p.range = {{"right"}, SensorFaultMode::Inf, 1.0, 0.0};
  const FaultInjector inj(p);
  SensorFrame f = frame_at(0.0);
  inj.corrupt(f);
  EXPECT_TRUE(std::isnan(f.joint_angle_rad[joint_index(Leg::L2, LegJoint::FTi)]));
  EXPECT_EQ(f.joint_angle_rad[joint_index(Leg::L2, LegJoint::CTr)], 0.1);
  EXPECT_TRUE(std::isinf(f.range[1]));
  EXPECT_EQ(f.range[0], 0.0);
}

TEST(FaultInjector, StuckJointHoldsTheAngleItHadAtOnset) {
  FaultParams p;
  p.joint_stuck = {{"R3"}, "CTr", 1.0};
  FaultInjector inj(p);
  const auto j = static_cast<std::size_t>(joint_index(Leg::R3, LegJoint::CTr));
  std::array<double, kJointCount> measured{};
  MotorCommand c;
  c.target_rad.fill(0.7);
  measured[j] = 0.3;
  inj.hold(c, measured, 0.5);
  EXPECT_EQ(c.target_rad[j], 0.7) << "before the onset the servo follows";
  inj.hold(c, measured, 1.0);
  EXPECT_EQ(c.target_rad[j], 0.3);
  measured[j] = 0.25;  // it sagged a little; the servo still aims at the angle of the onset
  c.target_rad[j] = -0.5;
  inj.hold(c, measured, 3.0);
  EXPECT_EQ(c.target_rad[j], 0.3);
  EXPECT_EQ(c.target_rad[j + 1], 0.7) << "other joints untouched";
}

TEST(FaultInjector, BadConfigsNameTheKey) {
  const auto message = [](const FaultParams& p) {
    return test::input_error_of([&] { p.validate("world.faults"); }, "accepted");
  };
  FaultParams p;
  p.foot.legs = {"R7"};
  EXPECT_NE(message(p).find("unknown leg 'R7'"), std::string::npos) << message(p);
  p = {};
  p.foot.mode = SensorFaultMode::Stuck;
  EXPECT_NE(message(p).find("world.faults.foot: legs"), std::string::npos) << message(p);
  p = {};
  p.foot.value = 1.5;
  EXPECT_NE(message(p).find("value"), std::string::npos) << message(p);
  p = {};
  p.joint_stuck.joint = "knee";
  EXPECT_NE(message(p).find("unknown joint 'knee'"), std::string::npos) << message(p);
  p = {};
  p.range.sides = {"up"};
  EXPECT_NE(message(p).find("unknown side 'up'"), std::string::npos) << message(p);
  p = {};
  p.range.from_s = -1.0;
  EXPECT_NE(message(p).find("from_s"), std::string::npos) << message(p);
  EXPECT_EQ(message(FaultParams{}), "accepted");
}

TEST(WorldFaults, StuckServoStopsTheJointWhileTheOthersMove) {
  WorldParams p;
  p.faults.joint_stuck = {{"R2"}, "CTr", 0.0};
  World world(p);
  const SensorFrame s0 = world.reset(3);
  const auto j = static_cast<std::size_t>(joint_index(Leg::R2, LegJoint::CTr));
  const auto other = static_cast<std::size_t>(joint_index(Leg::L2, LegJoint::CTr));
  MotorCommand lift = world.stand_command();
  lift.target_rad[j] = lift.target_rad[other] = 1.2;  // try to raise both middle legs
  const double start_j = s0.joint_angle_rad[j];
  SensorFrame s;
  for (int t = 0; t < 20; ++t) s = world.step(lift);
  EXPECT_NEAR(s.joint_angle_rad[j], start_j, 0.05) << "the stuck servo held its angle";
  EXPECT_GT(s.joint_angle_rad[other], 1.0) << "the healthy one rose";
}

TEST(WorldFaults, SensorFaultReachesTheFrameButNotThePhysics) {
  WorldParams p;
  p.faults.foot = {{"L1"}, SensorFaultMode::NaN, 0.0, 0.0};
  World world(p);
  const SensorFrame s = world.reset(3);
  EXPECT_TRUE(std::isnan(s.foot_contact[leg_index(Leg::L1)]));
  EXPECT_GT(world.foot_forces_n()[leg_index(Leg::L1)], 1.0) << "the foot still carries load";
  EXPECT_NO_THROW(world.step(world.stand_command())) << "a broken sensor is not an instability";
}

}  // namespace
}  // namespace neurohex::sim
