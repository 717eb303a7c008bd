// The behaviour selector alone: on recorded sensor frames (no simulation, no course: only what
// the controller sensed in a recorded run) it makes the recorded run's decisions; hysteresis;
// parameter validation.
//
// tests/control/data/selector_frames.csv is the selector's input of every step of
//   neurohex run --scenario course --course mixed --gait auto --weights W --seed 2
// (W = neurohex train --out W --seed 1): from its series.csv, the step's sensor frame
// (range.left, range.right, pitch_deg of the row before: the series logs the frame each world
// step returns) and the controller's A_prev of the six legs, with the gait the run chose.
// scripts/selector-frames NEUROHEX W writes it.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "neurohex/control/gait_selector.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::control {
namespace {

struct Frame {
  GaitSelectorInput in;
  std::string gait;
};

std::vector<Frame> recorded_frames() {
  std::ifstream f(std::string(NEUROHEX_TEST_DATA_DIR) + "/selector_frames.csv");
  std::string line;
  std::getline(f, line);  // header
  std::vector<Frame> out;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() != 10) continue;
    Frame fr;
    fr.in.range = {std::stod(cells[0]), std::stod(cells[1])};
    fr.in.pitch_rad = std::stod(cells[2]) * std::numbers::pi / 180.0;
    for (std::size_t i = 0; i < kLegCount; ++i) fr.in.drive_prev[i] = std::stod(cells[3 + i]);
    fr.gait = cells[9];
    out.push_back(fr);
  }
  return out;
}

TEST(GaitSelector, RecordedFramesAloneGiveTheRecordedRunsGaits) {
  const auto frames = recorded_frames();
  ASSERT_GT(frames.size(), 1000u);
  const GaitSelectorParams p;
  GaitSelectorState s;
  std::vector<std::string> changes;
  int mismatches = 0;
  std::size_t first_mismatch = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto out = gait_selector_step(p, s, frames[i].in);
    if (out.changed) changes.emplace_back(cpg::gait_name(out.gait));
    if (std::string(cpg::gait_name(out.gait)) != frames[i].gait && mismatches++ == 0) {
      first_mismatch = i;
    }
  }
  EXPECT_EQ(mismatches, 0) << "first at frame " << first_mismatch;
  // The run went caterpillar → wave (climbing) → caterpillar → wave, as the frames say.
  ASSERT_GE(changes.size(), 3u);
  EXPECT_NE(std::find(changes.begin(), changes.end(), "caterpillar"), changes.end());
  EXPECT_NE(std::find(changes.begin(), changes.end(), "wave"), changes.end());
}

TEST(GaitSelector, OneNoisyStepDoesNotSwitch) {
  const GaitSelectorParams p;
  GaitSelectorState s;
  GaitSelectorInput quiet, riser;
  riser.range = {0.8, 0.7};
  for (int k = 0; k < 10; ++k) {
    // a riser seen for fewer steps than confirm_steps, then nothing
    for (int j = 0; j < p.confirm_steps - 1; ++j)
      EXPECT_FALSE(gait_selector_step(p, s, riser).changed);
    EXPECT_FALSE(gait_selector_step(p, s, quiet).changed);
  }
  EXPECT_EQ(s.behaviour, Behaviour::Cruise);
  GaitSelectorOutput out;
  for (int j = 0; j < p.confirm_steps; ++j) out = gait_selector_step(p, s, riser);
  EXPECT_TRUE(out.changed);
  EXPECT_EQ(out.gait, cpg::Gait::Wave);
  EXPECT_EQ(out.backbone, BackboneMode::Climb);
  EXPECT_EQ(out.cause, SelectorCause::Range);
  // Level and nothing seen: climbing ends only after climb_hold_steps.
  for (int j = 0; j < p.climb_hold_steps - 1; ++j)
    EXPECT_FALSE(gait_selector_step(p, s, quiet).changed);
  out = gait_selector_step(p, s, quiet);
  EXPECT_TRUE(out.changed);
  EXPECT_EQ(out.gait, p.cruise_gait);
  EXPECT_EQ(out.backbone, BackboneMode::None);
}

