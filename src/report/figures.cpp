// The report's figures: CSV text from the typed results, then the plot and the Markdown block.
#include "neurohex/report/figures.hpp"

#include <fmt/format.h>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/report/format.hpp"

namespace neurohex::report {

namespace {

const char* yes_no(bool b) {
  return b ? "yes" : "no";
}

std::string optional_number(const std::optional<double>& v) {
  return v ? fmt::format("{:.3f}", *v) : std::string();
}

std::string fig3_csv(const std::vector<Fig3Point>& points) {
  std::string csv = "sweep,value,ip,trial,nrmse,mse\n";
  for (const auto& p : points)
    csv += fmt::format("{},{},{},{},{:.6g},{:.6g}\n", fig3_sweep_name(p.sweep), p.value,
                       p.ip ? "on" : "off", p.trial, p.nrmse, p.mse);
  return csv;
}

std::string fig5_csv(const std::vector<Fig5Trace>& traces) {
  std::string csv = "gait,step,time_s,input,target,prediction\n";
  for (const auto& t : traces)
    for (std::size_t i = 0; i < t.step.size(); ++i)
      csv += fmt::format("{},{},{:.4f},{:.5f},{:.5f},{:.5f}\n", cpg::gait_name(t.gait), t.step[i],
                         t.time_s[i], t.input[i], t.target[i], t.prediction[i]);
  return csv;
}

std::string fig6_csv(const Fig6Trace& t) {
  std::string csv =
      "time_s,error,A,A_prev,bj_command_deg,bj_angle_deg,tc_deg,ctr_deg,fti_deg,x_m\n";
  for (std::size_t i = 0; i < t.time_s.size(); ++i)
    csv += fmt::format("{:.4f},{:.5f},{:.5f},{:.5f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.4f}\n",
                       t.time_s[i], t.error[i], t.a[i], t.a_prev[i], t.bj_command_deg[i],
                       t.bj_angle_deg[i], t.tc_deg[i], t.ctr_deg[i], t.fti_deg[i], t.x_m[i]);
  return csv;
}

std::string fig7_csv(const Fig7Run& run) {
  std::string csv = "scenario,step,time_s,file,success\n";
  for (std::size_t k = 0; k < run.steps.size(); ++k)
    csv += fmt::format("{},{},{:.3f},{},{}\n", sim::terrain_name(run.scenario), run.steps[k],
                       static_cast<double>(run.steps[k]) * kControlStepS, run.files[k],
                       run.success ? 1 : 0);
  return csv;
}

/// The traced leg of seed 1 through the change's onset, gated and frozen (empty when not
/// traced).
std::string adapt_csv(const AdaptRun& run) {
  std::string csv = "variant,leg,onset_s,time_s,d,prediction,error,searching,elevate,gate\n";
  if (!run.request.trace_leg) return csv;
  const auto leg = leg_name(kAllLegs[static_cast<std::size_t>(*run.request.trace_leg)]);
  for (std::size_t v = 0; v < run.request.variants.size(); ++v) {
    const auto& name = run.request.variants[v];
    if ((name != "gated" && name != "frozen") || run.result.results[v].empty()) continue;
    const auto& t = run.result.results[v][0].trace;
    for (std::size_t i = 0; i < t.target.size(); ++i)
      csv += fmt::format("{},{},{:g},{:.4f},{:.4g},{:.4g},{:.4g},{},{},{}\n", name, leg,
                         run.result.onset_s, static_cast<double>(i + 1) * kControlStepS,
                         t.target[i], t.prediction[i], t.filtered_error[i], t.searching[i],
                         t.elevate[i], t.gate_open[i]);
  }
  return csv;
}

std::string limit_rows_csv(const std::vector<LimitRow>& rows) {
  std::string csv = "scenario,ablation,limit_m,reference_length_m,ratio,non_monotonic,probes\n";
  for (const auto& r : rows) {
    const auto& l = r.search.limit_m;
    csv += fmt::format("{},{},{},{},{},{},{}\n", sim::terrain_name(r.scenario),
                       experiment::ablation_kind_name(r.ablation), l ? number(*l, 3) : "",
                       r.reference_length_m, l ? number(*l / r.reference_length_m, 3) : "",
                       r.search.non_monotonic ? 1 : 0, r.search.probes.size());
  }
  return csv;
}

}  // namespace

std::string run_rows_csv(const std::vector<RunRow>& rows) {
  std::string csv =
      "scenario,gait,ablation,seed,status,success,time_to_success_s,distance_m,"
      "flipped\n";
  for (const auto& r : rows)
    csv += fmt::format("{},{},{},{},{},{},{},{:.3f},{}\n", sim::terrain_name(r.scenario),
                       cpg::gait_name(r.gait), experiment::ablation_kind_name(r.ablation), r.seed,
                       r.status, r.success ? 1 : 0, optional_number(r.time_s), r.distance_m,
                       r.flipped ? 1 : 0);
  return csv;
}

std::vector<Figure> figures_of(const Results& r) {
  std::vector<Figure> f;
  if (r.fig4.weight_log)
    f.push_back({"fig4_weights", "fig4", experiment::weight_log_csv(*r.fig4.weight_log),
                 "Fig. 4: the readout weights of R1 during sequential training (wave, tetrapod, "
                 "caterpillar), one panel per output; RLS without forgetting (λ 1) and a weak "
                 "prior (β 10⁻⁸), the report's Fig. 4 setting (Settings)."});
  f.push_back({"fig5_prediction", "fig5", fig5_csv(r.fig5),
               "Fig. 5: R1's CTr efference copy (input), preprocessed foot signal (target) and the "
               "forward model's prediction on flat ground, learning off, per gait."});
  if (!r.fig3_real.empty())
    f.push_back({"fig3_real", "fig3", fig3_csv(r.fig3_real),
                 "Fig. 3 (real AMOS-II data, R1, tetrapod): held-out NRMSE vs spectral radius (N = "
                 "30, leak 0.9) and vs reservoir size (SR 0.95, leak 0.3), with the narrow "
                 "Gaussian IP and without; median and quartiles over the trials (Settings)."});
  if (!r.fig3_sim.empty())
    f.push_back(
        {"fig3_sim", "fig3", fig3_csv(r.fig3_sim),
         "Fig. 3 (simulated R1 leg, tetrapod on flat ground, this project's MuJoCo robot): "
         "held-out NRMSE vs spectral radius and reservoir size, with and without IP (the same "
         "settings as on the real data)."});
  f.push_back({"fig6_gap", "fig6", fig6_csv(r.fig6),
               fmt::format("Fig. 6: the 0.15 m gap with the caterpillar gait, seed 1 (crossed: "
                           "{}): R1's error, A and A_prev; the BJ command and angle; R1's TC, CTr "
                           "and FTi.",
                           yes_no(r.fig6.crossed))});
  for (const auto& run : r.fig7) {
    if (run.error) continue;
    const auto name = sim::terrain_name(run.scenario);
    f.push_back(
        {fmt::format("fig7_{}", name), "fig7", fig7_csv(run),
         fmt::format("Fig. 7: the {} run (adaptive, its default gait) at four moments up to "
                     "success or the time limit.",
                     name)});
  }
  if (r.adapt && r.adapt->request.trace_leg)
    f.push_back(
        {"adapt_onset", "adapt", adapt_csv(*r.adapt),
         fmt::format("Adaptation: {} as `neurohex adapt` runs it (flat ground, tetrapod, seed "
                     "{}): the changed leg's foot signal, prediction and filtered error, its "
                     "novelty gate and its reflex onsets, gated learner (top) against frozen "
                     "reservoirs (bottom); the grey line is the onset.",
                     r.adapt->request.base.world.changes.front(), r.adapt->request.base.seed)});
  if (!r.limits.empty())
    f.push_back({"limits", "limits", limit_rows_csv(r.limits),
                 "Limits: the widest gap and highest obstacle passed on every seed, full system "
                 "vs ablations, as a share of the body length (gap) and leg length (obstacle)."});
  return f;
}

WrittenFigure write_figure(const Figure& figure, const std::filesystem::path& out,
                           const PlotTool& tool, std::vector<std::string>& notes) {
  const auto csv = out / (figure.name + ".csv");
  const auto png = out / (figure.name + ".png");
  write_file_atomically(csv, figure.csv);
  WrittenFigure w{figure.name, "", run_plot(tool, figure.script, csv, png)};
  if (w.plotted) {
    w.markdown = fmt::format("![{0}]({0}.png)\n\n*{1}* Data: [{0}.csv]({0}.csv).\n", figure.name,
                             figure.caption);
  } else {
    notes.push_back(fmt::format(
        "{0}.png: plotting failed (see {0}.png.log); the data is in {0}.csv", figure.name));
    w.markdown = fmt::format("*{0} — plot failed; data: [{0}.csv]({0}.csv).*\n", figure.name);
  }
  return w;
}

}  // namespace neurohex::report
