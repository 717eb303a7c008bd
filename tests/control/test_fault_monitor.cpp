// Fault detection: the monitor flags broken sensors and servos, and the controller
// never emits NaN or an out-of-range command whatever its sensors say.
#include "neurohex/control/fault_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <limits>
#include <random>

#include "../support/spec_limits.hpp"
#include "neurohex/control/controller.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::control {
namespace {

constexpr double kNoiseSigma = 0.02;  // model.md §6 sensor noise
constexpr int kLag = 2;               // feet load 2 steps after the CPG says stance
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

/// A synthetic robot with noisy feet (loaded `kLag` steps after stance), servos that follow the
/// last command exactly, and nothing in front of the range sensors (noise only).
class SyntheticRobot {
 public:
  explicit SyntheticRobot(std::uint64_t seed) : rng_(seed) {}
  SensorFrame frame(const Controller& c, const MotorCommand& last) {
    history_.push_back(c.cpg_output().stance);
    if (static_cast<int>(history_.size()) > kLag + 1) history_.pop_front();
    SensorFrame f;
    for (std::size_t i = 0; i < kLegCount; ++i) {
      f.foot_contact[i] = noisy(history_.front()[i] ? 1.0 : 0.0);
    }
    for (auto& r : f.range) r = noisy(0.0);
    f.joint_angle_rad = last.target_rad;
    return f;
  }

