// Changes of the body, the senses and the ground (sim/changes.hpp): parsing and its errors,
// and what each change does to a standing robot in MuJoCo.
#include "neurohex/sim/changes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "neurohex/control/controller.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/cpg/joint_mapping.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::sim {
namespace {

constexpr int kStandSteps = 27;  // 1 s

std::string error_of(const std::vector<std::string>& specs, TerrainKind t = TerrainKind::Flat) {
  try {
    parse_changes(specs, RobotParams{}, t, "world.changes");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Changes, ParsesEveryKindWithItsOnset) {
  const auto c = parse_changes({"foot-gain:L1:0.5@40", "payload:1.5:0.05", "leg-short:R2:0.6@3",
                                "leg-lifted:L3", "slope:-8@1.5", "soft-ground:0.1"},
                               RobotParams{}, TerrainKind::Flat, "w");
  ASSERT_EQ(c.size(), 6U);
  EXPECT_EQ(c[0].kind, ChangeKind::FootGain);
  EXPECT_EQ(c[0].leg, Leg::L1);
  EXPECT_DOUBLE_EQ(c[0].value, 0.5);
  EXPECT_DOUBLE_EQ(c[0].onset_s, 40.0);
  EXPECT_DOUBLE_EQ(c[1].offset_m, 0.05);
  EXPECT_DOUBLE_EQ(c[1].onset_s, 0.0);
  EXPECT_EQ(c[3].leg, Leg::L3);
  EXPECT_DOUBLE_EQ(c[4].value, -8.0);
  EXPECT_DOUBLE_EQ(c[4].onset_s, 1.5);
  EXPECT_NE(describe(c[0]).find("L1"), std::string::npos);
}

TEST(Changes, BadSpecsNameThePartAndTheRange) {
  EXPECT_NE(error_of({"wobble:1"}).find("unknown change kind 'wobble'"), std::string::npos);
  EXPECT_NE(error_of({"foot-gain:X9:0.5"}).find("unknown leg 'X9'"), std::string::npos);
  EXPECT_NE(error_of({"foot-gain:L1:0"}).find("gain G = 0 is outside (0, 2]"), std::string::npos);
  EXPECT_NE(error_of({"payload:1:0.2"}).find("offset X = 0.2"), std::string::npos);
  EXPECT_NE(error_of({"leg-short:R2:1"}).find("[0.4, 1)"), std::string::npos);
  EXPECT_NE(error_of({"slope:nan"}).find("not a number"), std::string::npos);
  EXPECT_NE(error_of({"soft-ground:0.1:2"}).find("takes 1 argument"), std::string::npos);
  EXPECT_NE(error_of({"leg-lifted:R1@-1"}).find("onset T = -1"), std::string::npos);
  EXPECT_NE(error_of({"payload:1", "payload:0.5@3"}).find("a second 'payload'"), std::string::npos);
  EXPECT_EQ(error_of({"leg-short:R2:0.6", "leg-short:L2:0.6"}), "");
  EXPECT_NE(error_of({"slope:5"}, TerrainKind::Stairs).find("cannot take a slope"),
            std::string::npos);
  EXPECT_THROW(require_onsets_before({"slope:3@10"}, 5.0, "run"), InputError);
  EXPECT_NO_THROW(require_onsets_before({"slope:3@5"}, 5.0, "run"));
}

TEST(Changes, LiftedPoseIsTheControllersMappingOfItsUnits) {
  // TC 0, CTr +0.7, FTi −0.7 in controller units through the robot's joint mapping.
  const auto jp = control::robot_cpg_params().joints;
  const LiftedPose pose;
  for (int pos = 0; pos < 3; ++pos) {
    const auto& r = jp.ranges.at(pos);
    const double tc = cpg::map_signal_rad(0.0, jp.tc_network, r.tc_deg[0], r.tc_deg[1]);
    EXPECT_NEAR(tc * 180 / std::numbers::pi, pose.tc_deg[static_cast<std::size_t>(pos)], 1e-9);
    const double ctr =
        cpg::map_signal_rad(0.7, jp.ctr_network, r.ctr_deg[0] + jp.posture.ctr_offset_deg[0],
                            r.ctr_deg[1] + jp.posture.ctr_offset_deg[1]);
    EXPECT_NEAR(ctr * 180 / std::numbers::pi, pose.ctr_deg, 1e-9);
    const double fti =
        cpg::map_signal_rad(-0.7, jp.fti_network, r.fti_deg[0] + jp.posture.fti_offset_deg[0],
                            r.fti_deg[1] + jp.posture.fti_offset_deg[1]);
    EXPECT_NEAR(fti * 180 / std::numbers::pi, pose.fti_deg, 1e-9);
  }
}

/// A standing robot (stand posture held) for `steps` control steps; returns the last frame.
SensorFrame stand(World& w, int steps) {
  SensorFrame f = w.reset(1);
  for (int t = 0; t < steps; ++t) f = w.step(w.stand_command());
  return f;
}

WorldParams quiet(std::vector<std::string> changes) {
  WorldParams p;
  p.sensors.noise_sigma = 0.0;
  p.changes = std::move(changes);
  return p;
}

TEST(WorldChanges, FootGainScalesOnlyItsLegFromItsOnset) {
  World healthy(quiet({}));
  World changed(quiet({"foot-gain:L1:0.25@0.5"}));
  const SensorFrame a = stand(healthy, kStandSteps), b = stand(changed, kStandSteps);
  const int l1 = leg_index(Leg::L1), r1 = leg_index(Leg::R1);
  const double force = changed.foot_forces_mean_n()[static_cast<std::size_t>(l1)];
  ASSERT_GT(force, 1.0);
  EXPECT_NEAR(b.foot_contact[l1], std::min(1.0, 0.25 * force / changed.reference_force_n()), 1e-9);
  EXPECT_LT(b.foot_contact[l1], 0.5 * a.foot_contact[l1]);
  EXPECT_DOUBLE_EQ(b.foot_contact[r1], a.foot_contact[r1]) << "physics untouched";
}

TEST(WorldChanges, PayloadAddsMassAndResetRestoresIt) {
  World w(quiet({"payload:1.5:0.05@0.2"}));
  stand(w, kStandSteps);
  const int rear = mj_name2id(w.model(), mjOBJ_BODY, "rear");
  const double base = RobotParams{}.rear_mass_kg;
  EXPECT_NEAR(w.model()->body_mass[rear], base + 1.5, 1e-9);
  EXPECT_NEAR(w.model()->body_subtreemass[0], RobotParams{}.total_mass_kg() + 1.5, 1e-6);
  w.reset(1);
  EXPECT_NEAR(w.model()->body_mass[rear], base, 1e-9) << "reset restores the healthy body";
}

/// Every geom of `body`, as the simulation places it in the body's frame (from geom_xpos,
/// geom_xmat and the body's xpos, xmat), minus the pose the model gives it (geom_pos,
/// geom_quat): the largest difference, position in m plus rotation-matrix entries.
double geom_pose_drift(const World& w, int body) {
  const mjModel* m = w.model();
  const mjData* d = w.data();
  double worst = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    mjtNum rel[3], local[3], want[9], got[9];
    mju_sub3(rel, d->geom_xpos + 3 * g, d->xpos + 3 * body);
    mju_mulMatTVec(local, d->xmat + 9 * body, rel, 3, 3);
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(local[k] - m->geom_pos[3 * g + k]));
    mju_quat2Mat(want, m->geom_quat + 4 * g);
    mju_mulMatTMat(got, d->xmat + 9 * body, d->geom_xmat + 9 * g, 3, 3, 3);
    for (int k = 0; k < 9; ++k) worst = std::max(worst, std::abs(got[k] - want[k]));
  }
  return worst;
}

