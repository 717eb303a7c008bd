// The runner: summary fields and JSON types, outputs, determinism, instability, success judge,
// contact agreement meter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "neurohex/core/series_io.hpp"
#include "neurohex/experiment/runner.hpp"
#include "neurohex/sim/success.hpp"

namespace neurohex::experiment {
namespace {

RunConfig short_config(sim::TerrainKind kind, long long steps = 60) {
  RunConfig c;
  c.scenario = kind;
  c.steps = steps;
  c.seed = 3;
  c.agent.ablation.adaptation = false;  // the pure CPG
  return c;
}

TEST(Runner, SummaryHasEveryFieldWithItsJsonType) {
  const RunResult r = run_scenario(short_config(sim::TerrainKind::Gap));
  const auto& s = r.summary;
  for (const char* key : {"scenario", "gait"}) EXPECT_TRUE(s.at(key).is_string()) << key;
  for (const char* key : {"seed", "steps"}) EXPECT_TRUE(s.at(key).is_number_integer()) << key;
  for (const char* key :
       {"sim_time_s", "wall_time_s", "realtime_factor", "distance_m", "lateral_drift_m",
        "heading_change_deg", "max_roll_deg", "max_pitch_deg", "energy_j"}) {
    EXPECT_TRUE(s.at(key).is_number()) << key;
  }
  EXPECT_TRUE(s.at("flipped").is_boolean());
  EXPECT_TRUE(s.at("success").is_boolean()) << "gap has a criterion";
  EXPECT_TRUE(s.at("cost_of_transport").is_number() || s.at("cost_of_transport").is_null());
  for (const char* key : {"x_m", "z_m"}) EXPECT_TRUE(s.at("rear_com_final").at(key).is_number());
  for (const char* key : {"x_m", "y_m", "heading_deg"}) {
    EXPECT_TRUE(s.at("start").at(key).is_number());
  }
  for (const char* key : {"feature_start_x_m", "feature_end_x_m", "top_z_m", "gap_width_m"}) {
    EXPECT_TRUE(s.at("terrain").at(key).is_number()) << key;
  }
  for (const char* key : {"mass_kg", "leg_torque_limit_nm", "bj_torque_limit_nm",
                          "max_joint_speed_rad_s", "foot_friction", "timestep_s"}) {
    EXPECT_TRUE(s.at("robot").at(key).is_number()) << key;
  }
  EXPECT_EQ(s.at("scenario"), "gap");
  EXPECT_EQ(s.at("gait"), "caterpillar") << "model.md §6 gait of the gap";
  EXPECT_EQ(s.at("steps"), 60);
  EXPECT_NEAR(s.at("sim_time_s").get<double>(), 60 * kControlStepS, 1e-9);
  EXPECT_NEAR(s.at("robot").at("mass_kg").get<double>(), 7.8, 1e-9);
  EXPECT_LE(s.at("start").at("x_m").get<double>(), -0.3 - 0.215 + 1e-12);
  EXPECT_TRUE(
      run_scenario(short_config(sim::TerrainKind::Flat, 5)).summary.at("success").is_null());
}

TEST(Runner, DefaultStepsAreTheScenarioTimeLimit) {
  RunConfig c;
  c.scenario = sim::TerrainKind::Gap;
  EXPECT_EQ(c.resolved_steps(), 1620);  // 60 s
  c.scenario = sim::TerrainKind::Stairs;
  EXPECT_EQ(c.resolved_steps(), 3240);  // 120 s
  c.scenario = sim::TerrainKind::Flat;
  EXPECT_EQ(c.resolved_steps(), 810);
}

TEST(Runner, SameSeedSameRunDifferentSeedDifferentStart) {
  const RunResult a = run_scenario(short_config(sim::TerrainKind::Uneven));
  const RunResult b = run_scenario(short_config(sim::TerrainKind::Uneven));
  EXPECT_EQ(a.series_csv.substr(a.series_csv.find('\n')),
            b.series_csv.substr(b.series_csv.find('\n')));
  EXPECT_EQ(a.metrics.distance_m, b.metrics.distance_m);
  RunConfig other = short_config(sim::TerrainKind::Uneven);
  other.seed = 4;
  const RunResult c = run_scenario(other);
  EXPECT_NE(a.start.x_m, c.start.x_m);
  EXPECT_NE(a.metrics.rear_com_final_m, c.metrics.rear_com_final_m);
}

TEST(Runner, WritesConfigSeriesAndSummaryThatReproduceTheRun) {
  const auto dir = std::filesystem::temp_directory_path() / "neurohex_test_runner_out";
  std::filesystem::remove_all(dir);
  RunConfig c = short_config(sim::TerrainKind::Obstacle, 40);
  c.world.terrain.obstacle_height_m = 0.1;
  const RunResult r = run_scenario(c);
  write_run_outputs(dir, c, r);
  for (const char* f : {"config.yaml", "series.csv", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  const std::string csv = read_text_file((dir / "series.csv").string());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 41) << "header + one row per step";
  EXPECT_NE(csv.find("target.R1.TC"), std::string::npos);
  EXPECT_NE(csv.find("contact.L3"), std::string::npos);
  RunConfig again;
  load_run_config((dir / "config.yaml").string(), again);
  EXPECT_FALSE(again.agent.ablation.adaptation);
  EXPECT_EQ(again.world.terrain.obstacle_height_m, 0.1);
  const RunResult r2 = run_scenario(again);
  EXPECT_EQ(r2.metrics.rear_com_final_m, r.metrics.rear_com_final_m);
  std::filesystem::remove_all(dir);
}

TEST(Runner, SeriesLogsTheHeadingKeepersSteering) {
  RunConfig c = short_config(sim::TerrainKind::Flat, 400);
  c.gait = "tetrapod";  // chiral: the keeper has to steer within a few strides
  const RunResult r = run_scenario(c);
  const std::string& csv = r.series_csv;
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",yaw_deg,steer.I3,steer.I4"), std::string::npos);
  // The last row's I3, I4: one side raised above −1 (steering), the other at −1.
  const std::size_t last = csv.rfind('\n', csv.size() - 2) + 1;
  std::vector<double> row;
  std::stringstream line(csv.substr(last));
  for (std::string cell; std::getline(line, cell, ',');) row.push_back(std::stod(cell));
  const auto col = [&](const std::string& name) {
    const std::string before = header.substr(0, header.find("," + name + ","));
    return static_cast<std::size_t>(std::count(before.begin(), before.end(), ',') + 1);
  };
  const double i3 = row[col("steer.I3")];
  const double i4 = row[col("steer.I4")];
  EXPECT_GT(std::max(i3, i4), -0.99) << "the keeper steers";
  EXPECT_EQ(std::min(i3, i4), -1.0) << "only one side is raised";
}

class NanAgent final : public Agent {
 public:
  void reset(std::uint64_t) override {}
  MotorCommand step(const SensorFrame&) override {
    MotorCommand c;
    if (++t_ > 5) c.target_rad[3] = std::numeric_limits<double>::quiet_NaN();
    return c;
  }
  AgentReport report() const override { return {}; }
  std::string name() const override { return "nan"; }