 private:
  double noisy(double v) { return std::clamp(v + kNoiseSigma * noise_(rng_), 0.0, 1.0); }
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::deque<std::array<bool, kLegCount>> history_{std::array<bool, kLegCount>{}};
};

/// What a fault does to the frame of step t.
using Corrupt = std::function<void(SensorFrame&, long)>;

struct Outcome {
  bool commands_ok = true;  ///< every command finite and inside the model limits
  bool telemetry_finite = true;
};

Outcome drive(Controller& c, long steps, std::uint64_t seed, const Corrupt& corrupt) {
  SyntheticRobot robot(seed);
  MotorCommand last = c.step(SensorFrame{});
  Outcome o;
  for (long t = 1; t < steps; ++t) {
    SensorFrame f = robot.frame(c, last);
    corrupt(f, t);
    last = c.step(f);
    o.commands_ok = o.commands_ok && testing::within_spec_limits(last);
    for (const auto& leg : c.telemetry().legs) {
      o.telemetry_finite = o.telemetry_finite && std::isfinite(leg.fm.prediction) &&
                           std::isfinite(leg.fm.target) && std::isfinite(leg.drive) &&
                           std::isfinite(leg.elevation);
    }
  }
  return o;
}

Controller learning_controller(cpg::Gait gait) {
  return Controller(ControllerParams{}, gait, 3);
}

TEST(FaultMonitor, HealthyNoisyRobotRaisesNoFlag) {
  for (const cpg::Gait gait : kTrainedGaits) {
    Controller c = learning_controller(gait);
    const Outcome o = drive(c, 6000, 11, [](SensorFrame&, long) {});
    EXPECT_TRUE(o.commands_ok);
    EXPECT_FALSE(c.faults().any()) << cpg::gait_name(gait);
  }
}

TEST(FaultMonitor, FootStuckAtZeroIsFlaggedAfterStuckStepsAndSilencesThatLeg) {
  Controller c = learning_controller(cpg::Gait::Tetrapod);
  constexpr long kOnset = 500;
  const int r1 = leg_index(Leg::R1);
  const Outcome o = drive(c, 2000, 12, [&](SensorFrame& f, long t) {
    if (t >= kOnset) f.foot_contact[r1] = 0.0;
  });
  EXPECT_TRUE(o.commands_ok);
  EXPECT_TRUE(o.telemetry_finite);
  const auto stuck_steps = ControllerParams{}.faults.stuck_steps;
  EXPECT_EQ(c.faults().leg_faults(r1), kFootStuck);
  // observe() counts the initial step too, so the onset is observation kOnset + 1; the flag
  // comes with the stuck_steps-th identical reading (earlier when the foot, in the air, read
  // an exact 0 just before the onset).
  EXPECT_LE(c.faults().leg_fault_step(r1), kOnset + stuck_steps);
  EXPECT_GE(c.faults().leg_fault_step(r1), kOnset + stuck_steps - 30);
  const auto& t = c.telemetry().legs[static_cast<std::size_t>(r1)];
  EXPECT_EQ(t.drive, 0.0);
  EXPECT_EQ(t.drive_prev, 0.0) << "a silenced leg drives no reflex";
  EXPECT_FALSE(t.reflex.searching);
  EXPECT_FALSE(c.models()[static_cast<std::size_t>(r1)].learning()) << "no learning from it";
  EXPECT_TRUE(c.models()[static_cast<std::size_t>(leg_index(Leg::R2))].learning());
  for (const Leg other : {Leg::R2, Leg::R3, Leg::L1, Leg::L2, Leg::L3}) {
    EXPECT_EQ(c.faults().leg_faults(leg_index(other)), 0) << leg_name(other);
  }
}

TEST(FaultMonitor, FootStuckAtOneIsFlaggedToo) {
  Controller c = learning_controller(cpg::Gait::Wave);
  const int l2 = leg_index(Leg::L2);
  drive(c, 1000, 13, [&](SensorFrame& f, long) { f.foot_contact[l2] = 1.0; });
  EXPECT_EQ(c.faults().leg_faults(l2), kFootStuck);
  EXPECT_EQ(c.telemetry().legs[static_cast<std::size_t>(l2)].elevation, 0.0)
      << "a foot stuck at 'loaded' must not keep triggering the elevation reflex";
}

TEST(FaultMonitor, NonFiniteFootIsFlaggedAtOnceAndNeverReachesTheModel) {
  for (const double bad : {kNaN, kInf, -kInf}) {
    Controller c = learning_controller(cpg::Gait::Caterpillar);
    const int r2 = leg_index(Leg::R2);
    constexpr long kOnset = 400;
    const Outcome o = drive(c, 3000, 14, [&](SensorFrame& f, long t) {
      if (t >= kOnset && t % 3 == 0) f.foot_contact[r2] = bad;  // intermittent
    });
    EXPECT_TRUE(o.commands_ok) << bad;
    EXPECT_TRUE(o.telemetry_finite) << bad;
    EXPECT_EQ(c.faults().leg_faults(r2), kFootNonFinite) << bad;
    EXPECT_EQ(c.faults().leg_fault_step(r2), kOnset + 1 + (3 - kOnset % 3) % 3) << bad;
    EXPECT_TRUE(c.models()[static_cast<std::size_t>(r2)].network().readout().weights().allFinite());
  }
}

TEST(FaultMonitor, NonFiniteJointAngleIsFlaggedAndTheCommandStaysFinite) {
  Controller c = learning_controller(cpg::Gait::Wave);
  const int j = joint_index(Leg::L3, LegJoint::FTi);
  const Outcome o = drive(c, 1500, 15, [&](SensorFrame& f, long t) {
    if (t >= 100) {
      f.joint_angle_rad[static_cast<std::size_t>(j)] = kNaN;
      f.joint_angle_rad[kBackboneJoint] = kInf;  // the climbing control reads the BJ angle
    }
  });
  EXPECT_TRUE(o.commands_ok);
  EXPECT_EQ(c.faults().leg_faults(leg_index(Leg::L3)), kJointNonFinite);
}

TEST(FaultMonitor, RangeAlwaysReportingAnObstacleIsFlaggedAndThenIgnored) {
  Controller c = learning_controller(cpg::Gait::Wave);
  double obstacle_before = 0.0;
  const auto stuck_steps = ControllerParams{}.faults.stuck_steps;
  const Outcome o = drive(c, 2 * stuck_steps, 16, [&](SensorFrame& f, long t) {
    f.range = {1.0, 1.0};
    if (t == stuck_steps / 2) obstacle_before = c.telemetry().obstacle;
  });
  EXPECT_TRUE(o.commands_ok);
  EXPECT_GT(obstacle_before, 0.5) << "before the flag the climbing control sees the obstacle";
  EXPECT_EQ(c.faults().range_faults(0), kRangeStuck);
  EXPECT_EQ(c.faults().range_faults(1), kRangeStuck);
  EXPECT_LT(c.telemetry().obstacle, 0.05) << "after it, the stuck sensors are ignored";
}

TEST(FaultMonitor, JointThatStopsFollowingIsFlagged) {
  Controller c = learning_controller(cpg::Gait::Tetrapod);
  const auto j = static_cast<std::size_t>(joint_index(Leg::R3, LegJoint::CTr));
  constexpr long kOnset = 300;
  double held = 0.0;
  const auto p = ControllerParams{}.faults;
  const long deadline = kOnset + (p.follow_windows + 1) * p.follow_window_steps;
  drive(c, deadline + 1, 17, [&](SensorFrame& f, long t) {
    if (t == kOnset) held = f.joint_angle_rad[j];
    if (t >= kOnset) f.joint_angle_rad[j] = held;
  });
  EXPECT_EQ(c.faults().leg_faults(leg_index(Leg::R3)), kJointNotFollowing);
  EXPECT_EQ(c.faults().leg_faults(leg_index(Leg::R1)), 0);
}

TEST(FaultMonitor, EveryFaultAtOnceForALongLearningRunStaysFiniteAndInRange) {
  Controller c = learning_controller(cpg::Gait::Tetrapod);
  std::mt19937_64 rng(18);
  std::uniform_int_distribution<int> pick(0, kJointCount - 1);
  const Outcome o = drive(c, 30000, 19, [&](SensorFrame& f, long t) {
    f.foot_contact[0] = 0.0;
    f.foot_contact[1] = 1.0;
    f.foot_contact[2] = (t % 7 == 0) ? kNaN : f.foot_contact[2];
    f.foot_contact[3] = (t % 11 == 0) ? -kInf : f.foot_contact[3];
    f.joint_angle_rad[static_cast<std::size_t>(pick(rng))] = kNaN;
    f.range = {1.0, kInf};
    f.yaw_rad = (t % 13 == 0) ? kNaN : f.yaw_rad;
  });
  EXPECT_TRUE(o.commands_ok);
  EXPECT_TRUE(o.telemetry_finite);
  EXPECT_TRUE(c.faults().any());
}

TEST(FaultMonitor, NamesOfTheBits) {
  EXPECT_EQ(leg_fault_names(kFootStuck | kJointNotFollowing), "foot_stuck,joint_not_following");
  EXPECT_EQ(leg_fault_names(0), "");
  EXPECT_EQ(range_fault_names(kRangeNonFinite), "range_nonfinite");
}

TEST(FaultMonitor, BadParamsAreRefused) {
  FaultMonitorParams p;
  p.stuck_steps = 1;
  EXPECT_THROW(p.validate("faults"), InputError);
  p = {};
  p.follow_ratio = 0.0;
  EXPECT_THROW(p.validate("faults"), InputError);
}

}  // namespace
}  // namespace neurohex::control
