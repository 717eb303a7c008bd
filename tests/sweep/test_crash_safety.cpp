// Crash safety of the real CLI: `train`, `run` and `sweep` are killed with SIGKILL at
// random moments (a seeded std::mt19937, so every run of the test asks the same), and what they
// leave behind is checked the way a later command reads it:
// - train: the --out file is absent or a complete weights file that `run --weights` accepts,
//   and it belongs to the .log.json beside it;
// - run: a summary.json is never partial and always belongs to the config.yaml and series.csv
//   beside it; `sweep merge` counts no folder without a complete summary.json;
// - sweep: killed 3 times and resumed, its results.csv equals an uninterrupted sweep's in every
//   column but the four timing ones (the wall and CPU clocks differ between any two runs).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/cli_test.hpp"
#include "neurohex/sweep/runner.hpp"

extern char** environ;

namespace neurohex::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Seconds = std::chrono::duration<double>;
using Clock = std::chrono::steady_clock;

/// Seed of the kill moments: fixed, so the test is deterministic in what it does.
constexpr std::uint32_t kKillSeed = 8;
/// Kills per command.
constexpr int kTrainKills = 5;
constexpr int kRunKills = 6;
constexpr int kSweepKills = 3;
/// train and run are killed uniformly in [0, kLateFactor × their uninterrupted time], so that
/// some kills land near the end, while the outputs are written (or after it).
constexpr double kLateFactor = 1.1;
/// A sweep is killed in [kSweepKillMin, kSweepKillMax] × the uninterrupted time of the points
/// still to do: late enough that points finish in between (each start re-reads the spec and
/// skips the done points), early enough that 3 kills leave work for the final resume, which
/// must finish the grid. (Scaled by the work left, so that a later attempt, with fewer points
/// to do, is still killed rather than finishing first.)
constexpr double kSweepKillMin = 0.25;
constexpr double kSweepKillMax = 0.55;
/// At least this many of the sweep's attempts must really be killed (not end by themselves).
constexpr int kMinSweepKills = 2;
/// How often a waiting test looks at its child, and how long it waits for a killed sweep's
/// runs to end (PR_SET_PDEATHSIG kills them at once; the slack is for a loaded machine).
constexpr auto kPoll = std::chrono::milliseconds(5);
constexpr auto kOrphanTimeout = std::chrono::seconds(5);
/// Exit codes of neurohex.
constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
/// Tiny workloads (the test's whole time stays well under a minute on 2 cores).
constexpr const char* kTrainSteps = "60";
constexpr const char* kTrainEvalSteps = "20";
constexpr const char* kRunSteps = "300";
constexpr const char* kCheckSteps = "5";
constexpr std::size_t kSweepPoints = 8;
/// summary.json values that measure the machine, not the experiment.
const std::set<std::string> kTimingColumns = {"wall_time_s", "realtime_factor", "cpu_time_s",
                                              "cpu_realtime_factor"};

constexpr const char* kSweepSpec = R"YAML(scenario: flat
gait: tripod
steps: 150
args: [--no-adaptation]
parameters:
  world.robot.leg_kp_nm_per_rad: [20, 25]
seeds: {from: 1, count: 4}
)YAML";

/// One `neurohex` process in its own process group (so that its children can be told apart
/// from everything else), stdout and stderr into `log`.
/// The processes of group `pgid` that are not zombies, from /proc/<pid>/stat
/// ("pid (comm) state ppid pgrp ...").
std::vector<pid_t> running_members(pid_t pgid) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (fs::directory_iterator it("/proc", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string stat = slurp(it->path() / "stat");
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 1));
    char state = 0;
    long ppid = 0;
    long pgrp = 0;
    if (!(rest >> state >> ppid >> pgrp) || pgrp != pgid || state == 'Z') continue;
    out.push_back(static_cast<pid_t>(std::stol(it->path().filename().string())));
  }
  return out;
}

