#pragma once
/// @file runner.hpp
/// Runs the points of a sweep as separate `neurohex run` processes (one MuJoCo model, data and
/// random generator each), several at once, resumable and crash-safe:
/// - each point runs into `DIR/runs/.tmp-<id>-<pid>/` and is renamed to `DIR/runs/<id>/` only
///   after the run ended with exit code 0 (success) or 1 (a failed experiment: still a result);
///   an interrupted or crashed run leaves nothing that counts as finished, and its temporary
///   folder is removed when the sweep resumes;
/// - finished points are skipped: their folder `DIR/runs/<id>/` exists and holds a point.json
///   and a summary.json that both parse (read_complete_run); anything else is run again;
/// - each run is started with PR_SET_PDEATHSIG = SIGKILL, so when the sweep itself is killed
///   (even with SIGKILL) its runs die with it instead of writing on into folders the resumed
///   sweep removes;
/// - `DIR/results.csv` (one row per finished point: id, seed, parameters, summary metrics) is
///   rewritten atomically after every finished point.
/// A run that exits with 2 (bad input) stops the sweep with that message.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "neurohex/sweep/spec.hpp"

namespace neurohex::sweep {

/// The exit code of a run's child that never started the run (as a shell's when exec fails):
/// exec failed, or its sweep was already gone between fork and exec.
inline constexpr int kExitSpawnFailed = 127;

struct RunnerOptions {
  std::filesystem::path executable;  ///< the `neurohex` binary
  std::filesystem::path out_dir;
  int jobs = 1;          ///< processes at once
  bool progress = true;  ///< progress line on stderr
};

struct SweepOutcome {
  std::size_t total = 0;    ///< points in this shard
  std::size_t skipped = 0;  ///< already finished before this call
  std::size_t ran = 0;      ///< finished by this call
  std::size_t failed = 0;   ///< finished with exit code 1 (experiment failed)
  double wall_time_s = 0.0;
};

/// Runs the given points. Throws InputError when a run reports bad input, NumericalError when a
/// run crashes (signal or unexpected exit code; its log is named).
SweepOutcome run_sweep(const SweepSpec& spec, const std::vector<RunPoint>& points,
                       const RunnerOptions& options);

/// Collects every finished point under each dir's runs/ into one table and writes it to
/// out_dir/results.csv atomically. Returns the number of rows.
std::size_t write_results(const std::vector<std::filesystem::path>& dirs,
                          const std::filesystem::path& out_dir);

}  // namespace neurohex::sweep
