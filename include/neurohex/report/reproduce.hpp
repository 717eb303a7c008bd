#pragma once
/// @file reproduce.hpp
/// `neurohex reproduce`: every experiment of the paper in one call, written as DIR/report.md
/// with the figures (PNG, drawn by the plot scripts from the CSV of the same name next to each
/// PNG), the ablation table, the limits, the gait × scenario matrix and the claims table.
///
/// @code
///   report::ReproduceOptions o;
///   o.out = "repro";
///   o.mode = report::ReproduceMode::Quick;   // ≤ 10 min on 2 cores; Full ≤ 60 min
///   const auto outcome = report::reproduce(o);  // trains weights when o.weights is empty
/// @endcode
///
/// Steps (progress lines on stderr): train (or load) the forward models → Fig. 5 (flat runs
/// per gait) → Fig. 3 on the real data and on the simulated R1 leg → Fig. 6 (gap traces) →
/// Fig. 7 (snapshots) → ablation table → gait matrix → limits → claims → figures and
/// report.md. The stages fill typed results (results.hpp); the claims are a pure function of
/// them (claims.hpp); CSV, PNG and Markdown are written only at the end.
#include <filesystem>
#include <string>
#include <vector>

#include "neurohex/report/settings.hpp"

namespace neurohex::report {

struct ReproduceOptions {
  std::filesystem::path out;  ///< report folder (created)
  std::string weights;        ///< "" = train into out/weights.json
  ReproduceMode mode = ReproduceMode::Full;
  int threads = 2;  ///< worker threads
  /// "" = the env var NEUROHEX_PLOTS_DIR, else the source tree's scripts/plots when it exists,
  /// else the installed share/neurohex/plots.
  std::filesystem::path plots_dir;
  /// "" = the env var NEUROHEX_DATA_DIR, else the CMake cache variable NEUROHEX_DATA_DIR.
  std::filesystem::path data_dir;
  std::string python = "/usr/bin/python3";
  bool progress = true;  ///< progress lines on stderr
};

struct ReproduceOutcome {
  int figures = 0;  ///< PNGs embedded in report.md
  int claims = 0;   ///< rows of the claims table
  int claims_held = 0;
  std::vector<std::string> notes;  ///< what was skipped or failed (also in the report)
  double wall_time_s = 0.0;
};

/// Runs everything and writes out/report.md. Throws InputError for bad options (before any
/// work), NumericalError when a stage fails.
ReproduceOutcome reproduce(const ReproduceOptions& options);

/// The folders reproduce reads (the rules of ReproduceOptions::plots_dir and data_dir).
std::filesystem::path resolve_plots_dir(const ReproduceOptions& options);
std::filesystem::path resolve_data_dir(const ReproduceOptions& options);

}  // namespace neurohex::report
