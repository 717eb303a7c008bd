#pragma once
/// @file reproduce_stages.hpp
/// The stages of `neurohex reproduce` (reproduce.hpp), each producing the rows behind one
/// figure or table. Every stage is deterministic for its seeds.
#include <optional>
#include <string>
#include <vector>

#include "neurohex/experiment/limits.hpp"
#include "neurohex/experiment/reproduce.hpp"
#include "neurohex/experiment/run_config.hpp"

namespace neurohex::experiment::repro {

// ---- Fig. 3: forward-model error vs spectral radius and reservoir size ----

/// One trial of one point.
struct Fig3Point {
  std::string sweep;  ///< "spectral_radius" or "size"
  double value = 0.0;
  bool ip = false;  ///< Weibull IP (else IP off)
  int trial = 0;    ///< the network seed is trial + 1
  double nrmse = 0.0;
  double mse = 0.0;
};

/// Both sweeps on (input, target), trained on the first 80 % and scored on the rest.
std::vector<Fig3Point> fig3_sweeps(const std::vector<double>& input,
                                   const std::vector<double>& target,
                                   const ReproduceSettings& settings, int threads);
std::string fig3_csv(const std::vector<Fig3Point>& points);
/// Median NRMSE of one point (NaN when absent).
double fig3_median(const std::vector<Fig3Point>& points, const std::string& sweep, double value,
                   bool ip);

// ---- scenario runs ----

/// One scenario run of a table.
struct RunRow {
  std::string scenario;
  std::string gait;
  std::string ablation;
  long long seed = 1;
  std::string status;
  bool success = false;
  std::optional<double> time_s;  ///< time to success
  double distance_m = 0.0;
  bool flipped = false;
};

/// The config of a scenario run with the default terrain, the given gait ("" = the scenario's)
/// and ablation, learning off.
RunConfig scenario_config(sim::TerrainKind scenario, const std::string& gait, AblationKind ablation,
                          const std::string& weights, const ReproduceSettings& settings);
/// Runs each config (stop on success or flip, no CSV) on `threads` threads; with `progress`, a
/// line on stderr after every tenth of the runs.
std::vector<RunRow> run_rows(const std::vector<RunConfig>& configs,
                             const std::vector<std::string>& ablation_names, int threads,
                             bool progress = false);
std::string run_rows_csv(const std::vector<RunRow>& rows);

/// Fig. 5: flat runs of each trained gait; CSV gait,step,time_s,input,target,prediction.
std::string fig5_csv(const std::string& weights, const ReproduceSettings& settings, int threads,
                     std::vector<double>* sim_input, std::vector<double>* sim_target);
/// Fig. 6: one adaptive gap run (seed 1); CSV of R1's error, A, A_prev, the BJ and R1's joints.
/// `crossed` receives whether the run succeeded.
std::string fig6_csv(const std::string& weights, const ReproduceSettings& settings, bool* crossed);
/// Fig. 7: snapshots (PNG) of an adaptive run of `scenario` at four moments up to success
/// into `dir`; CSV scenario,step,time_s,file. Throws render::RenderError when rendering fails.
std::string fig7_snapshots(sim::TerrainKind scenario, const std::string& weights,
                           const ReproduceSettings& settings, const std::filesystem::path& dir);

/// One limit of the limits table.
struct LimitRow {
  std::string scenario;
  std::string ablation;
  LimitSearch search;
  double reference_length_m = 0.0;
};
/// The limits of gap and obstacle for the full system and the settings' ablations.
std::vector<LimitRow> limit_rows(const std::string& weights, const ReproduceSettings& settings,
                                 int threads, bool progress);
std::string limit_rows_csv(const std::vector<LimitRow>& rows);

}  // namespace neurohex::experiment::repro
