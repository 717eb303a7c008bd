// The scenario stages of `neurohex reproduce`: tables, Fig. 5, Fig. 6, Fig. 7 and the limits.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "neurohex/core/units.hpp"
#include "neurohex/experiment/recorder.hpp"
#include "neurohex/experiment/reproduce_stages.hpp"
#include "neurohex/experiment/reproduce_util.hpp"
#include "neurohex/experiment/runner.hpp"

namespace neurohex::experiment::repro {

namespace {

constexpr int kSnapshotCount = 4;  // moments of each Fig. 7 run: ¼, ½, ¾ of the way and success

RunOptions fast_options() {
  RunOptions o;
  o.record_series = false;
  o.stop_on_success = true;
  o.stop_on_flip = true;
  return o;
}

RunConfig adaptive_config(sim::TerrainKind scenario, const std::string& gait,
                          const std::string& weights) {
  RunConfig c;
  c.scenario = scenario;
  c.gait = gait;
  c.weights = weights;
  return c;
}

std::string optional_number(const std::optional<double>& v) {
  return v ? fmt::format("{:.3f}", *v) : std::string();
}

}  // namespace

RunConfig scenario_config(sim::TerrainKind scenario, const std::string& gait, AblationKind ablation,
                          const std::string& weights, const ReproduceSettings& settings) {
  RunConfig c = adaptive_config(scenario, gait, weights);
  apply_ablation(ablation, c);
  if (settings.run_steps_cap > 0) c.steps = settings.run_steps_cap;
  return c;
}

std::vector<RunRow> run_rows(const std::vector<RunConfig>& configs,
                             const std::vector<std::string>& ablation_names, int threads,
                             bool progress) {
  std::vector<RunRow> rows(configs.size());
  std::atomic<std::size_t> done{0};
  const std::size_t every = std::max<std::size_t>(1, configs.size() / 10);
  parallel_for(configs.size(), threads, [&](std::size_t i) {
    const RunConfig& c = configs[i];
    c.validate("reproduce");
    const RunResult r = run_scenario(c, fast_options());
    RunRow& row = rows[i];
    row.scenario = std::string(sim::terrain_name(c.scenario));
    row.gait = std::string(cpg::gait_name(c.resolved_gait()));
    row.ablation = ablation_names[i];
    row.seed = c.seed;
    row.status = r.status;
    row.success = r.status == "ok" && r.success.value_or(false);
    row.time_s = row.success ? r.success_time_s : std::nullopt;
    row.distance_m = r.metrics.distance_m;
    row.flipped = r.flipped;
    const std::size_t d = ++done;
    if (d % every == 0 || d == configs.size())
      progress_line(progress, fmt::format("  {}/{} runs", d, configs.size()));
  });
  return rows;
}

std::string run_rows_csv(const std::vector<RunRow>& rows) {
  std::string csv =
      "scenario,gait,ablation,seed,status,success,time_to_success_s,distance_m,"
      "flipped\n";
  for (const auto& r : rows)
    csv += fmt::format("{},{},{},{},{},{},{},{:.3f},{}\n", r.scenario, r.gait, r.ablation, r.seed,
                       r.status, r.success ? 1 : 0, optional_number(r.time_s), r.distance_m,
                       r.flipped ? 1 : 0);
  return csv;
}

std::string fig5_csv(const std::string& weights, const ReproduceSettings& settings, int threads,
                     std::vector<double>* sim_input, std::vector<double>* sim_target) {
  const auto& gaits = control::kTrainedGaits;
  std::vector<std::string> parts(gaits.size());
  std::vector<std::map<std::string, std::vector<double>>> cols(gaits.size());
  parallel_for(gaits.size(), threads, [&](std::size_t g) {
    RunConfig c =
        adaptive_config(sim::TerrainKind::Flat, std::string(cpg::gait_name(gaits[g])), weights);
    const bool is_fig3_gait = gaits[g] == cpg::Gait::Tetrapod;  // the real data's gait
    c.steps =
        is_fig3_gait ? std::max(settings.fig5_steps, settings.fig3_sim_steps) : settings.fig5_steps;
    RunOptions o;
    const RunResult r = run_scenario(c, o);
    cols[g] = csv_columns(r.series_csv, {"step", "time_s", "input.R1", "foot.R1", "pred.R1"});
  });
  std::string csv = "gait,step,time_s,input,target,prediction\n";
  for (std::size_t g = 0; g < gaits.size(); ++g) {
    auto& m = cols[g];
    const std::size_t n = m["step"].size();
    const std::size_t end = std::min<std::size_t>(n, static_cast<std::size_t>(settings.fig5_steps));
    const std::size_t begin = end > static_cast<std::size_t>(settings.fig5_window)
                                  ? end - static_cast<std::size_t>(settings.fig5_window)
                                  : 0;
    for (std::size_t i = begin; i < end; ++i)
      csv +=
          fmt::format("{},{},{:.4f},{:.5f},{:.5f},{:.5f}\n", cpg::gait_name(gaits[g]), m["step"][i],
                      m["time_s"][i], m["input.R1"][i], m["foot.R1"][i], m["pred.R1"][i]);
    if (gaits[g] == cpg::Gait::Tetrapod) {
      if (sim_input) *sim_input = m["input.R1"];
      if (sim_target) *sim_target = m["foot.R1"];
    }
  }
  return csv;
}

std::string fig6_csv(const std::string& weights, const ReproduceSettings& settings, bool* crossed) {
  RunConfig c = adaptive_config(sim::TerrainKind::Gap, "", weights);
  if (settings.run_steps_cap > 0) c.steps = settings.run_steps_cap;
  RunOptions o;
  o.stop_on_flip = true;
  const RunResult r = run_scenario(c, o);
  if (crossed) *crossed = r.success.value_or(false);
  const std::vector<std::string> names = {
      "time_s",   "error_filtered.R1", "A.R1",         "A_prev.R1",    "bj.command_deg",
      "angle.BJ", "angle.R1.TC",       "angle.R1.CTr", "angle.R1.FTi", "x_m"};
  auto m = csv_columns(r.series_csv, names);
  std::string csv =
      "time_s,error,A,A_prev,bj_command_deg,bj_angle_deg,tc_deg,ctr_deg,fti_deg,x_m\n";
  for (std::size_t i = 0; i < m["time_s"].size(); ++i)
    csv += fmt::format("{:.4f},{:.5f},{:.5f},{:.5f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.4f}\n",
                       m["time_s"][i], m["error_filtered.R1"][i], m["A.R1"][i], m["A_prev.R1"][i],
                       m["bj.command_deg"][i], rad_to_deg(m["angle.BJ"][i]),
                       rad_to_deg(m["angle.R1.TC"][i]), rad_to_deg(m["angle.R1.CTr"][i]),
                       rad_to_deg(m["angle.R1.FTi"][i]), m["x_m"][i]);
  return csv;
}

std::string fig7_snapshots(sim::TerrainKind scenario, const std::string& weights,
                           const ReproduceSettings& settings, const std::filesystem::path& dir) {
  RunConfig c = adaptive_config(scenario, "", weights);
  if (settings.run_steps_cap > 0) c.steps = settings.run_steps_cap;
  const RunResult first = run_scenario(c, fast_options());
  const long end = std::max(1L, first.steps_done);
  const std::string name(sim::terrain_name(scenario));
  std::vector<SnapshotRequest> snaps;
  std::string csv = "scenario,step,time_s,file,success\n";
  for (int k = 1; k <= kSnapshotCount; ++k) {
    const long step = end * k / kSnapshotCount;
    const std::string file = fmt::format("fig7_{}_{}.png", name, k);
    snaps.push_back({step, dir / file});
    csv +=
        fmt::format("{},{},{:.3f},{},{}\n", name, step, static_cast<double>(step) * kControlStepS,
                    file, first.success.value_or(false) ? 1 : 0);
  }
  c.steps = end;
  Recorder rec(RecorderParams{}, std::nullopt, snaps);
  RunOptions o = fast_options();
  o.stop_on_success = false;
  o.observer = &rec;
  (void)run_scenario(c, o);
  return csv;
}

std::vector<LimitRow> limit_rows(const std::string& weights, const ReproduceSettings& settings,
                                 int threads, bool progress) {
  std::vector<AblationKind> kinds = {AblationKind::Full, AblationKind::PureCpg};
  if (settings.limits_all_ablations) {
    kinds.push_back(AblationKind::NoReflexes);
    kinds.push_back(AblationKind::NoBackbone);
    kinds.push_back(AblationKind::Template);
  }
  std::vector<LimitRow> rows;
  for (const auto s : {sim::TerrainKind::Gap, sim::TerrainKind::Obstacle})
    for (const auto k : kinds)
      rows.push_back({std::string(sim::terrain_name(s)),
                      std::string(ablation_kind_name(k)),
                      {},
                      s == sim::TerrainKind::Gap ? kBodyLengthM : kLegLengthM});
  parallel_for(rows.size(), threads, [&](std::size_t i) {
    LimitRow& row = rows[i];
    const auto scenario = sim::parse_terrain(row.scenario);
    RunConfig c =
        scenario_config(scenario, "", parse_ablation(row.ablation, "ablation"), weights, settings);
    LimitSearchParams p = LimitsConfig::defaults_for(scenario);
    p.resolution = settings.limit_resolution;
    row.search =
        search_limit(p, [&](double size) { return probe_size(c, size, settings.limit_seeds, 1); });
    progress_line(progress, fmt::format("limits {} {}: {} m", row.scenario, row.ablation,
                                        row.search.limit_m ? number(*row.search.limit_m, 3)
                                                           : std::string("none")));
  });
  return rows;
}

std::string limit_rows_csv(const std::vector<LimitRow>& rows) {
  std::string csv = "scenario,ablation,limit_m,reference_length_m,ratio,non_monotonic,probes\n";
  for (const auto& r : rows) {
    const auto& l = r.search.limit_m;
    csv += fmt::format("{},{},{},{},{},{},{}\n", r.scenario, r.ablation, l ? number(*l, 3) : "",
                       r.reference_length_m, l ? number(*l / r.reference_length_m, 3) : "",
                       r.search.non_monotonic ? 1 : 0, r.search.probes.size());
  }
  return csv;
}

}  // namespace neurohex::experiment::repro
