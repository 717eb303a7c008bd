// World behaviour: standing load, sensors, determinism, start randomisation, instability.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "neurohex/sim/sensors.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::sim {
namespace {

double sum(const std::array<double, kLegCount>& a) {
  double s = 0.0;
  for (double v : a) s += v;
  return s;
}

TEST(World, StandingFootForcesSumToWeightWithin2Percent) {
  World world(WorldParams{});
  world.reset(3);
  for (int t = 0; t < 27; ++t) world.step(world.stand_command());
  const double weight = world.mass_kg() * 9.81;
  EXPECT_NEAR(sum(world.foot_forces_n()) / weight, 1.0, 0.02);
  const BodyPose pose = world.body_pose();
  EXPECT_GT(pose.com_m[2], 0.05) << "the belly is off the ground";
  EXPECT_LT(std::abs(pose.roll_rad), 0.05);
}

TEST(World, FootSignalReadsAboutOneInStanceAndZeroInTheAir) {
  WorldParams p;
  p.sensors.noise_sigma = 0.0;
  World world(p);
  SensorFrame s = world.reset(3);
  double total = 0.0;
  for (double f : s.foot_contact) total += f;
  EXPECT_GT(total, 4.0) << "six supporting legs read near 1 (F_ref = m·g/6)";
  MotorCommand lift = world.stand_command();
  lift.target_rad[joint_index(Leg::R2, LegJoint::CTr)] = 1.2;  // raise the right middle leg
  for (int t = 0; t < 10; ++t) s = world.step(lift);
  EXPECT_LT(s.foot_contact[leg_index(Leg::R2)], 0.05);
}

TEST(World, RangeSensorMeasuresDistanceToABoxWithin1mm) {
  WorldParams p;
  p.terrain.kind = TerrainKind::Obstacle;
  p.start.distance_min_m = p.start.distance_max_m = 0.15;
  p.start.heading_max_deg = 0.0;
  p.sensors.noise_sigma = 0.0;
  World world(p);
  const SensorFrame s = world.reset(5);
  const mjModel* m = world.model();
  const mjData* d = world.data();
  for (int i = 0; i < kRangeSensorCount; ++i) {
    const int site = mj_name2id(m, mjOBJ_SITE, i == 0 ? "range_left" : "range_right");
    const double* pos = d->site_xpos + 3 * site;
    const double* mat = d->site_xmat + 9 * site;
    const double dir[3] = {mat[2], mat[5], mat[8]};  // the site's z axis
    // Ray against the obstacle's near face x = 0 (the box is 1 m wide and 0.15 m high).
    const double t = -pos[0] / dir[0];
    const double hit_z = pos[2] + t * dir[2];
    ASSERT_GT(t, 0.0);
    ASSERT_GT(hit_z, 0.0);
    ASSERT_LT(hit_z, p.terrain.obstacle_height_m);
    EXPECT_NEAR(world.range_distance_m(i), t, 1e-3);
    EXPECT_NEAR(s.range[i], (p.sensors.range_m - t) / p.sensors.range_m, 1e-3 / p.sensors.range_m);
  }
}

TEST(World, FlatGroundAheadIsNotSeen) {
  WorldParams p;
  p.sensors.noise_sigma = 0.0;
  World world(p);
  const SensorFrame s = world.reset(2);
  EXPECT_EQ(s.range[0], 0.0);
  EXPECT_EQ(s.range[1], 0.0);
}

TEST(World, FirstStairRiserIsSeenFrom20cm) {
  WorldParams p;
  p.terrain.kind = TerrainKind::Stairs;
  p.start.distance_min_m = p.start.distance_max_m = 0.2;
  p.sensors.noise_sigma = 0.0;
  World world(p);
  const SensorFrame s = world.reset(2);
  EXPECT_GT(s.range[0], 0.0);
  EXPECT_GT(s.range[1], 0.0);
}

MotorCommand wiggle(const World& world, int t) {
  MotorCommand c = world.stand_command();
  for (const Leg leg : kAllLegs) {
    c.target_rad[joint_index(leg, LegJoint::TC)] += 0.3 * std::sin(0.2 * t + leg_index(leg));
  }
  return c;
}

TEST(World, SameSeedGivesIdenticalTrajectory) {
  WorldParams p;
  p.terrain.kind = TerrainKind::Uneven;
  World a(p), b(p);
  SensorFrame sa = a.reset(11), sb = b.reset(11);
  for (int t = 0; t < 60; ++t) {
    sa = a.step(wiggle(a, t));
    sb = b.step(wiggle(b, t));
  }
  for (int i = 0; i < a.model()->nq; ++i) EXPECT_EQ(a.data()->qpos[i], b.data()->qpos[i]);
  EXPECT_EQ(sa.foot_contact, sb.foot_contact);
  EXPECT_EQ(sa.range, sb.range);
}

TEST(World, DifferentSeedsGiveDifferentStartsWithinSpecRanges) {
  World world(WorldParams{});
  world.reset(1);
  const StartPose s1 = world.start();
  world.reset(2);
  const StartPose s2 = world.start();
  EXPECT_NE(s1.distance_m, s2.distance_m);
  EXPECT_NE(s1.y_m, s2.y_m);
  EXPECT_NE(s1.heading_deg, s2.heading_deg);
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const StartPose s = draw_start(StartParams{}, seed, 0.215);
    EXPECT_GE(s.distance_m, 0.3);
    EXPECT_LE(s.distance_m, 0.6);
    EXPECT_LE(std::abs(s.y_m), 0.02);
    EXPECT_LE(std::abs(s.heading_deg), 5.0);
  }
}

