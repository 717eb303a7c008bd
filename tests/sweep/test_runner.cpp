#include "neurohex/sweep/runner.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/sweep/results.hpp"

namespace neurohex::sweep {
namespace {

namespace fs = std::filesystem;

/// A stand-in for `neurohex run`: writes a summary from its seed and the swept value.
/// Seed 90 exits with 2 (bad input), seed 91 kills itself (a crash).
constexpr const char* kFakeRun = R"SH(#!/bin/sh
out=""; seed=""; cfg=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift;;
    --seed) seed="$2"; shift;;
    --config) cfg="$2"; shift;;
  esac
  shift
done
[ "$seed" = 90 ] && { echo "error: bad gap width" >&2; exit 2; }
[ "$seed" = 91 ] && kill -9 $$
w=$(sed -n 's/.*gap_width: *//p' "$cfg")
printf '{"seed": %s, "success": %s, "terrain": {"gap_width_m": "%s"}}\n' "$seed" \
  "$([ $((seed % 2)) = 0 ] && echo true || echo false)" "$w" > "$out/summary.json"
[ $((seed % 2)) = 0 ] && exit 0 || exit 1
)SH";

class SweepRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() / ("neurohex_sweep_test_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    exe = root / "fake_run.sh";
    std::ofstream(exe) << kFakeRun;
    fs::permissions(exe, fs::perms::owner_all);
  }
  void TearDown() override { fs::remove_all(root); }

  SweepSpec spec(const std::string& seeds) {
    return parse_spec("scenario: gap\nparameters: {terrain.gap_width: [0.1, 0.2]}\nseeds: " + seeds,
                      "s.yaml", root);
  }
  RunnerOptions options(const std::string& name, int jobs) {
    return {exe, root / name, jobs, false};
  }

  fs::path root;
  fs::path exe;
};

TEST_F(SweepRunner, RunsEveryPointAndWritesResults) {
  const auto s = spec("[1, 2, 3]");
  const auto out = run_sweep(s, expand_grid(s), options("a", 2));
  EXPECT_EQ(out.total, 6u);
  EXPECT_EQ(out.ran, 6u);
  EXPECT_EQ(out.failed, 4u);  // odd seeds exit 1: failed experiments still give results
  const auto rows = collect_rows(root / "a");
  EXPECT_EQ(rows.size(), 6u);
  const auto csv = read_text_file(root / "a" / "results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "id,index,seed,terrain.gap_width,success,terrain.gap_width_m");
  EXPECT_NE(csv.find(",5,3,0.2,false,0.2\n"), std::string::npos) << csv;
}

TEST_F(SweepRunner, ResumeSkipsFinishedPointsAndCleansTemporaries) {
  const auto s = spec("[1, 2]");
  const auto grid = expand_grid(s);
  run_sweep(s, select_shard(grid, 0, 2), options("b", 1));
  fs::create_directories(root / "b" / "runs" / ".tmp-interrupted-123");
  const auto again = run_sweep(s, grid, options("b", 2));
  EXPECT_EQ(again.skipped, 2u);
  EXPECT_EQ(again.ran, 2u);
  EXPECT_FALSE(fs::exists(root / "b" / "runs" / ".tmp-interrupted-123"));
  EXPECT_EQ(collect_rows(root / "b").size(), 4u);
}

TEST_F(SweepRunner, HalfWrittenPointsAreNotCountedAndRunAgain) {
  const auto s = spec("[1, 2]");
  const auto grid = expand_grid(s);
  run_sweep(s, grid, options("h", 1));
  const fs::path runs = root / "h" / "runs";
  const std::string summary = read_text_file(runs / grid[0].id / "summary.json");
  std::ofstream(runs / grid[0].id / "summary.json") << summary.substr(0, summary.size() / 2);
  fs::remove(runs / grid[1].id / "point.json");
  EXPECT_EQ(collect_rows(root / "h").size(), 2u);  // the two complete points only
  EXPECT_FALSE(read_complete_run(runs / grid[0].id));
  const auto again = run_sweep(s, grid, options("h", 2));
  EXPECT_EQ(again.skipped, 2u);
  EXPECT_EQ(again.ran, 2u);
  EXPECT_EQ(collect_rows(root / "h").size(), 4u);
}

TEST_F(SweepRunner, AProgramThatCannotBeStartedIsBadInput) {
  const auto s = spec("[1]");
  auto o = options("e", 1);
  o.executable = root / "no_such_program";
  EXPECT_THROW(run_sweep(s, expand_grid(s), o), InputError);
}

TEST_F(SweepRunner, ShardsMergeToTheSameTableAsOneSweep) {
  const auto s = spec("[1, 2, 3]");
  const auto grid = expand_grid(s);
  run_sweep(s, grid, options("whole", 2));
  for (int k = 0; k < 3; ++k) {
    run_sweep(s, select_shard(grid, k, 3), options("shard" + std::to_string(k), 1));
  }
  write_results({root / "shard0", root / "shard1", root / "shard2"}, root / "merged");
  EXPECT_EQ(read_text_file(root / "merged" / "results.csv"),
            read_text_file(root / "whole" / "results.csv"));
}

TEST_F(SweepRunner, BadInputStopsTheSweepWithTheRunsMessage) {
  const auto s = spec("[90]");
  try {
    run_sweep(s, expand_grid(s), options("c", 1));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad gap width"), std::string::npos);
  }
}

TEST_F(SweepRunner, CrashLeavesNoFinishedResult) {
  const auto s = spec("[91, 2]");
  EXPECT_THROW(run_sweep(s, expand_grid(s), options("d", 2)), NumericalError);
  const auto rows = collect_rows(root / "d");
  EXPECT_EQ(rows.size(), 2u);  // the two seed-2 points; the crashed ones count as unfinished
  for (const auto& r : rows) EXPECT_EQ(r.seed, 2u);
}

}  // namespace
}  // namespace neurohex::sweep