TEST(WorldChanges, PayloadMovesTheCentreOfMassButNotTheBodysShape) {
  // A body with one geom has that geom at its inertial frame; moving the inertial frame with
  // the payload once turned the rear box upright (the robot walked 0.3 m in 30 s).
  for (const char* spec : {"payload:1.5", "payload:1.5:0.1", "leg-short:R2:0.6"}) {
    World w(quiet({spec}));
    stand(w, kStandSteps);
    for (const char* body : {"rear", "front", "R2_tibia"}) {
      const int b = mj_name2id(w.model(), mjOBJ_BODY, body);
      EXPECT_LT(geom_pose_drift(w, b), 1e-9) << spec << ": a geom of " << body << " moved";
    }
  }
  World w(quiet({"payload:1.5:0.1"}));
  stand(w, kStandSteps);
  const int rear = mj_name2id(w.model(), mjOBJ_BODY, "rear");
  World healthy(quiet({}));
  const double shift = w.model()->body_ipos[3 * rear] - healthy.model()->body_ipos[3 * rear];
  const double base = RobotParams{}.rear_mass_kg;
  EXPECT_NEAR(shift, 1.5 * 0.1 / (base + 1.5), 1e-9) << "centre of mass moves toward the payload";
}

TEST(WorldChanges, LiftedLegLeavesTheGroundAndShortLegReachesLess) {
  World lifted(quiet({"leg-lifted:R2"}));
  const SensorFrame f = stand(lifted, 2 * kStandSteps);
  EXPECT_LT(f.foot_contact[leg_index(Leg::R2)], 0.01) << "held out of the support";
  EXPECT_GT(f.foot_contact[leg_index(Leg::R1)], 0.05);
  World shortened(quiet({"leg-short:R2:0.5"}));
  World healthy(quiet({}));
  const SensorFrame s = stand(shortened, 2 * kStandSteps), h = stand(healthy, 2 * kStandSteps);
  EXPECT_LT(s.foot_contact[leg_index(Leg::R2)], h.foot_contact[leg_index(Leg::R2)]);
}

TEST(WorldChanges, SlopeTiltsGravityAndTheImuReadsIt) {
  World w(quiet({"slope:8"}));
  const SensorFrame f = stand(w, kStandSteps);
  const double a = 8.0 * std::numbers::pi / 180;
  EXPECT_NEAR(w.model()->opt.gravity[0], -9.81 * std::sin(a), 1e-6);
  // Standing on the slope: the body lies along the ground, the IMU reads ≈ +8° nose up.
  EXPECT_NEAR(f.pitch_rad - w.body_pose().pitch_rad, a, 0.01);
}

TEST(WorldChanges, SoftGroundLetsTheFeetSinkDeeper) {
  World hard(quiet({})), soft(quiet({"soft-ground:0.05"}));
  stand(hard, kStandSteps);
  stand(soft, kStandSteps);
  EXPECT_LT(soft.body_pose().com_m[2], hard.body_pose().com_m[2] - 0.001);
}

}  // namespace
}  // namespace neurohex::sim