TEST(World, NoiseHasTheConfiguredSpread) {
  World world(WorldParams{});
  world.reset(4);
  // Standing: the hind and front legs read exactly 1 before noise; below-1 readings show the
  // noise's lower half (the upper half is clipped at 1).
  double sq = 0.0;
  int n = 0;
  for (int t = 0; t < 200; ++t) {
    const SensorFrame s = world.step(world.stand_command());
    for (const Leg leg : {Leg::R1, Leg::R3, Leg::L1, Leg::L3}) {
      const double dev = 1.0 - s.foot_contact[leg_index(leg)];
      if (dev > 0.0) {
        sq += dev * dev;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 100);
  EXPECT_NEAR(std::sqrt(sq / n), 0.02, 0.005);
}

TEST(World, InjectedNaNIsReportedAndTheWorldRefusesToContinue) {
  World world(WorldParams{});
  world.reset(1);
  world.data()->qvel[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(world.step(world.stand_command()), SimulationError);
  EXPECT_TRUE(world.failed());
  EXPECT_NE(world.failure().find("unstable"), std::string::npos);
  EXPECT_THROW(world.step(world.stand_command()), SimulationError);
  world.reset(1);
  EXPECT_FALSE(world.failed());
  EXPECT_NO_THROW(world.step(world.stand_command()));
}

TEST(World, ExplodingBodyIsReported) {
  World world(WorldParams{});
  world.reset(1);
  world.data()->qvel[2] = 1e3;  // the body shot upward
  EXPECT_THROW(world.step(world.stand_command()), SimulationError);
  EXPECT_TRUE(world.failed());
}

TEST(World, NonFiniteCommandIsReported) {
  World world(WorldParams{});
  world.reset(1);
  MotorCommand c = world.stand_command();
  c.target_rad[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(world.step(c), SimulationError);
}

TEST(World, ServoSpeedIsLimited) {
  WorldParams p;
  World world(p);
  world.reset(1);
  MotorCommand c = world.stand_command();
  const int j = joint_index(Leg::R1, LegJoint::TC);
  const double before = world.servo_targets()[j];
  c.target_rad[j] = before - 1.0;
  world.step(c);
  EXPECT_NEAR(before - world.servo_targets()[j], p.robot.max_joint_speed_rad_s * kControlStepS,
              1e-9);
}

TEST(World, MeanFootForceIsTheLastForceWithOneSubstepAndSmoothsBouncesWithMore) {
  WorldParams one;
  one.robot.substeps = 1;
  World single(one);
  single.reset(3);
  single.step(single.stand_command());
  EXPECT_EQ(single.foot_forces_mean_n(), single.foot_forces_n()) << "one substep: mean = last";

  WorldParams p;  // default substeps: walk a leg through swing and touch-down
  p.sensors.noise_sigma = 0.0;
  World world(p);
  world.reset(3);
  MotorCommand c = world.stand_command();
  const int ctr = joint_index(Leg::R2, LegJoint::CTr);
  double largest_difference = 0.0;
  for (int t = 0; t < 60; ++t) {
    c.target_rad[ctr] = (t / 10) % 2 == 0 ? 1.0 : world.stand_command().target_rad[ctr];
    world.step(c);
    const auto mean = world.foot_forces_mean_n();
    const auto last = world.foot_forces_n();
    for (int i = 0; i < kLegCount; ++i) {
      EXPECT_GE(mean[i], 0.0);
      largest_difference = std::max(largest_difference, std::abs(mean[i] - last[i]));
    }
  }
  EXPECT_GT(largest_difference, 0.5) << "landing and lifting: the period mean differs (N)";
  const double weight = world.mass_kg() * 9.81;
  for (int t = 0; t < 27; ++t) world.step(world.stand_command());
  EXPECT_NEAR(sum(world.foot_forces_mean_n()) / weight, 1.0, 0.02) << "standing: mean = weight";
}

TEST(World, FootSignalUsesTheMeanForceWhenAsked) {
  WorldParams p;
  p.sensors.noise_sigma = 0.0;
  p.sensors.foot_force_mean = true;
  World world(p);
  world.reset(3);
  const SensorFrame s = world.step(world.stand_command());
  const auto mean = world.foot_forces_mean_n();
  for (int i = 0; i < kLegCount; ++i) {
    EXPECT_DOUBLE_EQ(s.foot_contact[i], foot_contact_signal(mean[i], world.reference_force_n()));
  }
}

}  // namespace
}  // namespace neurohex::sim
