// Injected faults in closed loop: the run goes on, every command stays finite, and
// the summary names the faulty legs and sensors; a healthy run flags nothing.
#include <gtest/gtest.h>

#include "neurohex/experiment/runner.hpp"

namespace neurohex::experiment {
namespace {

/// The adaptive controller with the template predictor (no weights file needed).
RunConfig template_config(sim::TerrainKind kind, long long steps) {
  RunConfig c;
  c.scenario = kind;
  c.steps = steps;
  c.seed = 2;
  c.agent.forward_model.predictor = control::Predictor::Template;
  return c;
}

TEST(FaultsRun, HealthyObstacleRunFlagsNothing) {
  RunOptions o;
  o.record_series = false;
  const RunResult r = run_scenario(template_config(sim::TerrainKind::Obstacle, 0), o);
  EXPECT_EQ(r.status, "ok");
  EXPECT_EQ(r.summary.at("faults").at("any"), false) << r.summary.at("faults").dump();
}

TEST(FaultsRun, SummaryNamesEveryInjectedFault) {
  RunConfig c = template_config(sim::TerrainKind::Flat, 700);
  // Onset just before the frame of control step 27 (t = 1 s, which 27 · (1/27) may miss).
  c.world.faults.foot = {{"R1"}, sim::SensorFaultMode::NaN, 0.0, 0.99};
  c.world.faults.joint_sensor = {{"L1"}, "TC", sim::SensorFaultMode::Inf, 0.0, 0.0};
  c.world.faults.range = {{"left"}, sim::SensorFaultMode::Stuck, 1.0, 0.0};
  c.world.faults.joint_stuck = {{"R3"}, "CTr", 2.0};
  const RunResult r = run_scenario(c, RunOptions{});
  ASSERT_EQ(r.status, "ok") << r.error;
  const auto& f = r.summary.at("faults");
  EXPECT_EQ(f.at("any"), true);
  EXPECT_EQ(f.at("legs").at("R1").at("faults"), "foot_nonfinite");
  EXPECT_EQ(f.at("legs").at("R1").at("first_step"), 28)
      << "step 27's frame is the controller's 28th (the reset frame is the 1st)";
  EXPECT_EQ(f.at("legs").at("L1").at("faults"), "joint_nonfinite");
  EXPECT_EQ(f.at("legs").at("R3").at("faults"), "joint_not_following");
  EXPECT_EQ(f.at("range").at("left"), "range_stuck");
  EXPECT_FALSE(f.at("range").contains("right"));
  EXPECT_FALSE(f.at("legs").contains("L2"));
  EXPECT_NE(r.series_csv.find("fault.R1"), std::string::npos) << "the CSV has the fault bits";
}

}  // namespace
}  // namespace neurohex::experiment