/// A child forked in the moment its sweep was killed finds its parent gone before exec and exits
/// with this code, without starting its run.
constexpr int kExitNotStarted = sweep::kExitSpawnFailed;
/// A run that ends by itself this soon after its sweep's kill was already exiting when the kill
/// came (the kernel delivers no signal to a process in its exit; a run's work takes ≈ 0.2 s).
constexpr auto kExitingGrace = std::chrono::milliseconds(50);

/// Waits up to kOrphanTimeout for a child of this test; true when SIGKILL ended it, when it never
/// started its run because its sweep was already gone, or when it was already exiting at
/// `killed_at` (none of them worked on after the kill).
bool ended_by_sigkill(pid_t pid, Clock::time_point killed_at) {
  const auto deadline = Clock::now() + kOrphanTimeout;
  int status = 0;
  while (Clock::now() < deadline) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid)
      return (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) ||
             (WIFEXITED(status) &&
              (WEXITSTATUS(status) == kExitNotStarted || Clock::now() - killed_at < kExitingGrace));
    if (r < 0) {
      ADD_FAILURE() << "process " << pid << " is not a child of the test (no subreaper?)";
      return false;
    }
    std::this_thread::sleep_for(kPoll);
  }
  return false;
}

class CliProcess {
 public:
  CliProcess(const std::vector<std::string>& args, const fs::path& log) {
    std::vector<std::string> text = {NEUROHEX_CLI};
    text.insert(text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : text) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
    const int rc = posix_spawn(&pid_, NEUROHEX_CLI, &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) ADD_FAILURE() << "cannot start " << NEUROHEX_CLI;
    start_ = Clock::now();
  }
  CliProcess(const CliProcess&) = delete;
  CliProcess& operator=(const CliProcess&) = delete;
  ~CliProcess() {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGKILL);  // only our own group: the process and what it started
    reap_group();
  }

  /// Lets it run for `delay`: its exit code when it ended by itself, nullopt when it was
  /// killed with SIGKILL (the process alone, not its group) at that moment.
  std::optional<int> kill_after(Seconds delay) {
    const auto deadline = start_ + std::chrono::duration_cast<Clock::duration>(delay);
    while (Clock::now() < deadline) {
      if (const auto code = poll()) return code;
      std::this_thread::sleep_for(kPoll);
    }
    if (const auto code = poll()) return code;
    killed_at_ = Clock::now();
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    leader_done_ = true;
    return std::nullopt;
  }

  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    leader_done_ = true;
    elapsed_ = Clock::now() - start_;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  /// After kill_after() killed the process: its children (the group's members still running
  /// then; a killed sweep's runs are reparented to this test, the subreaper) must all die of
  /// SIGKILL with it. Returns {members SIGKILL ended, members that were running after the kill
  /// and then finished their work orphaned or still run after kOrphanTimeout}.
  std::pair<int, int> children_after_kill() {
    int died = 0;
    int ran_on = 0;
    for (const pid_t member : running_members(pid_)) {
      (ended_by_sigkill(member, killed_at_) ? died : ran_on) += 1;
    }
    return {died + reap_group(), ran_on};
  }

  Seconds elapsed() const { return elapsed_; }

 private:
  std::optional<int> poll() {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return std::nullopt;
    leader_done_ = true;
    elapsed_ = Clock::now() - start_;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  /// Reaps the group's members that have ended; returns how many of them SIGKILL ended.
  int reap_group() {
    int killed = 0;
    int status = 0;
    while (::waitpid(-pid_, &status, WNOHANG) > 0) {
      killed += WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL ? 1 : 0;
    }
    if (!leader_done_) ::waitpid(pid_, nullptr, WNOHANG);
    return killed;
  }

  pid_t pid_ = -1;
  bool leader_done_ = false;
  Clock::time_point start_;
  Clock::time_point killed_at_;
  Seconds elapsed_{0};
};

