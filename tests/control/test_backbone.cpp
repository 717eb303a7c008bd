#include <gtest/gtest.h>

#include <string>

#include "neurohex/control/backbone_climb.hpp"
#include "neurohex/control/backbone_gap.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::control {
namespace {

std::array<ErrorIntegratorState, kLegCount> legs_with_front_drive(double a_prev) {
  std::array<ErrorIntegratorState, kLegCount> legs{};
  legs[leg_index(Leg::R1)].drive_prev = a_prev;
  legs[leg_index(Leg::L1)].drive_prev = a_prev;
  return legs;
}

TEST(GapBackbone, IdleOnFlatGround) {
  GapBackboneParams p;
  GapBackboneState s;
  const auto out = gap_backbone_step(p, s, legs_with_front_drive(10.0));
  EXPECT_EQ(out.phase, GapPhase::Idle);
  EXPECT_DOUBLE_EQ(out.bj_command, p.normal_command);
}

TEST(GapBackbone, LeansUpThenDownThenNormal) {
  GapBackboneParams p;
  GapBackboneState s;
  const auto lost = legs_with_front_drive(400.0);
  const auto up = gap_backbone_step(p, s, lost);
  EXPECT_EQ(up.phase, GapPhase::LeanUp);
  EXPECT_NEAR(up.bj_command, p.normal_command + p.drive_cap / p.up_divisor, 1e-12);
  EXPECT_GT(up.tc_max_shift[leg_index(Leg::R1)], 0.0);
  EXPECT_LE(up.tc_max_shift[leg_index(Leg::R1)], p.tc_shift_max);
  const auto calm = legs_with_front_drive(0.0);  // the sequence runs on without the trigger
  GapBackboneOutput out;
  for (int i = 1; i < p.up_steps + 1; ++i) out = gap_backbone_step(p, s, calm);
  EXPECT_EQ(out.phase, GapPhase::BendDown);
  EXPECT_DOUBLE_EQ(out.bj_command, p.down_command);
  for (int i = p.up_steps + 1; i < p.down_end_step + 1; ++i) out = gap_backbone_step(p, s, calm);
  EXPECT_EQ(out.phase, GapPhase::Normal);
  for (int i = p.down_end_step + 1; i < p.sequence_steps + 1; ++i)
    out = gap_backbone_step(p, s, calm);
  EXPECT_EQ(gap_backbone_step(p, s, calm).phase, GapPhase::Idle);
}

TEST(GapBackbone, MiddleLegsStandBackOnlyWhileTheSequenceRuns) {
  GapBackboneParams p;
  p.stroke_shift_deg = {5.0, -30.0, -7.0};
  GapBackboneState s;
  const auto idle = gap_backbone_step(p, s, legs_with_front_drive(0.0));
  for (const double d : idle.tc_stroke_shift_deg) EXPECT_DOUBLE_EQ(d, 0.0);
  const auto running = gap_backbone_step(p, s, legs_with_front_drive(400.0));
  EXPECT_DOUBLE_EQ(running.tc_stroke_shift_deg[leg_index(Leg::R1)], 5.0);
  EXPECT_DOUBLE_EQ(running.tc_stroke_shift_deg[leg_index(Leg::L2)], -30.0);
  EXPECT_DOUBLE_EQ(running.tc_stroke_shift_deg[leg_index(Leg::R3)], -7.0);
  int running_steps = 1;
  GapBackboneOutput out = running;
  while (out.phase != GapPhase::Idle && running_steps <= p.sequence_steps) {
    EXPECT_DOUBLE_EQ(out.tc_stroke_shift_deg[leg_index(Leg::R2)], -30.0);
    out = gap_backbone_step(p, s, legs_with_front_drive(0.0));
    if (out.phase != GapPhase::Idle) ++running_steps;
  }
  EXPECT_EQ(running_steps, p.sequence_steps);
  for (const double d : out.tc_stroke_shift_deg) EXPECT_DOUBLE_EQ(d, 0.0);
}

TEST(GapBackbone, OneFrontLegOverTheGapIsEnoughToStart) {
  // At a wide gap one front foot can still touch the near edge (A_prev 0) while the other
  // misses the ground (A_prev ≈ 40): the default trigger starts the sequence on their mean.
  GapBackboneParams p;
  GapBackboneState s;
  auto legs = legs_with_front_drive(0.0);
  legs[leg_index(Leg::L1)].drive_prev = 40.0;
  EXPECT_EQ(gap_backbone_step(p, s, legs).phase, GapPhase::LeanUp);
}

TEST(GapBackbone, RefusesAStrokeShiftBeyondTheJointRange) {
  GapBackboneParams p;
  p.stroke_shift_deg[1] = -90.0;
  try {
    p.validate("agent.gap");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stroke_shift_deg"), std::string::npos) << e.what();
  }
}

TEST(ClimbBackbone, ObstacleAheadTiltsUp) {
  ClimbBackboneParams p;
  ClimbBackboneState s;
  ClimbBackboneInput in;
  in.range = {0.6, 0.6};
  ClimbBackboneOutput out;
  for (int i = 0; i < 100; ++i) out = climb_backbone_step(p, s, in);
  EXPECT_GT(out.bj_command, 0.5);
  EXPECT_LE(out.bj_command, p.bj_max);
}

TEST(ClimbBackbone, FrontFeetInAirWithNothingAheadTiltDown) {
  ClimbBackboneParams p;
  ClimbBackboneState s;
  ClimbBackboneInput in;
  in.front_foot_target = 0.95;
  ClimbBackboneOutput out;
  for (int i = 0; i < 40; ++i) out = climb_backbone_step(p, s, in);
  EXPECT_TRUE(out.feet_in_air);
  EXPECT_LT(out.bj_command, p.rest_command - 0.1);
}

TEST(ClimbBackbone, DownTiltedBackboneReturnsTowardNormal) {
  ClimbBackboneParams p;
  ClimbBackboneState s;
  s.n4 = -0.5;
  ClimbBackboneInput in;
  in.bj_angle = -0.5;
  s.angle = -0.5;
  const double before = s.n4;
  for (int i = 0; i < 10; ++i) climb_backbone_step(p, s, in);
  EXPECT_GT(s.n4, before);  // the [fix]ed N2 fires
}

TEST(ClimbBackbone, RangeDelayShiftsTheSignal) {
  ClimbBackboneParams p;
  p.range_delay_steps = 20;
  ClimbBackboneState s;
  ClimbBackboneInput in;
  in.range = {1.0, 1.0};
  for (int i = 0; i < 20; ++i) EXPECT_DOUBLE_EQ(climb_backbone_step(p, s, in).obstacle, 0.0);
  EXPECT_GT(climb_backbone_step(p, s, in).obstacle, 0.0);
}

}  // namespace
}  // namespace neurohex::control
