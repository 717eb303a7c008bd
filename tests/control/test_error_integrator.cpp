#include "neurohex/control/error_integrator.hpp"

#include <gtest/gtest.h>

#include "neurohex/control/reflexes.hpp"

namespace neurohex::control {
namespace {

ErrorIntegratorParams no_warmup() {
  ErrorIntegratorParams p;
  p.warmup_steps = 0;
  return p;
}

TEST(ErrorIntegrator, SmallStanceErrorGivesNoDrive) {
  const auto p = no_warmup();
  ErrorIntegratorState s;
  for (int i = 0; i < 30; ++i) error_integrator_step(p, s, {true, 0.3, 0.09});
  EXPECT_EQ(s.drive, 0.0);
}

TEST(ErrorIntegrator, LostGroundInStanceBuildsDriveThenAPrevInSwing) {
  const auto p = no_warmup();
  ErrorIntegratorState s;
  for (int i = 0; i < 20; ++i) error_integrator_step(p, s, {true, 0.6, 0.09});
  EXPECT_GT(s.drive, 0.0);
  EXPECT_LE(s.drive, p.drive_max);
  const double last = s.drive;
  error_integrator_step(p, s, {false, 0.0, 0.09});
  EXPECT_DOUBLE_EQ(s.drive_prev, last);
  EXPECT_EQ(s.drive, 0.0);
  EXPECT_EQ(s.integral, 0.0);
}

TEST(ErrorIntegrator, DriveIsCapped) {
  const auto p = no_warmup();
  ErrorIntegratorState s;
  for (int i = 0; i < 1000; ++i) error_integrator_step(p, s, {true, 1.5, 0.18});
  EXPECT_DOUBLE_EQ(s.drive, p.drive_max);
}

TEST(ErrorIntegrator, NegativeOnlyElevationIgnoresSmallPositiveErrors) {
  auto p = no_warmup();
  ErrorIntegratorState s;
  s.was_stance = false;
  for (int i = 0; i < 12; ++i) error_integrator_step(p, s, {false, 0.06, 0.04});
  EXPECT_EQ(s.elevation, 0.0);
  p.elevation_rule = ElevationRule::Reference;
  for (int i = 0; i < 12; ++i) error_integrator_step(p, s, {false, 0.06, 0.04});
  EXPECT_NEAR(s.elevation, 0.72, 1e-12);  // the [ref] rule's false trigger docs/model.md warns of
}

TEST(ErrorIntegrator, ElevationAfterUnloadIgnoresALegStillCarryingLoad) {
  auto p = no_warmup();
  p.elevation_after_unload = true;
  ReflexParams rp;
  ErrorIntegratorState s;
  error_integrator_step(p, s, {true, -0.4, 0.04, -1.0});  // stance: a negative error carried in
  // Swing with the foot still loaded (d = −0.9): nothing accumulates, however long.
  for (int i = 0; i < 8; ++i) error_integrator_step(p, s, {false, -0.4, 0.04, -0.9});
  EXPECT_EQ(s.elevation, 0.0);
  EXPECT_FALSE(leg_reflex(rp, Leg::R2, s).elevate);
  // Once the foot has unloaded (d just above the level), a negative error counts again, even
  // when the foot is loaded again (it hit something).
  error_integrator_step(p, s, {false, -0.4, 0.04, p.unload_level + 1e-9});
  EXPECT_DOUBLE_EQ(s.elevation, 0.4);
  error_integrator_step(p, s, {false, -0.4, 0.04, -1.0});
  EXPECT_GT(s.elevation, rp.elevation_trigger);
  EXPECT_TRUE(leg_reflex(rp, Leg::R2, s).elevate);
  // A new swing starts "still loaded" again; d exactly at the level is not unloaded.
  error_integrator_step(p, s, {true, -0.4, 0.04, -1.0});
  for (int i = 0; i < 3; ++i) error_integrator_step(p, s, {false, -0.4, 0.04, p.unload_level});
  EXPECT_EQ(s.elevation, 0.0);
  // Off (the default): the same loaded swing elevates.
  p.elevation_after_unload = false;
  ErrorIntegratorState off;
  error_integrator_step(p, off, {true, -0.4, 0.04, -1.0});
  for (int i = 0; i < 2; ++i) error_integrator_step(p, off, {false, -0.4, 0.04, -0.9});
  EXPECT_TRUE(leg_reflex(rp, Leg::R2, off).elevate);
}

TEST(ErrorIntegrator, HitInSwingElevatesAndStanceResets) {
  const auto p = no_warmup();
  ReflexParams rp;
  ErrorIntegratorState s;
  s.was_stance = false;
  for (int i = 0; i < 5; ++i) error_integrator_step(p, s, {false, -0.3, 0.04});
  EXPECT_GT(s.elevation, rp.elevation_trigger);
  EXPECT_TRUE(leg_reflex(rp, Leg::R1, s).elevate);
  error_integrator_step(p, s, {true, -0.3, 0.04});
  EXPECT_EQ(s.elevation, 0.0);
  EXPECT_FALSE(leg_reflex(rp, Leg::R1, s).elevate);
}

TEST(ErrorIntegrator, WarmupSuppressesEverything) {
  ErrorIntegratorParams p;
  p.warmup_steps = 50;
  ErrorIntegratorState s;
  for (int i = 0; i < 50; ++i) error_integrator_step(p, s, {true, 1.0, 0.09});
  EXPECT_EQ(s.drive, 0.0);
  EXPECT_TRUE(warmed_up(p, s));
  error_integrator_step(p, s, {true, 1.0, 0.09});
  EXPECT_GT(s.drive, 0.0);
}

TEST(Reflexes, SearchingNeedsTwoStancesWithoutGroundAndDepressesTheLeg) {
  const auto p = no_warmup();
  ReflexParams rp;
  ErrorIntegratorState s;
  for (int i = 0; i < 10; ++i) error_integrator_step(p, s, {true, 0.8, 0.06});
  EXPECT_FALSE(leg_reflex(rp, Leg::R2, s).searching);  // A_prev still 0
  error_integrator_step(p, s, {false, 0.0, 0.06});
  for (int i = 0; i < 10; ++i) error_integrator_step(p, s, {true, 0.8, 0.06});
  const auto front = leg_reflex(rp, Leg::R2, s);
  EXPECT_TRUE(front.searching);
  EXPECT_LT(front.ctr_offset_deg, 0.0);
  EXPECT_GT(front.fti_offset_deg, 0.0);
  EXPECT_GE(front.ctr_offset_deg, -rp.max_ctr_offset_deg);
  const auto hind = leg_reflex(rp, Leg::R3, s);
  EXPECT_LE(std::abs(hind.ctr_offset_deg), std::abs(front.ctr_offset_deg));
  rp.searching = false;
  EXPECT_FALSE(leg_reflex(rp, Leg::R2, s).searching);
}

}  // namespace
}  // namespace neurohex::control
