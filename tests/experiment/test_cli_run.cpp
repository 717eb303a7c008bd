// `neurohex run` end to end: output files, --json, snapshots, and exit 2 (before simulating)
// for every kind of bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "../support/cli_test.hpp"
#include "neurohex/experiment/recorder.hpp"
#include "neurohex/render/renderer.hpp"

namespace {

namespace fs = std::filesystem;

using neurohex::test::CliResult;
using neurohex::test::slurp;

fs::path scratch() {
  return neurohex::test::clean_scratch_dir("test_cli_run");
}

/// Runs `neurohex run` with the pure CPG (these tests are about the runner, not the forward
/// models; tests/experiment/test_limits.cpp and the reproduce test cover --weights).
CliResult run_cli(const std::string& args, const std::string& env = "") {
  return neurohex::test::run_neurohex("run --no-adaptation " + args, scratch(), env);
}

TEST(CliRun, WritesTheRunFolderAndPrintsJson) {
  const fs::path dir = scratch() / "flat";
  fs::remove_all(dir);
  const CliResult r =
      run_cli("--scenario flat --gait wave --steps 30 --seed 2 --json --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("scenario"), "flat");
  EXPECT_EQ(j.at("gait"), "wave");
  EXPECT_EQ(j.at("steps"), 30);
  EXPECT_EQ(j.at("seed"), 2);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "summary.json")), j);
  EXPECT_TRUE(fs::exists(dir / "series.csv"));
  EXPECT_NE(slurp(dir / "config.yaml").find("scenario: flat"), std::string::npos);
}

TEST(CliRun, TerrainSizeOptionsReachTheSummary) {
  const fs::path dir = scratch() / "stairs";
  const CliResult r = run_cli(
      "--scenario stairs --stairs-steps 2 --stairs-rise 0.04 --steps 5 "
      "--json --out " +
      dir.string());
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;  // 5 steps: not successful
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("terrain").at("stairs_steps"), 2);
  EXPECT_DOUBLE_EQ(j.at("terrain").at("stairs_rise_m").get<double>(), 0.04);
  EXPECT_DOUBLE_EQ(j.at("terrain").at("top_z_m").get<double>(), 0.08);
  EXPECT_EQ(j.at("success"), false);
  EXPECT_EQ(r.code, 1) << "an unsuccessful scenario run exits 1";
}

TEST(CliRun, SnapshotIsAPng) {
  if (!neurohex::render::egl_available()) GTEST_SKIP() << "no EGL on this machine";
  const fs::path png = scratch() / "snap.png";
  fs::remove(png);
  const CliResult r = run_cli("--scenario uneven --steps 3 --snapshot 2:" + png.string() +
                              " --out " + (scratch() / "snap").string());
  ASSERT_EQ(r.code, 1) << r.err;  // 3 steps do not cross the patch
  ASSERT_TRUE(fs::exists(png));
  EXPECT_EQ(slurp(png).substr(1, 3), "PNG");
}

void expect_bad_input(const std::string& args, const std::string& needle,
                      const std::string& env = "") {
  const CliResult r = run_cli(args, env);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
}

TEST(CliRun, BadInputExitsWith2AndSaysWhy) {
  const std::string out = " --out " + (scratch() / "bad").string();
  expect_bad_input("--scenario moon" + out, "unknown scenario 'moon'");
  expect_bad_input("--scenario gap --gap-width 1.5" + out, "--gap-width");
  expect_bad_input("--scenario gap --gap-width -0.1" + out, "--gap-width");
  expect_bad_input("--scenario obstacle --obstacle-height 0" + out, "--obstacle-height");
  expect_bad_input("--scenario stairs --stairs-steps 0" + out, "--stairs-steps");
  expect_bad_input("--scenario flat --gait gallop" + out, "gallop");
  expect_bad_input("--scenario flat --steps 0" + out, "--steps");
  expect_bad_input("--scenario flat --steps 10 --snapshot 11:x.png" + out, "--snapshot");
  expect_bad_input("--scenario flat --steps 10 --snapshot 5:x.jpg" + out, "--snapshot");
  expect_bad_input("--scenario flat --steps 10 --view diagonal" + out, "--view diagonal");
  expect_bad_input("--scenario flat --out /proc/neurohex_cannot_write",
                   "/proc/neurohex_cannot_write");
  const fs::path cfg = scratch() / "bad.yaml";
  std::ofstream(cfg) << "scenario: flat\nworld:\n  robot:\n    leg_kp: 3\n";
  expect_bad_input("--config " + cfg.string() + out, "leg_kp");
  expect_bad_input("--scenario flat --steps 5 --video " + (scratch() / "v.mp4").string() + out,
                   "ffmpeg", "PATH=/nonexistent");
}

}  // namespace

TEST(Recorder, SnapshotAfterTheLastStepWarnsAndTheSummaryListsIt) {
  if (!neurohex::render::egl_available()) GTEST_SKIP() << "no EGL on this machine";
  const fs::path dir = scratch();
  const fs::path early = dir / "early.png";
  const fs::path late = dir / "late.png";
  fs::remove(early);
  fs::remove(late);
  neurohex::experiment::RecorderParams p;
  p.width = 64;
  p.height = 48;
  neurohex::experiment::Recorder rec(p, std::nullopt, {{1, early}, {50, late}});
  neurohex::sim::World world(neurohex::sim::WorldParams{});
  world.reset(1);
  for (long step = 0; step <= 3; ++step) rec.on_step(world, step);  // the run ends at step 3
  testing::internal::CaptureStderr();
  rec.finish();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("--snapshot 50:" + late.string() + " not written"), std::string::npos) << err;
  EXPECT_EQ(err.find("early.png"), std::string::npos) << err;
  nlohmann::json summary;
  rec.add_summary(summary);
  ASSERT_EQ(summary.at("snapshots").at("written").size(), 1U);
  EXPECT_EQ(summary["snapshots"]["written"][0].at("step"), 1);
  EXPECT_EQ(summary["snapshots"]["skipped"][0].at("file"), late.string());
  EXPECT_TRUE(fs::exists(early));
  EXPECT_FALSE(fs::exists(late));
}
