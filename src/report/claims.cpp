// The paper's claims as a pure function of the typed results.
#include "neurohex/report/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "neurohex/control/controller.hpp"
#include "neurohex/experiment/adapt.hpp"
#include "neurohex/report/format.hpp"

namespace neurohex::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNonFiniteNrmse = 1e9;  // a leg whose NRMSE is not finite counts as this bad
constexpr std::size_t kMinWeightSamples = 10;

Verdict verdict(bool b) {
  return b ? Verdict::Yes : Verdict::No;
}

std::string name(sim::TerrainKind s) {
  return std::string(sim::terrain_name(s));
}

const LimitRow* find_limit(const Results& r, sim::TerrainKind s, AblationKind a) {
  for (const auto& l : r.limits)
    if (l.scenario == s && l.ablation == a) return &l;
  return nullptr;
}

/// The most successes (ties: the shortest mean time); nullopt when no gait succeeded.
std::pair<std::optional<cpg::Gait>, std::string> best_gait(const Results& r, sim::TerrainKind s) {
  std::optional<cpg::Gait> best;
  Cell bc;
  for (const auto g : control::kTrainedGaits) {
    const Cell c = gait_cell(r.matrix, s, g);
    const bool better =
        !best || c.k > bc.k || (c.k == bc.k && c.k > 0 && c.mean_time() < bc.mean_time());
    if (better) {
      best = g;
      bc = c;
    }
  }
  if (bc.k == 0) return {std::nullopt, fmt::format("no gait succeeded ({} runs each)", bc.n)};
  return {best, fmt::format("{} ({} in {} s)", cpg::gait_name(*best), fraction(bc.k, bc.n),
                            number(bc.mean_time(), 1))};
}

struct Judge {
  const Results& r;
  const ReproduceSettings& s;
  const ClaimThresholds& t;
  std::vector<Claim> out;

  void scenario(sim::TerrainKind scenario, const std::string& claim, const std::string& paper) {
    const Cell c = ablation_cell(r.table, scenario, AblationKind::Full);
    out.push_back({claim, paper,
                   fmt::format("full system {} seeds, mean {} s", fraction(c.k, c.n),
                               number(c.mean_time(), 1)),
                   c.n ? verdict(c.k == c.n) : Verdict::NotApplicable});
  }

  void limit(sim::TerrainKind scenario, double paper_m, const std::string& claim,
             const std::string& paper) {
    const LimitRow* full = find_limit(r, scenario, AblationKind::Full);
    if (!full) {
      out.push_back({claim, paper, "not measured (limits skipped)", Verdict::NotApplicable});
      return;
    }
    const auto& m = full->search.limit_m;
    out.push_back({claim, paper,
                   m ? fmt::format("{:.3f} m = {:.0f} % of {:.3f} m ({} seed(s))", *m,
                                   100.0 * *m / full->reference_length_m, full->reference_length_m,
                                   s.limit_seeds)
                     : "none",
                   verdict(m && *m >= paper_m - t.tolerance)});
  }

  void forward_models() {
    const double fm = worst_train_nrmse(r.train);
    out.push_back({"forward models predict the foot signal (learning off, flat ground)",
                   "overlay closely (Fig. 5)",
                   std::isnan(fm)
                       ? "no training log"
                       : fmt::format("worst NRMSE over {} legs × {} gaits {:.3f} (goal ≤ {})",
                                     kLegCount, r.train.nrmse.size(), fm, t.fm_nrmse_goal),
                   std::isnan(fm) ? Verdict::NotApplicable : verdict(fm <= t.fm_nrmse_goal)});
  }

  void weights_converge() {
    const auto share_of = [&](const TrainSummary& train) {
      return train.weight_log ? weights_moved_share(*train.weight_log, t.tail_fraction) : kNaN;
    };
    const double share = share_of(r.fig4);
    const double robot = share_of(r.train);
    const double fm = worst_train_nrmse(r.fig4);
    const auto& rls = s.figures.fig4_rls;
    std::string measured =
        std::isnan(share)
            ? "not measured"
            : fmt::format(
                  "RLS λ {:g}, β {:g}: the last 10 % of each gait moves {:.0f} % of its "
                  "total change (worst gait; converged = ≤ {:.0f} %)",
                  rls.forgetting, rls.beta, 100.0 * share, 100.0 * t.converged_share);
    if (!std::isnan(share) && !std::isnan(fm))
      measured += fmt::format(", its models' worst NRMSE {:.3f}", fm);
    if (!std::isnan(robot))
      measured += fmt::format("; the training of the robot's weights: {:.0f} %", 100.0 * robot);
    out.push_back(
        {"readout weights converge within 2500 steps per gait", "converge (Fig. 4)", measured,
         std::isnan(share) ? Verdict::NotApplicable : verdict(share <= t.converged_share)});
  }

