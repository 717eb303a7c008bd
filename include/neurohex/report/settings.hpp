#pragma once
/// @file settings.hpp
/// How much `neurohex reproduce` runs: the sizes of each experiment for one mode.
#include <string>
#include <vector>

#include "neurohex/experiment/adapt.hpp"
#include "neurohex/experiment/training.hpp"
#include "neurohex/reservoir/params.hpp"

namespace neurohex::report {

/// The forward-model settings of the figures' own experiments. These are report settings, not
/// the library's or the robot's defaults: each is the setting under which the forward-model
/// studies (docs/reservoir.md, scripts/studies/) found the paper's claim to hold, and the report
/// says which setting each figure uses. The robot's trained models keep their own defaults.
struct FigureSettings {
  /// Fig. 3a, error vs spectral radius: the library's reservoir (the paper's Table I, leak 0.9).
  reservoir::EsnParams radius_sweep;
  /// Fig. 3b, error vs size: the robot's forward-model reservoir (leak 0.3). With leak 0.9 a
  /// 30-neuron network forgets the time since the last swing and N = 100 wins (study: memory).
  reservoir::EsnParams size_sweep;
  /// Fig. 3 "with IP": a narrow Gaussian target (σ 0.05) adapted alone before the readout
  /// trains, at a rate matched to its width (study: the Weibull k 2 target drives the network
  /// to an effective radius > 1; σ 0.05 settles it at ≈ 0.85 for every radius).
  reservoir::IpParams ip;
  /// IP adapts alone during this share of the training part, the readout trains on the rest
  /// (the study's 1600 of 3200 steps on the 4000-sample recording).
  double ip_warmup_share = 0.5;
  /// Fig. 4, the sequential training whose readout is logged: no forgetting and a weak prior
  /// (λ 1, ρ(0) = I/β with β 10⁻⁸): the weights converge and predict as well (study). The
  /// robot's default λ 0.99 keeps re-estimating the readout from a ≈ 100-step window.
  reservoir::RlsParams fig4_rls;

  static FigureSettings paper_claims();
};

/// How much of everything is run.
enum class ReproduceMode {
  Smoke,  ///< seconds: tiny settings, for the test of the report's structure
  Quick,  ///< ≤ 10 minutes on 2 cores
  Full,   ///< ≤ 60 minutes on 2 cores
};

/// The sizes of each experiment for one mode.
struct ReproduceSettings {
  int fig3_trials = 10;            ///< the paper's Fig. 3: 10 trials per point
  std::vector<double> fig3_radii;  ///< spectral radii 0.1 … 1.5 (and the paper's 0.95)
  std::vector<int> fig3_sizes;     ///< reservoir sizes 10 … 100
  long fig3_sim_steps = 4000;      ///< simulated R1 recording: as long as the real one
  /// The training protocol's own defaults (experiment::TrainConfig): 2500 steps per gait (the
  /// paper's), 500 learning-off steps scored, 500 transition steps.
  long train_steps_per_gait = experiment::TrainConfig{}.steps_per_gait;
  long train_eval_steps = experiment::TrainConfig{}.eval_steps;
  long train_transition_steps = experiment::TrainConfig{}.transition_steps;
  long fig5_steps = 600;  ///< flat run per gait (the last fig5_window plotted)
  long fig5_window = 200;
  int table_seeds = 5;                  ///< ablation table: seeds 1…table_seeds
  int matrix_seeds = 3;                 ///< gait × scenario matrix
  int limit_seeds = 3;                  ///< every seed must pass a size
  double limit_resolution = 0.005;      ///< 0.5 cm
  bool limits_all_ablations = true;     ///< all four ablations (else the pure CPG only)
  bool limits = true;                   ///< search the limits at all
  int course_seeds = 5;                 ///< the course claim: seeds 1…course_seeds
  std::string course_preset = "mixed";  ///< the course of that claim (docs/course.md)
  /// The adaptation claim (docs/adaptation.md): a halved front-foot sensor from 40 s of a 120 s
  /// flat tetrapod walk, as `neurohex adapt` runs it, on seeds 1…adapt_seeds (0 = not run).
  int adapt_seeds = 5;
  std::string adapt_change = "foot-gain:L1:0.5@40";  ///< [ref] the issue's headline change
  long adapt_steps = experiment::kAdaptFlatSteps;    ///< 120 s, as `neurohex adapt` on flat
  /// The reservoir-earns-its-place claim: a weak front-foot sensor from the start of the
  /// course_preset course, --gait auto, gated against frozen and template (0 = not run).
  int earn_seeds = 5;
  std::string earn_change = "foot-gain:L1:0.3";  ///< [measured] docs/results.md, the search
  long run_steps_cap = 0;  ///< > 0: every scenario run ends after this many steps
  FigureSettings figures = FigureSettings::paper_claims();  ///< Fig. 3 and 4's experiments

  static ReproduceSettings for_mode(ReproduceMode mode);
};

/// "full", "quick" or "smoke".
const char* mode_name(ReproduceMode mode);

}  // namespace neurohex::report