std::optional<Json> parse_json_file(const fs::path& p) {
  if (!fs::exists(p)) return std::nullopt;
  const Json j = Json::parse(slurp(p), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

/// Files in dir whose name starts with '.' and holds ".tmp." (atomic_file's temporaries).
int temp_files(const fs::path& dir) {
  int n = 0;
  if (!fs::is_directory(dir)) return n;  // killed before it was created
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (name.front() == '.' && name.find(".tmp.") != std::string::npos) ++n;
  }
  return n;
}

std::string describe(const std::optional<int>& code) {
  return code ? "ended by itself (exit " + std::to_string(*code) + ")" : "killed";
}

class CrashSafety : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Orphans of a killed sweep come to this process, so their end can be seen and reaped.
    ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  }
  void SetUp() override { dir = scratch_dir("crash_safety", /*fresh=*/true); }

  int run_to_end(const std::vector<std::string>& args, const std::string& log) {
    CliProcess p(args, dir / log);
    return p.wait();
  }
  Seconds timed(const std::vector<std::string>& args, const std::string& log) {
    CliProcess p(args, dir / log);
    EXPECT_EQ(p.wait(), kExitOk) << slurp(dir / log);
    return p.elapsed();
  }

  fs::path dir;
  std::mt19937 rng{kKillSeed};
};

// ---------------------------------------------------------------------------------------- train

std::vector<std::string> train_args(const fs::path& out, int seed) {
  return {"train",        "--out",         out.string(), "--steps-per-gait",  kTrainSteps,
          "--eval-steps", kTrainEvalSteps, "--seed",     std::to_string(seed)};
}

/// Even kills train into a fresh file, odd ones over the complete file of an earlier training.
fs::path train_target(const fs::path& dir, int kill) {
  return kill % 2 == 0 ? dir / ("fresh" + std::to_string(kill) + ".json") : dir / "W.json";
}

TEST_F(CrashSafety, KilledTrainingLeavesNoWeightsFileThatIsNotComplete) {
  const Seconds full = timed(train_args(train_target(dir, 1), 1), "train0.log");
  std::uniform_real_distribution<double> when(0.0, kLateFactor * full.count());
  const auto run_with = [&](const fs::path& w, int kill) {
    const std::string tag = "check" + std::to_string(kill);
    return run_to_end({"run", "--scenario", "flat", "--gait", "wave", "--steps", kCheckSteps,
                       "--weights", w.string(), "--out", (dir / tag).string()},
                      tag + ".log");
  };
  for (int k = 0; k < kTrainKills; ++k) {
    const fs::path w = train_target(dir, k);
    const int seed = k + 2;
    const double at = when(rng);
    const auto code = CliProcess(train_args(w, seed), dir / "train.log").kill_after(Seconds(at));
    const auto weights = parse_json_file(w);
    std::cout << "[crash] train kill " << k + 1 << " at " << at << " s of " << full.count()
              << " s into " << w.filename() << ": " << describe(code) << "; weights file "
              << (fs::exists(w) ? (weights ? "complete" : "PARTIAL") : "absent") << ", "
              << temp_files(dir) << " temporary file(s) left\n";
    if (code) {
      EXPECT_EQ(*code, kExitOk);
      ASSERT_TRUE(weights) << "a finished training must leave its weights file";
      EXPECT_EQ(weights->at("meta").at("seed"), seed);
    }
    if (!fs::exists(w)) {
      EXPECT_EQ(run_with(w, k), kExitBadInput) << "run must refuse a missing weights file";
      continue;
    }
    ASSERT_TRUE(weights) << w << " exists but does not parse: a partial weights file";
    const auto log = parse_json_file(w.string() + ".log.json");
    ASSERT_TRUE(log) << "a weights file without its complete log";
    EXPECT_EQ(log->at("seed"), weights->at("meta").at("seed"))
        << "log and weights of two trainings";
    EXPECT_EQ(run_with(w, k), kExitOk) << "run must accept a complete weights file";
  }
}

// ------------------------------------------------------------------------------------------ run

