#pragma once
/// @file limits.hpp
/// The limits: the widest gap / highest obstacle the robot gets past on every one of
/// K seeds, for the full system and for one ablation.
///
/// @code
///   experiment::LimitsConfig c;            // scenario gap, seeds 1…3, ablation pure_cpg
///   c.base.weights = "weights.json";
///   experiment::LimitsResult r = experiment::find_limits(c, /*progress=*/true);
///   r.adaptive.limit_m;                    // e.g. 0.20 (nullopt when even the easiest fails)
/// @endcode
///
/// Search (search_limit): the range [lo, hi] is a grid of `resolution` steps (0.5 cm). A size
/// "passes" when every seed succeeds (model.md §6). Bisection finds an edge (a passing size whose
/// next-larger size fails); success need not be monotonic, so a confirmation pass then tests
/// the neighbours: the size one below the edge (must pass, else the edge was an isolated
/// success and the search continues below) and the size two above (must fail, else the failure
/// was isolated and the search continues above). The limit is the first edge that survives
/// its confirmation; every probe is reported.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "neurohex/control/ablation.hpp"
#include "neurohex/experiment/run_config.hpp"

namespace neurohex::experiment {

/// The search grid and its stopping rules.
struct LimitSearchParams {
  double lo = 0.0;            ///< easiest size searched (m)
  double hi = 0.35;           ///< hardest size searched (m)
  double resolution = 0.005;  ///< bisection to 0.5 cm
  int max_rounds = 6;         ///< [choose] bisection + confirmation rounds before giving up

  /// Throws InputError naming `where` and the key.
  void validate(std::string_view where) const;
};

/// One size tested.
struct LimitProbe {
  double size_m = 0.0;
  bool passed = false;                         ///< every seed that ran succeeded
  std::vector<long long> seeds;                ///< the seeds that ran (a failure stops the rest)
  std::vector<bool> successes;                 ///< per seed that ran
  std::vector<std::optional<double>> times_s;  ///< time to success per seed that ran
};

/// What the search found.
struct LimitSearch {
  std::optional<double> limit_m;   ///< nullopt when even `lo` fails
  bool non_monotonic = false;      ///< some size below the limit failed
  std::vector<LimitProbe> probes;  ///< in the order they were run
};

/// Predicate of the search: tests one size.
using LimitProbeFn = std::function<LimitProbe(double size_m)>;

/// The search of the file comment over `probe` (each size is probed at most once).
LimitSearch search_limit(const LimitSearchParams& params, const LimitProbeFn& probe);

/// The ablations the limits (and reproduce) know: control/ablation.hpp's presets.
using AblationKind = control::AblationPreset;
/// Parses a preset name (control::parse_ablation_preset); InputError naming `option`.
AblationKind parse_ablation(std::string_view name, std::string_view option);
std::string_view ablation_kind_name(AblationKind kind);
/// Switches the ablation on in `config` (on top of the full system): control::apply.
void apply_ablation(AblationKind kind, RunConfig& config);

/// Reference lengths of the paper's ratios.
inline constexpr double kBodyLengthM = 0.34;  ///< gap as % of body length (44 %)
inline constexpr double kLegLengthM = 0.175;  ///< obstacle as % of leg length (86 %)

/// One limits experiment.
struct LimitsConfig {
  RunConfig base;  ///< scenario gap or obstacle, weights, world, agent
  int seeds = 3;   ///< seeds 1…K, all must succeed
  AblationKind ablation = AblationKind::PureCpg;
  LimitSearchParams search;  ///< defaults_for() sets the scenario's range
  int threads = 2;           ///< seeds run in parallel (one World each)

  /// The issue-5 range of a scenario: gap [0, 0.35] m, obstacle [0.01, 0.30] m.
  static LimitSearchParams defaults_for(sim::TerrainKind scenario);
  void validate(std::string_view where) const;
};

struct LimitsResult {
  LimitSearch adaptive;
  LimitSearch ablation;
  double reference_length_m = 0.0;
  double wall_time_s = 0.0;
  /// adaptive_limit_m, ablation_limit_m, reference_length_m, ratios, probes.
  nlohmann::json to_json(const LimitsConfig& config) const;
};

/// Probes `size_m` in `config` on seeds 1…seeds (threads at once; once a seed fails the
/// seeds not yet started are skipped). Throws InputError for a bad config.
LimitProbe probe_size(const RunConfig& config, double size_m, int seeds, int threads);

/// Runs both searches (full system, then the ablation). Progress lines on stderr if asked.
LimitsResult find_limits(const LimitsConfig& config, bool progress);

/// Sets the searched size (gap width or obstacle height) of `config`.
void set_limit_size(RunConfig& config, double size_m);

}  // namespace neurohex::experiment
