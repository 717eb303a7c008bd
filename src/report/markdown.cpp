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

std::string settings_section(const ReproduceSettings& s, const ClaimThresholds& t) {
  const auto& f = s.figures;
  const auto& a = f.radius_sweep.reservoir;
  const auto& ip = f.ip;
  std::string text = "## Settings of the figures' experiments\n\n";
  text += fmt::format(
      "These are report settings, not the library's or the robot's defaults: the robot's "
      "trained forward models (scenario runs, Fig. 5–7) keep the robot's defaults. Each is the "
      "setting under which the forward-model studies (docs/reservoir.md, `scripts/studies/`) "
      "found the paper's claim to hold.\n\n"
      "| figure | reservoir | IP / RLS | why |\n|---|---|---|---|\n"
      "| Fig. 3a (error vs spectral radius) | N {}, leak {:g} (the paper's Table I), input scale "
      "{:g} | IP off, and IP with a Gaussian target μ {:g}, σ {:g}, η {:g}, adapting alone on "
      "the first {:.0f} % of the training part, then frozen while the readout trains on the "
      "rest | the library's Weibull target (k 2, λ_W 0.3, 800 steps while the readout trains) "
      "only halves the damage above SR 1: it asks for a spread of outputs the weak input cannot "
      "drive, so it raises the gains to an effective radius > 1; the narrow target settles "
      "every radius at an effective radius ≈ 0.85 |\n",
      a.size, a.leak, a.input_scale, ip.gaussian_mean, ip.gaussian_std, ip.eta,
      100.0 * f.ip_warmup_share);
  text += fmt::format(
      "| Fig. 3b (error vs size) | SR {:g}, leak {:g} (the robot's forward models) | IP off (the "
      "claim), and the IP of Fig. 3a | with leak 0.9 a 30-neuron network forgets how long ago "
      "the last swing was within a few steps and N = 100 wins (memory); with leak 0.3 N = 30 is "
      "as good |\n",
      f.size_sweep.reservoir.spectral_radius, f.size_sweep.reservoir.leak);
  text += fmt::format(
      "| Fig. 4 (readout weights) | the robot's forward models | RLS forgetting λ {:g}, "
      "ρ(0) = I/β with β {:g}; the training protocol of the robot's weights ({} steps per gait) "
      "| with the robot's λ 0.99 the error converges but the large weights keep wandering along "
      "weakly excited directions, re-estimated from a ≈ 100-step window; without forgetting and "
      "with a weak prior they converge and predict as well. The robot keeps λ 0.99: forgetting "
      "lets a model that keeps learning follow a changed leg or ground |\n\n",
      f.fig4_rls.forgetting, f.fig4_rls.beta, s.train_steps_per_gait);
  text += fmt::format(
      "Thresholds of the claims (this project's reading of the paper's words): Fig. 3a "
      "\"small SR worse\" = median NRMSE at SR {:g} above that at SR {:g} (IP off); \"flat\" = "
      "the medians with IP over SR ≥ {:g} spread by ≤ {:g}; Fig. 3b \"as good as\" = median "
      "NRMSE(N = {}) ≤ median NRMSE(N = {}) + {:g} (IP off); Fig. 4 \"converged\" = in every "
      "gait the last {:.0f} % of its logged training moves R1's readout by ≤ {:.0f} % of its "
      "total change; forward models: worst NRMSE ≤ {:g}.\n\n",
      t.small_radius, t.paper_radius, t.paper_radius, t.flat_spread, t.paper_size, t.large_size,
      t.size_tolerance, 100.0 * t.tail_fraction, 100.0 * t.converged_share, t.fm_nrmse_goal);
  return text;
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
  t += "\n";
  t += settings_section(s, ClaimThresholds{});
  t += "## Figures\n\n";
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
