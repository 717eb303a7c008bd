// Terrain soak: 10⁵ control steps (62 min simulated) on each terrain with the full
// controller learning online from fresh reservoirs: the simulation never becomes unstable,
// the controller never throws, and the forward models stay finite. Walking off a platform's end
// or flipping is allowed: the test is about numerics, not about the scenario. Label "soak"
// (scripts/test-sanitize leaves it out: under ASan it would take most of CI's time).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "neurohex/experiment/adaptive_agent.hpp"
#include "neurohex/experiment/runner.hpp"

namespace neurohex::experiment {
namespace {

constexpr long long kSteps = 100'000;

class TerrainSoak : public ::testing::TestWithParam<sim::TerrainKind> {};

TEST_P(TerrainSoak, HundredThousandLearningStepsStayStable) {
  RunConfig config;
  config.scenario = GetParam();
  config.steps = kSteps;
  config.seed = 4;
  // Flat's default gait (tripod) has no trained output; walk it with tetrapod.
  if (!control::gait_output(config.resolved_gait())) config.gait = "tetrapod";
  config.learn_online = true;
  const std::unique_ptr<Agent> base = make_agent(config);
  auto& agent = dynamic_cast<AdaptiveAgent&>(*base);
  RunOptions options;
  options.record_series = false;
  const RunResult r = run_scenario(config, agent, options);
  EXPECT_EQ(r.status, "ok") << r.error;
  EXPECT_EQ(r.steps_done, kSteps);
  for (const auto& m : agent.controller().models()) {
    EXPECT_TRUE(m.network().readout().weights().allFinite());
    EXPECT_TRUE(m.learning()) << "no leg was silenced by a fault";
  }
  EXPECT_FALSE(r.summary.at("faults").at("any")) << r.summary.at("faults").dump();
  std::cout << sim::terrain_name(GetParam()) << ": " << r.steps_done << " steps, distance "
            << r.metrics.distance_m << " m, flipped " << r.flipped << ", cpu " << r.cpu_time_s
            << " s\n";
}

INSTANTIATE_TEST_SUITE_P(AllTerrains, TerrainSoak,
                         ::testing::Values(sim::TerrainKind::Flat, sim::TerrainKind::Gap,
                                           sim::TerrainKind::Obstacle, sim::TerrainKind::Stairs,
                                           sim::TerrainKind::Uneven),
                         [](const auto& p) { return std::string(sim::terrain_name(p.param)); });

}  // namespace
}  // namespace neurohex::experiment