/// A run folder with a summary.json: the summary parses and belongs to the config.yaml and
/// series.csv beside it (same seed; one series row per step after the header).
void expect_one_complete_run(const fs::path& run) {
  const auto summary = parse_json_file(run / "summary.json");
  ASSERT_TRUE(summary) << run << ": summary.json exists but does not parse";
  const std::string config = slurp(run / "config.yaml");
  const std::string seed_line = "seed: " + std::to_string(summary->at("seed").get<long long>());
  EXPECT_NE(config.find("\n" + seed_line + "\n"), std::string::npos)
      << "summary.json and config.yaml of two different runs";
  const std::string series = slurp(run / "series.csv");
  EXPECT_EQ(static_cast<long long>(std::count(series.begin(), series.end(), '\n')),
            summary->at("steps").get<long long>() + 1)
      << "summary.json and series.csv of two different runs";
}

std::vector<std::string> run_args(const fs::path& out, int seed) {
  // --overwrite: the same folder takes runs of several seeds in turn.
  return {"run",    "--scenario",         "flat",  "--no-adaptation", "--steps",    kRunSteps,
          "--seed", std::to_string(seed), "--out", out.string(),      "--overwrite"};
}

TEST_F(CrashSafety, KilledRunNeverLeavesAPartialOrMixedSummary) {
  const fs::path first = dir / "run";
  const Seconds full = timed(run_args(first, 1), "run0.log");
  expect_one_complete_run(first);
  std::uniform_real_distribution<double> when(0.0, kLateFactor * full.count());
  for (int k = 0; k < kRunKills; ++k) {
    // Even kills run into a fresh folder, odd ones over the folder of earlier runs.
    const fs::path out = k % 2 == 0 ? dir / ("fresh" + std::to_string(k)) : first;
    const int seed = k + 2;
    const double at = when(rng);
    const auto code = CliProcess(run_args(out, seed), dir / "run.log").kill_after(Seconds(at));
    const auto summary = parse_json_file(out / "summary.json");
    std::cout << "[crash] run kill " << k + 1 << " at " << at << " s of " << full.count()
              << " s into " << out.filename() << ": " << describe(code) << "; summary.json of seed "
              << (summary ? std::to_string(summary->at("seed").get<long long>()) : "(none)") << ", "
              << temp_files(out) << " temporary file(s) left\n";
    if (code) {
      EXPECT_EQ(*code, kExitOk);
      ASSERT_TRUE(summary);
      EXPECT_EQ(summary->at("seed"), seed);
    }
    if (fs::exists(out / "summary.json")) expect_one_complete_run(out);
  }
}

/// Copies a run's files (those named) into sweep/runs/<id>/ with a point.json.
void plant_run(const fs::path& run, const fs::path& sweep, const std::string& id,
               const std::vector<std::string>& files) {
  const fs::path d = sweep / "runs" / id;
  fs::create_directories(d);
  for (const auto& f : files) fs::copy_file(run / f, d / f);
  const Json point = {
      {"id", id}, {"index", 0}, {"seed", 1}, {"scenario", "flat"}, {"parameters", Json::array()}};
  std::ofstream(d / "point.json") << point.dump(2) << "\n";
}