  void fig3(const std::vector<Fig3Point>& set, const std::string& where) {
    if (set.empty()) return;
    const auto sr = Fig3Sweep::SpectralRadius;
    const double small = fig3_median(set, sr, t.small_radius, false);
    const double paper = fig3_median(set, sr, t.paper_radius, false);
    if (!std::isnan(small) && !std::isnan(paper))
      out.push_back({"Fig. 3a: a small spectral radius is worse (" + where + ")", "yes",
                     fmt::format("median NRMSE SR 0.1: {:.3f}, SR 0.95: {:.3f}", small, paper),
                     verdict(small > paper)});
    double lo_ip = 1e9, hi_ip = -1e9, lo_off = 1e9, hi_off = -1e9;
    int at_least_paper = 0;
    for (const double v : s.fig3_radii) {
      if (v < t.paper_radius - t.tolerance) continue;
      ++at_least_paper;
      const double a = fig3_median(set, sr, v, true);
      const double b = fig3_median(set, sr, v, false);
      lo_ip = std::min(lo_ip, a), hi_ip = std::max(hi_ip, a);
      lo_off = std::min(lo_off, b), hi_off = std::max(hi_off, b);
    }
    if (hi_ip > lo_ip - 1e-12 && at_least_paper >= 2)
      out.push_back({"Fig. 3a: flat for SR ≥ 0.95 with IP (" + where + ")", "flat thanks to IP",
                     fmt::format("spread of medians over SR ≥ 0.95: with IP {:.3f}, without "
                                 "{:.3f} (flat = ≤ {})",
                                 hi_ip - lo_ip, hi_off - lo_off, t.flat_spread),
                     verdict(hi_ip - lo_ip <= t.flat_spread)});
    const double n30 = fig3_median(set, Fig3Sweep::Size, t.paper_size, false);
    const double n100 = fig3_median(set, Fig3Sweep::Size, t.large_size, false);
    if (!std::isnan(n30) && !std::isnan(n100))
      out.push_back({"Fig. 3b: N = 30 as good as N = 100 (" + where + ")", "yes",
                     fmt::format("median NRMSE N=30: {:.3f}, N=100: {:.3f} (tolerance {})", n30,
                                 n100, t.size_tolerance),
                     verdict(n30 <= n100 + t.size_tolerance)});
  }

  void best_gaits() {
    const std::array<std::pair<sim::TerrainKind, cpg::Gait>, 4> paper = {
        {{sim::TerrainKind::Gap, cpg::Gait::Caterpillar},
         {sim::TerrainKind::Obstacle, cpg::Gait::Wave},
         {sim::TerrainKind::Stairs, cpg::Gait::Wave},
         {sim::TerrainKind::Uneven, cpg::Gait::Tetrapod}}};
    for (const auto& [scenario, gait] : paper) {
      const auto [winner, text] = best_gait(r, scenario);
      const std::string g(cpg::gait_name(gait));
      out.push_back(
          {"best gait for " + name(scenario) + " is " + g, g, text, verdict(winner == gait)});
    }
  }

  /// The full system's limit minus the pure CPG's, when both were found.
  std::optional<double> limit_margin(sim::TerrainKind scenario) const {
    const LimitRow* f = find_limit(r, scenario, AblationKind::Full);
    const LimitRow* p = find_limit(r, scenario, AblationKind::PureCpg);
    if (!f || !p || !f->search.limit_m || !p->search.limit_m) return std::nullopt;
    return *f->search.limit_m - *p->search.limit_m;
  }

  void margins() {
    if (const auto m = limit_margin(sim::TerrainKind::Obstacle))
      out.push_back({"adaptation beats the pure CPG on the obstacle by ≥ 0.05 m", "– (no ablation)",
                     fmt::format("margin {:.3f} m", *m),
                     verdict(*m >= t.obstacle_margin_m - t.tolerance)});
    if (const auto m = limit_margin(sim::TerrainKind::Gap))
      out.push_back({"adaptation is never behind the pure CPG at the gap", "– (no ablation)",
                     fmt::format("margin {:.3f} m", *m), verdict(*m >= -t.tolerance)});
  }

