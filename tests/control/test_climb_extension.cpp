#include "neurohex/control/climb_extension.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "neurohex/control/controller.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/units.hpp"

namespace neurohex::control {
namespace {

constexpr auto kCtr = static_cast<std::size_t>(LegJoint::CTr);
constexpr auto kFti = static_cast<std::size_t>(LegJoint::FTi);
constexpr auto kTc = static_cast<std::size_t>(LegJoint::TC);

TEST(ClimbExtension, RampsWithThePitchBetweenItsTwoAngles) {
  const ClimbExtensionParams p;  // 20° … 40°
  EXPECT_EQ(climb_extension_level(p, 0.0), 0.0);
  EXPECT_EQ(climb_extension_level(p, 19.9), 0.0);
  EXPECT_NEAR(climb_extension_level(p, 30.0), 0.5, 1e-12);
  EXPECT_EQ(climb_extension_level(p, 55.0), 1.0);
  EXPECT_NEAR(climb_extension_level(p, -30.0), -0.5, 1e-12);
  EXPECT_EQ(climb_extension_level(p, -70.0), -1.0);
  EXPECT_EQ(climb_extension_level(p, std::numeric_limits<double>::quiet_NaN()), 0.0);
  ClimbExtensionParams off;
  off.enabled = false;
  EXPECT_EQ(climb_extension_level(off, 45.0), 0.0);
}

TEST(ClimbExtension, NoseUpMovesTheHindStanceDownAndBackOnly) {
  const ClimbExtensionParams p;
  for (const Leg leg : kAllLegs) {
    cpg::LegOffsets o;
    apply_climb_extension(p, 0.5, leg, o);
    const auto& s = p.nose_up;
    const auto pos = static_cast<std::size_t>(leg_position(leg));
    EXPECT_EQ(o.min_shift_deg[kCtr], 0.5 * s.ctr_deg[pos]);
    EXPECT_EQ(o.max_shift_deg[kCtr], 0.0) << "the swing height must not change";
    EXPECT_EQ(o.min_shift_deg[kFti], 0.5 * s.fti_deg[pos]);
    EXPECT_EQ(o.max_shift_deg[kFti], 0.5 * s.fti_deg[pos]);
    EXPECT_EQ(o.min_shift_deg[kTc], 0.5 * s.tc_deg[pos]);
    EXPECT_EQ(o.max_shift_deg[kTc], 0.5 * s.tc_deg[pos]);
  }
  cpg::LegOffsets hind;
  apply_climb_extension(p, 1.0, Leg::L3, hind);
  EXPECT_LT(hind.min_shift_deg[kCtr], 0.0);  // depressed
  EXPECT_GT(hind.min_shift_deg[kFti], 0.0);  // tibia extended
  EXPECT_LT(hind.min_shift_deg[kTc], 0.0);   // stroke moved back
}

TEST(ClimbExtension, NoseDownUsesItsOwnShifts) {
  ClimbExtensionParams p;
  p.nose_down = {};
  p.nose_down.tc_deg = {12.0, 0.0, 0.0};
  cpg::LegOffsets front;
  EXPECT_TRUE(apply_climb_extension(p, -1.0, Leg::R1, front));
  EXPECT_EQ(front.min_shift_deg[kTc], 12.0);
  EXPECT_EQ(front.min_shift_deg[kCtr], 0.0);  // the nose-up shifts are not used
  cpg::LegOffsets hind;
  EXPECT_FALSE(apply_climb_extension(p, -1.0, Leg::R3, hind));  // no nose-down hind shift
  EXPECT_EQ(hind.min_shift_deg, (std::array<double, 3>{}));
  EXPECT_EQ(hind.max_shift_deg, (std::array<double, 3>{}));
}

TEST(ClimbExtension, RefusesBadParametersNamingTheKey) {
  ClimbExtensionParams p;
  p.pitch_deg = {40.0, 20.0};
  EXPECT_THROW(p.validate("agent.climb_extension"), InputError);
  p = {};
  p.nose_up.fti_deg[2] = 75.0;
  try {
    p.validate("agent.climb_extension");
    FAIL() << "a 75° shift was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("agent.climb_extension.nose_up"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("fti_deg"), std::string::npos) << e.what();
  }
}

// The controller: only the climbing (wave) behaviour extends, only while pitched, only with
// its reflexes on.
double hind_ctr_target_after(ControllerParams p, cpg::Gait gait, double pitch_deg) {
  Controller c(p, gait, 5);
  SensorFrame f;
  f.foot_contact.fill(1.0);
  f.pitch_rad = deg_to_rad(pitch_deg);
  double lowest = 1e9;
  for (int t = 0; t < 600; ++t) {
    const auto cmd = c.step(f);
    lowest = std::min(lowest, cmd.target_rad[joint_index(Leg::R3, LegJoint::CTr)]);
  }
  return rad_to_deg(lowest);
}

TEST(ClimbExtension, TheControllerLowersTheHindStanceOnlyWhenClimbing) {
  const ControllerParams full;
  const double level = hind_ctr_target_after(full, cpg::Gait::Wave, 0.0);
  const double climbing = hind_ctr_target_after(full, cpg::Gait::Wave, 45.0);
  EXPECT_NEAR(climbing, level + full.climb_extension.nose_up.ctr_deg[2], 1e-6);
  EXPECT_EQ(hind_ctr_target_after(full, cpg::Gait::Tripod, 45.0),
            hind_ctr_target_after(full, cpg::Gait::Tripod, 0.0));
  ControllerParams no_reflexes;
  no_reflexes.ablation.reflexes = false;
  EXPECT_EQ(hind_ctr_target_after(no_reflexes, cpg::Gait::Wave, 45.0),
            hind_ctr_target_after(no_reflexes, cpg::Gait::Wave, 0.0));
}

}  // namespace
}  // namespace neurohex::control
