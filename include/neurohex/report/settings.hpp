#pragma once
/// @file settings.hpp
/// How much `neurohex reproduce` runs: the sizes of each experiment for one mode.
#include <vector>

namespace neurohex::report {

/// How much of everything is run.
enum class ReproduceMode {
  Smoke,  ///< seconds: tiny settings, for the test of the report's structure
  Quick,  ///< ≤ 10 minutes on 2 cores
  Full,   ///< ≤ 60 minutes on 2 cores
};

/// The sizes of each experiment for one mode.
struct ReproduceSettings {
  int fig3_trials = 10;               ///< the paper's Fig. 3: 10 trials per point
  std::vector<double> fig3_radii;     ///< spectral radii 0.1 … 1.5 (and the paper's 0.95)
  std::vector<int> fig3_sizes;        ///< reservoir sizes 10 … 100
  long fig3_sim_steps = 3000;         ///< length of the simulated R1 recording
  long train_steps_per_gait = 2500;   ///< the paper's training length per gait
  long train_eval_steps = 500;        ///< learning-off steps scored per gait
  long train_transition_steps = 500;  ///< the training protocol's default
  long fig5_steps = 600;              ///< flat run per gait (the last fig5_window plotted)
  long fig5_window = 200;
  int table_seeds = 5;               ///< ablation table: seeds 1…table_seeds
  int matrix_seeds = 3;              ///< gait × scenario matrix
  int limit_seeds = 3;               ///< every seed must pass a size
  double limit_resolution = 0.005;   ///< 0.5 cm
  bool limits_all_ablations = true;  ///< all four ablations (else the pure CPG only)
  bool limits = true;                ///< search the limits at all
  long run_steps_cap = 0;            ///< > 0: every scenario run ends after this many steps

  static ReproduceSettings for_mode(ReproduceMode mode);
};

/// "full", "quick" or "smoke".
const char* mode_name(ReproduceMode mode);

}  // namespace neurohex::report