  /// Choosing the gait buys capability or speed: auto succeeds on ≥ course_min_share of the
  /// seeds, no fixed gait more often, faster than each that succeeds as often, and within
  /// course_oracle_ratio of the oracle's median (docs/course.md).
  void course() {
    const auto find = [&](const std::string& v) -> const experiment::CourseVariantResult* {
      for (const auto& c : r.course)
        if (c.variant == v) return &c;
      return nullptr;
    };
    const auto* a = find("auto");
    if (!a) return;
    std::string text;
    bool holds = a->runs > 0 && a->successes >= t.course_min_share * a->runs - t.tolerance;
    for (const auto& c : r.course) {
      text += fmt::format("{}{} {}{}", text.empty() ? "" : "; ", c.variant,
                          fraction(c.successes, c.runs),
                          c.median_time_s ? " in " + number(*c.median_time_s, 1) + " s" : "");
      if (c.variant == "auto" || c.variant == "oracle") continue;
      holds = holds && c.successes <= a->successes;
      if (c.successes == a->successes && c.median_time_s)
        holds = holds && a->median_time_s && *a->median_time_s < *c.median_time_s;
    }
    const auto* o = find("oracle");
    if (o && o->median_time_s)
      holds = holds && a->median_time_s &&
              *a->median_time_s <= t.course_oracle_ratio * *o->median_time_s + t.tolerance;
    out.push_back({fmt::format("choosing its own gait (--gait auto) on the {} course beats every "
                               "fixed gait and stays within {:g} × the oracle",
                               s.course_preset, t.course_oracle_ratio),
                   "– (beyond the paper)", text, verdict(holds)});
  }

  /// The gated learner re-learns a changed sensor (docs/adaptation.md): its median
  /// re-adaptation time ≤ readapt_s, the frozen models and the template stay above stale_nrmse
  /// on the changed legs over the last 10 s, and the gated controller's events per minute over
  /// the last 30 s are at most the unchanged run's + events_margin_per_min.
  void adaptation() {
    if (!r.adapt) return;
    const auto& run = *r.adapt;
    const auto j = experiment::adapt_json(run.request, run.result);
    const auto& v = j.at("variants");
    const auto changed_worst = [&](const std::string& variant) {
      double w = 0.0;
      for (const int leg : run.result.changed_legs) {
        const auto& x = v.at(variant).at("nrmse_last_10s").at(std::string(leg_name(kAllLegs[leg])));
        w = std::max(w, x.is_null() ? kNonFiniteNrmse : x.get<double>());
      }
      return w;
    };
    const auto& readapt = v.at("gated").at("readapt_s");
    const double gated = changed_worst("gated"), frozen = changed_worst("frozen"),
                 tmpl = changed_worst("template");
    const double ev = v.at("gated").at("events_per_min_after").get<double>();
    const double ev0 = v.at("unchanged").at("events_per_min_after").get<double>();
    const bool holds = !readapt.is_null() && readapt.get<double>() <= t.readapt_s + t.tolerance &&
                       frozen > t.stale_nrmse && tmpl > t.stale_nrmse &&
                       ev <= ev0 + t.events_margin_per_min + t.tolerance;
    out.push_back(
        {fmt::format("a changed sensor ({}, flat, tetrapod) is re-learned by the gated reservoirs "
                     "within {:g} s, not by frozen ones or the template, without extra reflexes",
                     s.adapt_change, t.readapt_s),
         "– (beyond the paper)",
         fmt::format("gated re-adapts in {} (median of {} seed(s)); changed legs over the last "
                     "10 s: gated {}, frozen {}, template {} (stale = > {:g}); events/min in the "
                     "last 30 s: gated {}, unchanged {}",
                     readapt.is_null() ? "never" : number(readapt.get<double>(), 1) + " s",
                     run.request.seeds, number(gated, 2), number(frozen, 2), number(tmpl, 2),
                     t.stale_nrmse, number(ev, 1), number(ev0, 1)),
         verdict(holds)});
  }

  /// Where the learning pays: with a change from the start of the course, the gated learner
  /// succeeds on at least earn_seed_share of the seeds more than the frozen models and than
  /// the template.
  void reservoir_earns_place() {
    if (!r.earn) return;
    const auto& run = *r.earn;
    const auto successes = [&](const std::string& variant) {
      const auto& vs = run.request.variants;
      const auto it = std::find(vs.begin(), vs.end(), variant);
      int k = 0;
      if (it == vs.end()) return k;
      for (const auto& x : run.result.results[static_cast<std::size_t>(it - vs.begin())])
        k += x.success ? 1 : 0;
      return k;
    };
    const int n = run.request.seeds, g = successes("gated"), f = successes("frozen"),
              tp = successes("template");
    const bool holds = g - std::max(f, tp) >= t.earn_seed_share * n - t.tolerance;
    out.push_back(
        {fmt::format("with {} from the start of the {} course (--gait auto), the gated reservoirs "
                     "succeed on ≥ {:g} % of the seeds more than frozen ones and the template",
                     s.earn_change, s.course_preset, 100 * t.earn_seed_share),
         "– (beyond the paper)",
         fmt::format("gated {}, frozen {}, template {}", fraction(g, n), fraction(f, n),
                     fraction(tp, n)),
         verdict(holds)});
  }

