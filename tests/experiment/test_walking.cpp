// Issue 4 "what it must show" on flat ground: every gait walks, tripod beats wave, the foot
// signal follows the CPG's stance flag. Each gait is simulated once (810 steps) and shared.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "neurohex/experiment/runner.hpp"

namespace neurohex::experiment {
namespace {

constexpr long long kSteps = 810;  // 30 s
constexpr double kMinDistanceM = 0.6;
constexpr double kMaxAngleDeg = 20.0;
constexpr double kMinAgreement = 0.85;
constexpr int kMaxLag = 3;

const RunResult& flat_run(const std::string& gait) {
  static std::map<std::string, RunResult> cache;
  auto it = cache.find(gait);
  if (it == cache.end()) {
    RunConfig c;
    c.scenario = sim::TerrainKind::Flat;
    c.gait = gait;
    c.steps = kSteps;
    c.seed = 7;
    c.agent.ablation.adaptation = false;  // the pure CPG
    RunOptions o;
    o.record_series = false;
    o.agreement_max_lag = kMaxLag;
    it = cache.emplace(gait, run_scenario(c, o)).first;
  }
  return it->second;
}

class FlatGait : public ::testing::TestWithParam<std::string> {};

TEST_P(FlatGait, WalksAtLeast60cmStraightAndUpright) {
  const RunResult& r = flat_run(GetParam());
  ASSERT_EQ(r.status, "ok") << r.error;
  EXPECT_EQ(r.steps_done, kSteps);
  EXPECT_GE(r.metrics.distance_m, kMinDistanceM);
  EXPECT_FALSE(r.flipped);
  EXPECT_LE(std::abs(r.metrics.heading_change_deg), kMaxAngleDeg);
  EXPECT_LE(r.metrics.max_roll_deg, kMaxAngleDeg);
  EXPECT_LE(r.metrics.max_pitch_deg, kMaxAngleDeg);
  EXPECT_GT(r.metrics.rear_com_final_m[2], 0.05) << "walks on its legs, not on its belly";
  EXPECT_FALSE(r.success.has_value()) << "flat has no success criterion";
  ASSERT_TRUE(r.metrics.cost_of_transport.has_value());
  EXPECT_GT(*r.metrics.cost_of_transport, 0.0);
}

TEST_P(FlatGait, FootContactFollowsTheStanceFlag) {
  const RunResult& r = flat_run(GetParam());
  EXPECT_LE(r.agreement.best_lag_steps, kMaxLag);
  EXPECT_GE(r.agreement.best_fraction, kMinAgreement)
      << "zero-lag " << r.agreement.zero_lag_fraction << ", best lag "
      << r.agreement.best_lag_steps;
}

INSTANTIATE_TEST_SUITE_P(Gaits, FlatGait,
                         ::testing::Values("wave", "tetrapod", "caterpillar", "tripod"));

TEST(FlatWalking, TripodGoesAtLeastTwiceAsFarAsWave) {
  EXPECT_GE(flat_run("tripod").metrics.distance_m, 2.0 * flat_run("wave").metrics.distance_m);
}

}  // namespace
}  // namespace neurohex::experiment