TEST(GaitSelector, ARiserSeenWhileALegLostGroundIsNotClimbed) {
  // Crossing a gap, the body pitches and the rays read the ground beyond as a riser while the
  // middle legs find no ground: no climbing then. The same view from firm ground is a riser.
  const GaitSelectorParams p;
  GaitSelectorState s;
  GaitSelectorInput crossing;
  crossing.range = {0.6, 0.4};
  crossing.drive_prev[static_cast<std::size_t>(leg_index(Leg::R2))] = 1.5 * p.gap_enter;
  for (int j = 0; j < 3 * p.confirm_steps; ++j) gait_selector_step(p, s, crossing);
  EXPECT_EQ(s.behaviour, Behaviour::Cruise);
  GaitSelectorInput firm = crossing;
  firm.drive_prev.fill(0.5 * p.gap_enter);
  GaitSelectorOutput out;
  for (int j = 0; j < p.confirm_steps; ++j) out = gait_selector_step(p, s, firm);
  EXPECT_TRUE(out.changed);
  EXPECT_EQ(out.gait, p.climb_gait);
  EXPECT_EQ(out.cause, SelectorCause::Range);
}

TEST(GaitSelector, FlatGroundGlimpsesBelowRangeExitEndClimbing) {
  // The rays dip with the stride's pitch and catch the ground far ahead: readings up to
  // range_exit do not hold the climb mode.
  const GaitSelectorParams p;
  GaitSelectorState s;
  GaitSelectorInput riser, glimpse;
  riser.range = {0.8, 0.7};
  for (int j = 0; j < p.confirm_steps; ++j) gait_selector_step(p, s, riser);
  ASSERT_EQ(s.behaviour, Behaviour::Climb);
  glimpse.range = {0.9 * p.range_exit, 0.0};
  GaitSelectorOutput out;
  for (int j = 0; j < p.climb_hold_steps; ++j) out = gait_selector_step(p, s, glimpse);
  EXPECT_TRUE(out.changed);
  EXPECT_EQ(s.behaviour, Behaviour::Cruise);
}

TEST(GaitSelector, BothFrontLegsDroppingNoseDownMeanAGap) {
  const GaitSelectorParams p;
  GaitSelectorState s;
  GaitSelectorInput one_leg, level, nose_down;
  one_leg.drive_prev[static_cast<std::size_t>(leg_index(Leg::R1))] = 100;
  one_leg.pitch_rad = -15.0 * std::numbers::pi / 180.0;
  for (int j = 0; j < 3 * p.confirm_steps; ++j) gait_selector_step(p, s, one_leg);
  EXPECT_EQ(s.behaviour, Behaviour::Cruise);
  // Both front legs lose ground with the body level: uneven ground, not a gap.
  level = one_leg;
  level.drive_prev[static_cast<std::size_t>(leg_index(Leg::L1))] = 100;
  level.pitch_rad = -0.5 * p.gap_pitch_deg * std::numbers::pi / 180.0;
  for (int j = 0; j < 3 * p.confirm_steps; ++j) gait_selector_step(p, s, level);
  EXPECT_EQ(s.behaviour, Behaviour::Cruise);
  // ... and with the front sinking nose-down past gap_pitch_deg: a gap.
  nose_down = level;
  nose_down.pitch_rad = -1.5 * p.gap_pitch_deg * std::numbers::pi / 180.0;
  GaitSelectorOutput out;
  for (int j = 0; j < p.confirm_steps; ++j) out = gait_selector_step(p, s, nose_down);
  EXPECT_EQ(out.gait, cpg::Gait::Caterpillar);
  EXPECT_EQ(out.backbone, BackboneMode::Gap);
  EXPECT_EQ(out.cause, SelectorCause::FrontDrive);
}

TEST(GaitSelector, ValidateNamesTheKey) {
  GaitSelectorParams p;
  p.range_exit = 0.5;  // above range_enter
  try {
    p.validate("selector");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("range_exit"), std::string::npos);
  }
}

}  // namespace
}  // namespace neurohex::control