TEST_F(CrashSafety, MergeCountsOnlyRunFoldersWithACompleteSummary) {
  const fs::path out = dir / "run";
  ASSERT_EQ(run_to_end(run_args(out, 1), "run.log"), kExitOk);
  const fs::path sweep = dir / "sweep";
  plant_run(out, sweep, "pcomplete", {"config.yaml", "series.csv", "summary.json"});
  plant_run(out, sweep, "pnosummary", {"config.yaml", "series.csv"});  // killed before the end
  plant_run(out, sweep, "ptruncated", {"config.yaml", "series.csv"});
  const std::string summary = slurp(out / "summary.json");
  std::ofstream(sweep / "runs" / "ptruncated" / "summary.json")
      << summary.substr(0, summary.size() / 2);
  ASSERT_EQ(run_to_end({"sweep", "merge", sweep.string(), "--out", (dir / "merged").string()},
                       "merge.log"),
            kExitOk)
      << slurp(dir / "merge.log");
  const std::string csv = slurp(dir / "merged" / "results.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << csv;  // header + pcomplete
  EXPECT_NE(csv.find("\npcomplete,"), std::string::npos) << csv;
}

// ---------------------------------------------------------------------------------------- sweep

/// Splits at every `sep`, keeping empty fields (also a trailing one).
std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out(1);
  for (const char c : text) {
    if (c == sep) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

/// results.csv without the timing columns: every other value must be identical.
std::string without_timing(const std::string& csv) {
  auto lines = split(csv, '\n');
  if (lines.back().empty()) lines.pop_back();  // after the last newline
  const auto header = split(lines.front(), ',');
  std::string out;
  for (const auto& line : lines) {
    const auto fields = split(line, ',');
    EXPECT_EQ(fields.size(), header.size()) << line;
    for (std::size_t i = 0; i < fields.size() && i < header.size(); ++i) {
      if (!kTimingColumns.count(header[i])) out += fields[i] + ",";
    }
    out += "\n";
  }
  return out;
}

/// Points whose folder is complete (`runs/<id>/summary.json`), and temporary folders.
std::pair<int, int> sweep_state(const fs::path& sweep) {
  int done = 0;
  int tmp = 0;
  if (!fs::exists(sweep / "runs")) return {0, 0};
  for (const auto& e : fs::directory_iterator(sweep / "runs")) {
    const auto name = e.path().filename().string();
    if (name.rfind(".tmp-", 0) == 0) ++tmp;
    if (name.front() != '.' && parse_json_file(e.path() / "summary.json")) ++done;
  }
  return {done, tmp};
}

TEST_F(CrashSafety, KilledAndResumedSweepGivesTheUninterruptedResults) {
  const fs::path spec = dir / "spec.yaml";
  std::ofstream(spec) << kSweepSpec;
  const auto args = [&](const fs::path& out) {
    return std::vector<std::string>{"sweep",  "--spec", spec.string(), "--out", out.string(),
                                    "--jobs", "2"};
  };
  const Seconds full = timed(args(dir / "whole"), "whole.log");
  std::uniform_real_distribution<double> when(kSweepKillMin, kSweepKillMax);
  const fs::path killed = dir / "killed";
  int kills = 0;
  for (int k = 0; k < kSweepKills; ++k) {
    const double left = static_cast<double>(kSweepPoints - sweep_state(killed).first);
    const double at = when(rng) * full.count() * left / static_cast<double>(kSweepPoints);
    CliProcess sweep(args(killed), dir / ("killed" + std::to_string(k) + ".log"));
    const auto code = sweep.kill_after(Seconds(at));
    kills += code ? 0 : 1;
    const auto [died, ran_on] = sweep.children_after_kill();
    EXPECT_EQ(ran_on, 0) << "runs of the killed sweep went on working orphaned";
    const auto [done, tmp] = sweep_state(killed);
    std::cout << "[crash] sweep kill " << k + 1 << " at " << at << " s of " << full.count()
              << " s: " << describe(code) << "; " << died << " run(s) died with it, " << ran_on
              << " ran on; " << done << "/" << kSweepPoints << " points complete, " << tmp
              << " temporary folder(s)\n";
  }
  EXPECT_GE(kills, kMinSweepKills);
  ASSERT_EQ(run_to_end(args(killed), "resume.log"), kExitOk) << slurp(dir / "resume.log");
  std::cout << "[crash] resume: " << slurp(dir / "resume.log");
  EXPECT_EQ(sweep_state(killed), std::make_pair(static_cast<int>(kSweepPoints), 0));
  const std::string whole = slurp(dir / "whole" / "results.csv");
  const std::string resumed = slurp(killed / "results.csv");
  EXPECT_EQ(std::count(whole.begin(), whole.end(), '\n'), static_cast<long>(kSweepPoints) + 1);
  EXPECT_EQ(split(whole, '\n').front(), split(resumed, '\n').front()) << "different columns";
  EXPECT_EQ(without_timing(whole), without_timing(resumed));
}

}  // namespace
}  // namespace neurohex::test
