// report.md: the claims table, the figures and the tables, from typed data.
#include "neurohex/report/markdown.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "neurohex/control/controller.hpp"
#include "neurohex/report/format.hpp"

namespace neurohex::report {

std::string ablation_table(const Results& r) {
  std::string t =
      "| scenario | ablation | success | mean time to success (s) | mean distance (m) |\n"
      "|---|---|---|---|---|\n";
  for (const auto s : kTableScenarios)
    for (const auto a : kTableAblations) {
      const Cell c = ablation_cell(r.table, s, a);
      t += fmt::format("| {} | {} | {} | {} | {} |\n", sim::terrain_name(s),
                       experiment::ablation_kind_name(a), fraction(c.k, c.n),
                       number(c.mean_time(), 1), number(c.mean_dist(), 2));
    }
  return t;
}

std::string matrix_table(const Results& r) {
  std::string t = "| scenario |";
  for (const auto g : control::kTrainedGaits) t += fmt::format(" {} |", cpg::gait_name(g));
  t += "\n|---|---|---|---|\n";
  for (const auto s : kTableScenarios) {
    t += fmt::format("| {} |", sim::terrain_name(s));
    for (const auto g : control::kTrainedGaits) {
      const Cell c = gait_cell(r.matrix, s, g);
      t += fmt::format(" {} ({} s) |", fraction(c.k, c.n), number(c.mean_time(), 1));
    }
    t += "\n";
  }
  return t;
}

std::string limits_table(const Results& r) {
  if (r.limits.empty()) return "*Limits not searched in this mode.*\n";
  std::string t =
      "| scenario | ablation | limit (m) | ratio | probes | non-monotonic |\n"
      "|---|---|---|---|---|---|\n";
  for (const auto& l : r.limits) {
    const auto& m = l.search.limit_m;
    t += fmt::format("| {} | {} | {} | {} | {} | {} |\n", sim::terrain_name(l.scenario),
                     experiment::ablation_kind_name(l.ablation), m ? number(*m, 3) : "none",
                     m ? number(*m / l.reference_length_m, 2) : "–", l.search.probes.size(),
                     l.search.non_monotonic ? "yes" : "no");
  }
  return t;
}

std::string render_report(const Results& r, const ReproduceSettings& s,
                          const std::vector<Claim>& claims,
                          const std::vector<WrittenFigure>& figures, const ReportRun& run) {
  std::string t = "# neurohex: reproduction of Manoonpong et al., IJCNN 2014\n\n";
  t += fmt::format(
      "Mode **{}**, {} thread(s), {:.0f} s wall time. Weights: `{}`. Fig. 3: {} trial(s) per "
      "point. Scenario tables: seeds 1…{} (ablations), 1…{} (gait matrix). Limits: {}. Rerun: "
      "`neurohex reproduce{} --out DIR`.\n\n",
      mode_name(run.mode), run.threads, run.wall_time_s, r.weights, s.fig3_trials, s.table_seeds,
      s.matrix_seeds,
      s.limits ? fmt::format("{} seed(s), resolution {} m", s.limit_seeds, s.limit_resolution)
               : std::string("skipped"),
      run.mode == ReproduceMode::Quick ? " --quick" : "");
  t += "## Claims\n\n| claim | paper | measured | holds |\n|---|---|---|---|\n";
  for (const auto& c : claims)
    t +=
        fmt::format("| {} | {} | {} | {} |\n", c.claim, c.paper, c.measured, verdict_name(c.holds));
  t += "\n## Figures\n\n";
  auto sorted = figures;
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& f : sorted) t += f.markdown + "\n";
  t += "## Ablations (model.md §7 a–d)\n\nDefault terrain of each scenario, learning off, each "
       "scenario's default gait. Per-run rows: [ablations.csv](ablations.csv).\n\n" +
       ablation_table(r);
  t += "\n## Gait × scenario (full system)\n\nSuccesses and mean time to success. Rows: "
       "[gait_matrix.csv](gait_matrix.csv).\n\n" +
       matrix_table(r);
  t += "\n## Limits\n\nWidest gap / highest obstacle passed on every seed (bisection to the "
       "resolution with a confirmation of the neighbouring sizes; `neurohex limits`).\n\n" +
       limits_table(r);
  if (!r.notes.empty()) {
    t += "\n## Notes\n\n";
    for (const auto& n : r.notes) t += "- " + n + "\n";
  }
  return t;
}

}  // namespace neurohex::report
