#include "neurohex/control/controller.hpp"

#include <gtest/gtest.h>

#include <deque>

#include "neurohex/core/error.hpp"

namespace neurohex::control {
namespace {

/// A synthetic robot: each foot is loaded exactly when the CPG said stance `lag` steps ago.
class SyntheticFeet {
 public:
  explicit SyntheticFeet(int lag) : lag_(lag) {}
  SensorFrame frame(const std::array<bool, kLegCount>& stance) {
    history_.push_back(stance);
    if (static_cast<int>(history_.size()) > lag_ + 1) history_.pop_front();
    SensorFrame f;
    for (std::size_t i = 0; i < kLegCount; ++i) f.foot_contact[i] = history_.front()[i] ? 1.0 : 0.0;
    return f;
  }

 private:
  int lag_;
  std::deque<std::array<bool, kLegCount>> history_;
};

Controller trained_controller(cpg::Gait gait, int steps) {
  ControllerParams p;
  Controller c(p, gait, 7);
  SyntheticFeet feet(2);
  std::array<bool, kLegCount> stance{};
  stance.fill(true);
  for (int t = 0; t < steps; ++t) {
    c.step(feet.frame(stance));
    stance = c.cpg_output().stance;
  }
  c.set_learning(false);
  return c;
}

TEST(Controller, LearnsToPredictTheFootSignal) {
  auto c = trained_controller(cpg::Gait::Tetrapod, 3000);
  SyntheticFeet feet(2);
  std::array<bool, kLegCount> stance = c.cpg_output().stance;
  double sq = 0.0;
  int n = 0;
  for (int t = 0; t < 600; ++t) {
    c.step(feet.frame(stance));
    stance = c.cpg_output().stance;
    if (t < 10) continue;
    for (const auto& leg : c.telemetry().legs) {
      sq += leg.fm.error * leg.fm.error;
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(sq / n), 0.25);
}

TEST(Controller, LostGroundInStanceGivesPositiveErrorAndSearching) {
  auto c = trained_controller(cpg::Gait::Tetrapod, 3000);
  SyntheticFeet feet(2);
  std::array<bool, kLegCount> stance = c.cpg_output().stance;
  bool searched = false;
  double max_error = 0.0;
  for (int t = 0; t < 400; ++t) {
    auto frame = feet.frame(stance);
    frame.foot_contact[leg_index(Leg::R1)] = 0.0;  // R1 steps into a hole, every stance
    c.step(frame);
    stance = c.cpg_output().stance;
    const auto& r1 = c.telemetry().legs[leg_index(Leg::R1)];
    if (r1.stance) max_error = std::max(max_error, r1.fm.filtered_error);
    if (r1.reflex.searching) {
      searched = true;
      EXPECT_LT(r1.reflex.ctr_offset_deg, 0.0);  // depress
      EXPECT_GT(r1.reflex.fti_offset_deg, 0.0);  // extend
    }
    EXPECT_FALSE(c.telemetry().legs[leg_index(Leg::R2)].reflex.searching) << "step " << t;
  }
  EXPECT_GT(max_error, 0.45);
  EXPECT_TRUE(searched);
}

TEST(Controller, HitInSwingGivesNegativeErrorAndElevation) {
  auto c = trained_controller(cpg::Gait::Wave, 3000);
  SyntheticFeet feet(2);
  std::array<bool, kLegCount> stance = c.cpg_output().stance;
  bool elevated = false;
  double min_error = 0.0;
  for (int t = 0; t < 400; ++t) {
    auto frame = feet.frame(stance);
    frame.foot_contact[leg_index(Leg::L1)] = 1.0;  // L1 meets resistance, also in swing
    c.step(frame);
    stance = c.cpg_output().stance;
    const auto& l1 = c.telemetry().legs[leg_index(Leg::L1)];
    if (!l1.stance) min_error = std::min(min_error, l1.fm.filtered_error);
    elevated |= l1.reflex.elevate;
  }
  EXPECT_LT(min_error, -0.1);
  EXPECT_TRUE(elevated);
}

TEST(Controller, PureCpgAndAdaptiveAgreeUntilTheFirstEvent) {
  ControllerParams full;
  ControllerParams pure;
  pure.ablation.adaptation = false;
  Controller a(full, cpg::Gait::Caterpillar, 3);
  Controller b(pure, cpg::Gait::Caterpillar, 3);
  SyntheticFeet feet_a(2);
  SyntheticFeet feet_b(2);
  std::array<bool, kLegCount> sa{}, sb{};
  sa.fill(true);
  sb.fill(true);
  int compared = 0;
  for (int t = 0; t < 2000; ++t) {
    const auto ca = a.step(feet_a.frame(sa));
    const auto cb = b.step(feet_b.frame(sb));
    sa = a.cpg_output().stance;
    sb = b.cpg_output().stance;
    ASSERT_EQ(ca.target_rad, cb.target_rad) << "diverged at step " << t;
    ++compared;
    if (a.telemetry().adaptive_event) break;
  }
  EXPECT_GT(compared, 300);  // at least the warm-up
}

TEST(Controller, EveryGaitPresetHasATrainedOutput) {
  // Flat ground's default gait is tripod: the adaptive controller must run it.
  for (const auto& [gait, name] : cpg::enum_names(cpg::Gait{})) {
    EXPECT_TRUE(gait_output(gait).has_value()) << name;
  }
  ControllerParams p;
  EXPECT_NO_THROW(Controller(p, cpg::Gait::Tripod, 1));
  EXPECT_EQ(Controller(p, cpg::Gait::Tripod, 1).models()[0].network().outputs(),
            static_cast<int>(kTrainedGaits.size()));
}

TEST(Controller, AGaitBeyondTheNetworksOutputsIsAnInputError) {
  // Networks with the three outputs of an older build (wave, tetrapod, caterpillar).
  ControllerParams p;
  const auto models = [&] {
    std::array<LegForwardModel, kLegCount> m = Controller(p, cpg::Gait::Wave, 1).models();
    for (std::size_t i = 0; i < kLegCount; ++i)
      m[i] = LegForwardModel(p.forward_model, 3, leg_seed(1, static_cast<int>(i)));
    return m;
  };
  Controller c(p, cpg::Gait::Wave, models());
  EXPECT_NO_THROW(c.set_gait(cpg::Gait::Caterpillar));
  try {
    c.set_gait(cpg::Gait::Tripod);
    ADD_FAILURE() << "tripod accepted without an output";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("outputs for: wave, tetrapod, caterpillar"), std::string::npos) << what;
    EXPECT_NE(what.find("neurohex train"), std::string::npos) << what;
  }
  EXPECT_EQ(c.gait(), cpg::Gait::Caterpillar);  // a refused change leaves the gait as it was
  EXPECT_THROW(Controller(p, cpg::Gait::Tripod, models()), InputError);
  p.ablation.adaptation = false;
  EXPECT_NO_THROW(Controller(p, cpg::Gait::Tripod, models()));
}

TEST(Controller, SixLegsHaveDifferentReservoirs) {
  ControllerParams p;
  Controller c(p, cpg::Gait::Wave, 1);
  const auto& w0 = c.models()[0].network().reservoir();
  const auto& w1 = c.models()[1].network().reservoir();
  EXPECT_FALSE(w0.weights().isApprox(w1.weights()));
}

}  // namespace
}  // namespace neurohex::control
