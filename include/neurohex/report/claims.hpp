#pragma once
/// @file claims.hpp
/// The paper's claims, judged from the typed results: a pure function (no files, no MuJoCo), so
/// every claim's yes/no edge has a unit test (tests/report/test_claims.cpp).
///
/// @code
///   const auto claims = report::evaluate_claims(results, settings);
///   for (const auto& c : claims) fmt::print("{}: {}\n", c.claim, verdict_name(c.holds));
/// @endcode
#include <string>
#include <vector>

#include "neurohex/report/results.hpp"
#include "neurohex/report/settings.hpp"

namespace neurohex::report {

/// The thresholds of the claims and the sizes they compare.
struct ClaimThresholds {
  double fm_nrmse_goal = 0.25;         ///< [choose] forward models: worst NRMSE on flat ground
  double paper_gap_m = 0.15;           ///< [ref] the paper's widest gap (44 % of body length)
  double paper_obstacle_m = 0.15;      ///< [ref] the paper's highest obstacle (86 % of leg length)
  double obstacle_margin_m = 0.05;     ///< [choose] full − pure CPG on the obstacle
  double converged_share = 0.1;        ///< [choose] Fig. 4: last 10 % moves < 10 % of the change
  double tail_fraction = 0.1;          ///< [choose] Fig. 4: the "last 10 %" of the logged samples
  double flat_spread = 0.05;           ///< [choose] Fig. 3a: "flat" = medians within 0.05 NRMSE
  double size_tolerance = 0.02;        ///< [choose] Fig. 3b: N = 30 within 0.02 of N = 100
  double small_radius = 0.1;           ///< Fig. 3a: the small spectral radius compared
  double paper_radius = 0.95;          ///< [ref] the paper's spectral radius
  int paper_size = 30;                 ///< [ref] the paper's reservoir size
  int large_size = 100;                ///< Fig. 3b: the large reservoir compared
  double course_min_share = 0.8;       ///< [choose] course: auto succeeds on ≥ 4 of 5 seeds
  double course_oracle_ratio = 1.25;   ///< [choose] course: auto's median ≤ 1.25 × the oracle's
  double readapt_s = 30.0;             ///< [ref] adaptation: re-adapted within 30 s of the onset
  double stale_nrmse = 0.4;            ///< [ref] adaptation: frozen and template stay above this
  double events_margin_per_min = 2.0;  ///< [ref] adaptation: events ≤ the unchanged run's + 2
  double earn_seed_share = 0.4;        ///< [ref] earns its place: ≥ 2 of 5 more seeds than both
  double tolerance = 1e-9;             ///< comparisons of measured sizes with the thresholds
};

enum class Verdict { Yes, No, NotApplicable };
/// "yes", "no", "n/a".
const char* verdict_name(Verdict v);

struct Claim {
  std::string claim;     ///< what is claimed
  std::string paper;     ///< what the paper shows
  std::string measured;  ///< what this run measured
  Verdict holds = Verdict::NotApplicable;
};

/// Every claim, in the report's order.
std::vector<Claim> evaluate_claims(const Results& results, const ReproduceSettings& settings,
                                   const ClaimThresholds& thresholds = {});

/// Fig. 4: the share of each gait's readout change (its own output row) made in the last
/// `tail_fraction` of its logged samples, worst gait; NaN with fewer than 10 samples per gait.
double weights_moved_share(const experiment::WeightLog& log, double tail_fraction);

/// Worst NRMSE over gaits and legs (a non-finite one counts as huge); NaN when none.
double worst_train_nrmse(const TrainSummary& train);

/// Successes and runs of one cell of a table (scenario × ablation or scenario × gait).
struct Cell {
  int n = 0, k = 0;
  double time_sum = 0.0, dist_sum = 0.0;
  double mean_time() const;
  double mean_dist() const;
};
Cell ablation_cell(const std::vector<RunRow>& rows, sim::TerrainKind scenario, AblationKind a);
Cell gait_cell(const std::vector<RunRow>& rows, sim::TerrainKind scenario, cpg::Gait gait);

/// The scenarios, ablations and gaits of the tables, in the report's order.
inline constexpr std::array kTableScenarios = {sim::TerrainKind::Gap, sim::TerrainKind::Obstacle,
                                               sim::TerrainKind::Stairs, sim::TerrainKind::Uneven};
inline constexpr std::array kTableAblations = {AblationKind::Full, AblationKind::PureCpg,
                                               AblationKind::NoReflexes, AblationKind::NoBackbone,
                                               AblationKind::Template};

}  // namespace neurohex::report
