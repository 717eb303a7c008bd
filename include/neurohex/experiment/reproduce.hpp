#pragma once
/// @file reproduce.hpp
/// `neurohex reproduce`: every experiment of SPEC §7 in one call, written as DIR/report.md with
/// the figures (PNG, drawn by scripts/plots/*.py from the CSV of the same name next to each
/// PNG), the ablation table, the limits, the gait × scenario matrix and the claims table.
///
/// @code
///   experiment::ReproduceOptions o;
///   o.out = "repro";
///   o.mode = experiment::ReproduceMode::Quick;   // ≤ 10 min on 2 cores; Full ≤ 60 min
///   const auto outcome = experiment::reproduce(o);  // trains weights when o.weights is empty
/// @endcode
///
/// Steps (progress lines on stderr): train (or load) the forward models → Fig. 3 on the real
/// data and on the simulated R1 leg → Fig. 4 (readout weights during training) → Fig. 5 (flat
/// runs per gait) → Fig. 6 (gap traces) → Fig. 7 (snapshots) → ablation table → gait matrix →
/// limits → plots → report.md. Independent runs go to `threads` worker threads (one MuJoCo
/// World each).
#include <filesystem>
#include <string>
#include <vector>

namespace neurohex::experiment {

/// How much of everything is run.
enum class ReproduceMode {
  Smoke,  ///< seconds: tiny settings, for the test of the report's structure
  Quick,  ///< ≤ 10 minutes on 2 cores
  Full,   ///< ≤ 60 minutes on 2 cores
};

/// The sizes of each experiment for one mode.
struct ReproduceSettings {
  int fig3_trials = 10;               ///< SPEC §7.1: 10 trials per point
  std::vector<double> fig3_radii;     ///< SPEC §7.1: 0.1 … 1.5
  std::vector<int> fig3_sizes;        ///< SPEC §7.1: 10 … 100
  long fig3_sim_steps = 3000;         ///< length of the simulated R1 recording
  long train_steps_per_gait = 2500;   ///< SPEC §3.4
  long train_eval_steps = 500;        ///< issue 5
  long train_transition_steps = 500;  ///< training.hpp default
  long fig5_steps = 600;              ///< flat run per gait (the last fig5_window plotted)
  long fig5_window = 200;
  int table_seeds = 5;               ///< ablation table: seeds 1…table_seeds
  int matrix_seeds = 3;              ///< gait × scenario matrix
  int limit_seeds = 3;               ///< issue 5
  double limit_resolution = 0.005;   ///< issue 5: 0.5 cm
  bool limits_all_ablations = true;  ///< all four ablations (else the pure CPG only)
  bool limits = true;                ///< search the limits at all
  long run_steps_cap = 0;            ///< > 0: every scenario run ends after this many steps

  static ReproduceSettings for_mode(ReproduceMode mode);
};

struct ReproduceOptions {
  std::filesystem::path out;  ///< report folder (created)
  std::string weights;        ///< "" = train into out/weights.json
  ReproduceMode mode = ReproduceMode::Full;
  int threads = 2;                  ///< worker threads
  std::filesystem::path plots_dir;  ///< "" = NEUROHEX_PLOTS_DIR or the source tree's
  std::filesystem::path data_dir;   ///< "" = NEUROHEX_DATA_DIR or the source tree's ../shared/data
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

}  // namespace neurohex::experiment
