#include "neurohex/experiment/training.hpp"

#include <gtest/gtest.h>

#include "neurohex/experiment/adaptive_agent.hpp"

namespace neurohex::experiment {
namespace {

TrainConfig small_config() {
  TrainConfig c;
  c.steps_per_gait = 300;
  c.transition_steps = 100;
  c.eval_steps = 150;
  c.seed = 4;
  return c;
}

/// The worst leg's NRMSE of `models` walking `gait` from rest on flat ground: the start of
/// `seed`, `transition` steps unscored, then `eval` steps scored, learning off.
std::array<double, kLegCount> from_rest(const TrainConfig& config,
                                        std::array<control::LegForwardModel, kLegCount> models,
                                        cpg::Gait gait, std::uint64_t seed) {
  sim::World world(config.world);
  control::ControllerParams cp = config.controller;
  cp.ablation.adaptation = false;
  for (auto& m : models) m.reset_state();
  control::Controller controller(cp, gait, std::move(models));
  SensorFrame frame = world.reset(seed);
  std::array<PredictionStats, kLegCount> stats{};
  for (long t = 0; t < config.transition_steps + config.eval_steps; ++t) {
    frame = world.step(controller.step(frame));
    if (t < config.transition_steps) continue;
    for (std::size_t i = 0; i < kLegCount; ++i) {
      stats[i].add(controller.telemetry().legs[i].fm.target,
                   controller.telemetry().legs[i].fm.prediction);
    }
  }
  std::array<double, kLegCount> out{};
  for (std::size_t i = 0; i < kLegCount; ++i) out[i] = stats[i].nrmse();
  return out;
}

TEST(Training, EachGaitIsMeasuredFromRestExactlyAsARunStartsIt) {
  const TrainConfig config = small_config();
  ASSERT_TRUE(config.restart_each_gait) << "the default protocol starts every block from rest";
  const TrainResult r = train_forward_models(config, false);
  EXPECT_EQ(r.log.at("restart_each_gait"), true);
  // Blocks: learn wave, tetrapod, caterpillar, tripod (0–3), then measure them (4–7); block
  // k > 0 starts from the start pose of seed + k.
  const auto seed = static_cast<std::uint64_t>(config.seed);
  const std::uint64_t learning_blocks = control::kTrainedGaits.size();
  for (std::size_t g = 0; g < control::kTrainedGaits.size(); ++g) {
    const auto again = from_rest(config, r.controller->models(), control::kTrainedGaits[g],
                                 seed + learning_blocks + g);
    for (std::size_t i = 0; i < kLegCount; ++i) {
      EXPECT_EQ(again[i], r.nrmse[g][i]) << "gait " << g << " leg " << i;
    }
  }
}

TEST(Training, WalkingOnFromTheLastGaitMeasuresSomethingElse) {
  TrainConfig config = small_config();
  config.restart_each_gait = false;
  const TrainResult on = train_forward_models(config, false);
  EXPECT_EQ(on.log.at("restart_each_gait"), false);
  const TrainResult rest = train_forward_models(small_config(), false);
  EXPECT_NE(on.nrmse[2][0], rest.nrmse[2][0]);
}

}  // namespace
}  // namespace neurohex::experiment
