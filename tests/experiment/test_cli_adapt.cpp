// Continual learning through the novelty gate, end to end with the built `neurohex`: models
// trained on flat ground, then (a) gated learning must not lose the 0.15 m obstacle on the seed
// where a stronger covariance reset did (docs/adaptation.md), (b) `neurohex adapt` re-adapts a
// halved front-foot sensor with the gated learner within the 30 s while the frozen models
// and the template do not, (c) the gate opens on soft ground, whose mismatch is small in RMS but
// large for the feet's own signals, and re-adapts it within 30 s, (d) on a course, `adapt` measures
// the controller inside the behaviour selector (--gait auto), and its gated learner learns.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "../support/cli_test.hpp"

namespace neurohex::test {
namespace {

/// Models trained on flat ground into `dir` (each test its own: CTest may run them in parallel).
std::string train(const std::filesystem::path& dir) {
  const auto w = (dir / "weights.json").string();
  const auto r = run_neurohex("train --seed 1 --out " + w, dir);
  EXPECT_EQ(r.code, 0) << r.err;
  return w;
}

TEST(CliAdapt, GatedLearningKeepsTheObstacle) {
  const auto dir = scratch_dir("cli_adapt", true);
  const auto w = train(dir);
  const auto r =
      run_neurohex("run --scenario obstacle --weights " + w + " --learn --gate --seed 3 --out " +
                       (dir / "run").string() + " --json",
                   dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir / "run" / "summary.json"));
  EXPECT_TRUE(j.at("success").get<bool>()) << "gated learning lost the obstacle (seed 3)";
}

TEST(CliAdapt, HalvedFootSensorReadaptsOnlyWithTheLearner) {
  const auto dir = scratch_dir("cli_adapt", true);
  const auto w = train(dir);
  const auto r =
      run_neurohex("adapt --change foot-gain:L1:0.5@40 --seeds 1 --json --weights " + w, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = nlohmann::json::parse(r.out).at("variants");
  ASSERT_FALSE(v.at("gated").at("readapt_s").is_null());
  EXPECT_LE(v.at("gated").at("readapt_s").get<double>(), 30.0);
  EXPECT_LT(v.at("gated").at("nrmse_last_10s").at("L1").get<double>(), 0.25);
  EXPECT_TRUE(v.at("frozen").at("readapt_s").is_null());
  EXPECT_GT(v.at("frozen").at("nrmse_last_10s").at("L1").get<double>(), 0.4);
  EXPECT_GT(v.at("template").at("nrmse_last_10s").at("L1").get<double>(), 0.4);
  EXPECT_LE(v.at("gated").at("events_per_min_after").get<double>(),
            v.at("unchanged").at("events_per_min_after").get<double>() + 2.0);
}

/// The worst leg's NRMSE over the last 10 s of one variant.
double worst_last(const nlohmann::json& variant) {
  double w = 0.0;
  for (const auto& [leg, x] : variant.at("nrmse_last_10s").items())
    w = std::max(w, x.get<double>());
  return w;
}

TEST(CliAdapt, SoftGroundReadaptsThroughTheGate) {
  const auto dir = scratch_dir("cli_adapt", true);
  const auto w = train(dir);
  const auto r =
      run_neurohex("adapt --change soft-ground:0.05@40 --seeds 1 --json --weights " + w, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = nlohmann::json::parse(r.out).at("variants");
  ASSERT_FALSE(v.at("gated").at("readapt_s").is_null()) << "the gate did not re-adapt soft ground";
  EXPECT_LE(v.at("gated").at("readapt_s").get<double>(), 30.0);
  EXPECT_LT(worst_last(v.at("gated")), 0.25);
  EXPECT_GT(worst_last(v.at("frozen")), 0.4);
  EXPECT_GT(worst_last(v.at("template")), 0.4);
  EXPECT_LE(v.at("gated").at("events_per_min_after").get<double>(),
            v.at("unchanged").at("events_per_min_after").get<double>() + 2.0);
}

TEST(CliAdapt, OnACourseTheSelectorsControllerLearns) {
  const auto dir = scratch_dir("cli_adapt", true);
  const auto w = train(dir);
  // 1000 steps (37 s): the flat start and the uneven patch.
  const auto r = run_neurohex(
      "adapt --scenario course --course mixed --change foot-gain:L1:0.3 --seeds 1 --steps 1000 "
      "--jobs 1 --json --weights " +
          w,
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("gait"), "auto");
  EXPECT_EQ(j.at("course"), "mixed");
  const auto& v = j.at("variants");
  const double gated = v.at("gated").at("nrmse_last_10s").at("L1").get<double>();
  const double frozen = v.at("frozen").at("nrmse_last_10s").at("L1").get<double>();
  EXPECT_LT(gated, frozen / 2) << "the gated learner under --gait auto did not learn the weak L1";
  EXPECT_GT(v.at("template").at("nrmse_last_10s").at("L1").get<double>(), 0.4);
}

}  // namespace
}  // namespace neurohex::test