 private:
  int t_ = 0;
};

TEST(Runner, AnInstabilityEndsTheRunWithAClearStatus) {
  NanAgent agent;
  const RunResult r = run_scenario(short_config(sim::TerrainKind::Gap), agent);
  EXPECT_EQ(r.status, "unstable");
  EXPECT_NE(r.error.find("not finite"), std::string::npos) << r.error;
  EXPECT_EQ(r.steps_done, 5);
  EXPECT_EQ(r.success, std::optional<bool>(false));
  EXPECT_EQ(run_exit_code(r), kExitFailed);
  EXPECT_EQ(r.summary.at("status"), "unstable");
}

TEST(Runner, BadConfigIsRefusedBeforeRunning) {
  RunConfig c;
  c.world.terrain.gap_width_m = 2.0;
  EXPECT_THROW(run_scenario(c), InputError);
  c = {};
  c.gait = "gallop";
  EXPECT_THROW(c.validate("run"), InputError);
  c = {};  // adaptive without weights: says which command makes them
  try {
    c.validate("run");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("neurohex train"), std::string::npos);
  }
}

sim::BodyPose pose_at(double x, double z, double up_z = 1.0) {
  sim::BodyPose p;
  p.com_m = {x, 0.0, z};
  p.up_z = up_z;
  return p;
}

TEST(SuccessJudge, NeedsTheMarginInTimeAndNoFlip) {
  sim::TerrainParams t;
  t.kind = sim::TerrainKind::Gap;
  const auto layout = sim::terrain_layout(t);  // far edge 0.15, margin 0.3, 60 s
  sim::SuccessJudge judge(t.kind, layout);
  judge.observe(pose_at(0.44, 0.07), 10.0);
  EXPECT_EQ(judge.success(), std::optional<bool>(false));
  judge.observe(pose_at(0.46, 0.07), 20.0);
  EXPECT_EQ(judge.success(), std::optional<bool>(true));
  sim::SuccessJudge late(t.kind, layout);
  late.observe(pose_at(0.5, 0.07), 61.0);
  EXPECT_EQ(late.success(), std::optional<bool>(false));
  sim::SuccessJudge flipped(t.kind, layout);
  flipped.observe(pose_at(0.0, 0.07, 0.3), 1.0);
  flipped.observe(pose_at(0.5, 0.07), 2.0);
  EXPECT_TRUE(flipped.flipped());
  EXPECT_EQ(flipped.success(), std::optional<bool>(false));
}

TEST(SuccessJudge, StairsNeedTheBodyAboveTheLanding) {
  sim::TerrainParams t;
  t.kind = sim::TerrainKind::Stairs;
  const auto layout = sim::terrain_layout(t);  // last riser 0.75, landing at 0.24
  EXPECT_FALSE(sim::goal_reached(t.kind, layout, pose_at(1.0, 0.1)));
  EXPECT_TRUE(sim::goal_reached(t.kind, layout, pose_at(1.0, 0.3)));
  EXPECT_FALSE(sim::goal_reached(t.kind, layout, pose_at(0.9, 0.3)));
  sim::SuccessJudge flat(sim::TerrainKind::Flat, sim::terrain_layout({}));
  flat.observe(pose_at(5.0, 0.07), 1.0);
  EXPECT_FALSE(flat.success().has_value());
}

TEST(ContactAgreement, FindsTheLagOfADelayedCopy) {
  ContactAgreementMeter meter(0.25);
  std::array<bool, kLegCount> stance{};
  std::array<double, kLegCount> foot{};
  const int lag = 2, period = 20;
  for (int t = 0; t < 400; ++t) {
    for (int i = 0; i < kLegCount; ++i) {
      stance[i] = ((t + 3 * i) % period) < 15;
      foot[i] = (((t - lag + 3 * i) % period + period) % period) < 15 ? 0.9 : 0.0;
    }
    meter.add(stance, foot);
  }
  const ContactAgreement a = meter.result(3);
  EXPECT_EQ(a.best_lag_steps, lag);
  EXPECT_NEAR(a.best_fraction, 1.0, 1e-12);
  EXPECT_LT(a.zero_lag_fraction, 0.9);
  EXPECT_EQ(a.fraction_by_lag.size(), 4u);
}

}  // namespace
}  // namespace neurohex::experiment