  void reservoir_vs_template() {
    int full_k = 0, tmpl_k = 0, n = 0;
    for (const auto s_ : kTableScenarios) {
      const Cell full = ablation_cell(r.table, s_, AblationKind::Full);
      full_k += full.k;
      n += full.n;
      tmpl_k += ablation_cell(r.table, s_, AblationKind::Template).k;
    }
    out.push_back({"the reservoir earns its place over the template predictor (more successes)",
                   "– (no ablation)",
                   fmt::format("successes over the 4 scenarios: reservoir {}, template {}",
                               fraction(full_k, n), fraction(tmpl_k, n)),
                   n ? verdict(full_k > tmpl_k) : Verdict::NotApplicable});
  }
};

}  // namespace

const char* verdict_name(Verdict v) {
  return v == Verdict::Yes ? "yes" : v == Verdict::No ? "no" : "n/a";
}

double Cell::mean_time() const {
  return k ? time_sum / k : kNaN;
}
double Cell::mean_dist() const {
  return n ? dist_sum / n : kNaN;
}

namespace {
template <class Match>
Cell cell_of(const std::vector<RunRow>& rows, sim::TerrainKind scenario, Match match) {
  Cell c;
  for (const auto& row : rows) {
    if (row.scenario != scenario || !match(row)) continue;
    ++c.n;
    c.dist_sum += row.distance_m;
    if (row.success) {
      ++c.k;
      c.time_sum += row.time_s.value_or(0.0);
    }
  }
  return c;
}
}  // namespace

Cell ablation_cell(const std::vector<RunRow>& rows, sim::TerrainKind scenario, AblationKind a) {
  return cell_of(rows, scenario, [a](const RunRow& row) { return row.ablation == a; });
}

Cell gait_cell(const std::vector<RunRow>& rows, sim::TerrainKind scenario, cpg::Gait gait) {
  return cell_of(rows, scenario, [gait](const RunRow& row) { return row.gait == gait; });
}

double worst_train_nrmse(const TrainSummary& train) {
  if (train.nrmse.empty()) return kNaN;
  double m = 0.0;
  for (const auto& legs : train.nrmse)
    for (const double v : legs) m = std::max(m, std::isfinite(v) ? v : kNonFiniteNrmse);
  return m;
}

double weights_moved_share(const experiment::WeightLog& log, double tail_fraction) {
  std::map<cpg::Gait, std::vector<const std::vector<double>*>> rows;  // its own output row
  for (const auto& s : log.samples) {
    const auto& g = control::kTrainedGaits;
    const auto it = std::find(g.begin(), g.end(), s.gait);
    if (it != g.end() && it - g.begin() == s.output) rows[s.gait].push_back(&s.w);
  }
  const auto dist = [](const std::vector<double>& a, const std::vector<double>& b) {
    double sum = 0.0;
    for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) sum += (a[k] - b[k]) * (a[k] - b[k]);
    return std::sqrt(sum);
  };
  double worst = kNaN;
  for (const auto& [gait, ws] : rows) {
    if (ws.size() < kMinWeightSamples) continue;
    const auto tail_len = static_cast<std::size_t>(static_cast<double>(ws.size()) * tail_fraction);
    const std::size_t tail = ws.size() - std::max<std::size_t>(1, tail_len);
    const double total = dist(*ws.back(), *ws.front());
    const double share = total > 0 ? dist(*ws.back(), *ws[tail]) / total : 0.0;
    worst = std::isnan(worst) ? share : std::max(worst, share);
  }
  return worst;
}

std::vector<Claim> evaluate_claims(const Results& r, const ReproduceSettings& s,
                                   const ClaimThresholds& t) {
  Judge j{r, s, t, {}};
  using sim::TerrainKind;
  j.scenario(TerrainKind::Gap, "crosses the 0.15 m gap (44 % of body length), caterpillar",
             "crossed (Fig. 6)");
  j.limit(TerrainKind::Gap, t.paper_gap_m, "widest gap ≥ 0.15 m (44 % of body length)",
          "0.15 m was the maximum");
  j.scenario(TerrainKind::Obstacle, "climbs the 0.15 m obstacle (86 % of leg length), wave + BJ",
             "climbed (Fig. 7)");
  j.limit(TerrainKind::Obstacle, t.paper_obstacle_m,
          "highest obstacle ≥ 0.15 m (86 % of leg length)", "0.15 m");
  j.scenario(TerrainKind::Stairs, "climbs the stairs, wave + BJ", "climbed (Fig. 7)");
  j.scenario(TerrainKind::Uneven, "walks from uneven to even ground, tetrapod",
             "traversed (Fig. 7)");
  j.forward_models();
  j.weights_converge();
  j.fig3(r.fig3_real, "real data");
  j.fig3(r.fig3_sim, "simulated R1");
  j.best_gaits();
  j.margins();
  j.course();
  j.reservoir_vs_template();
  j.adaptation();
  j.reservoir_earns_place();
  return j.out;
}

}  // namespace neurohex::report
