#pragma once
/// @file adapt.hpp
/// `neurohex adapt`: one change of the body, the senses or the ground (sim/changes.hpp), run
/// with six variants of the controller, and how well each one's forward models predict before
/// and after the change (docs/adaptation.md).
///
/// Variants (all from the same trained weights, the same seeds):
/// - gated: continual learning through the novelty gate (control/novelty_gate.hpp) — the full
///   system;
/// - frozen: the reservoirs as trained, no learning;
/// - template: the CPG's stance flag with a fixed lag instead of the reservoirs;
/// - always: learning on in every step (the paper's online learning);
/// - pure_cpg: no reflex, no backbone control (the forward models still predict);
/// - unchanged: gated, without the change (the yardstick).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "neurohex/experiment/run_config.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::experiment {

inline constexpr std::array<const char*, 6> kAdaptVariants = {"gated",  "frozen",   "template",
                                                              "always", "pure_cpg", "unchanged"};

/// The default length of an adapt run on flat ground: 120 s at the control rate (the yardstick
/// walk of docs/adaptation.md: onset at 40 s, 80 s to re-adapt).
inline constexpr long kAdaptFlatSteps = 120 * static_cast<long>(kControlRateHz);

/// How the metrics are taken.
struct AdaptMetricParams {
  double window_s = 10.0;       ///< "first 10 s after", "last 10 s"
  double rolling_s = 5.0;       ///< rolling NRMSE window of the re-adaptation time (≈ 3 strides)
  double readapt_nrmse = 0.25;  ///< every leg at most this, from then to the end
  double events_tail_s = 30.0;  ///< events per minute "after" = over the run's last 30 s
  long warmup_steps = 300;      ///< left out of "before" (the filters charge)
};

/// One leg's signals at every control step of a run (AdaptRequest::trace_leg): the foot signal
/// d, the prediction, the filtered error, and whether it searched, elevated, had its gate open.
struct LegTrace {
  std::vector<float> target, prediction, filtered_error;
  std::vector<std::uint8_t> searching, elevate, gate_open;
};

/// One variant on one seed.
struct AdaptSeedResult {
  std::array<std::optional<double>, kLegCount> nrmse_before{};
  std::array<std::optional<double>, kLegCount> nrmse_first_10s{};
  std::array<std::optional<double>, kLegCount> nrmse_last_10s{};
  std::optional<double> readapt_s;
  double events_per_min_before = 0.0;
  double events_per_min_after = 0.0;
  double distance_m = 0.0;
  double heading_drift_deg = 0.0;
  bool success = false;
  std::string status;
  double cpu_time_s = 0.0;
  LegTrace trace;  ///< empty unless AdaptRequest::trace_leg
};

struct AdaptRequest {
  RunConfig base;  ///< scenario, gait, steps, weights, world.changes, agent
  int seeds = 1;   ///< seeds base.seed … base.seed + seeds − 1
  std::vector<std::string> variants = {kAdaptVariants.begin(), kAdaptVariants.end()};
  int jobs = 0;                  ///< parallel runs; 0 = the machine's cores
  std::string series_dir;        ///< if set: DIR/<variant>-seed<S>.csv of every run
  std::optional<int> trace_leg;  ///< if set: keep this leg's LegTrace of every run (leg index)
  AdaptMetricParams metrics;
};

struct AdaptResult {
  /// results[v][s]: variant v (request.variants order), seed s.
  std::vector<std::vector<AdaptSeedResult>> results;
  double onset_s = 0.0;  ///< the earliest onset of the changes
  std::vector<int> changed_legs;
  double wall_time_s = 0.0;
};

/// The RunConfig of a variant on a seed. Throws InputError for an unknown variant.
RunConfig adapt_variant_config(const RunConfig& base, const std::string& variant, long long seed);
/// Runs every variant on every seed. Throws InputError for a bad request (no change, no
/// weights, …).
AdaptResult run_adapt(const AdaptRequest& request);
/// The JSON of the issue: per variant nrmse_before, nrmse_first_10s, nrmse_last_10s (leg →
/// value), readapt_s, events_per_min_before, events_per_min_after, distance_m, success; medians
/// over seeds, with per_seed when there are several.
nlohmann::json adapt_json(const AdaptRequest& request, const AdaptResult& result);
/// The table for the terminal.
std::string adapt_table(const AdaptRequest& request, const AdaptResult& result);

}  // namespace neurohex::experiment
