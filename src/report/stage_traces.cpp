// The single-run stages of `neurohex reproduce`: Fig. 5 (flat runs), Fig. 6 (the gap run) and
// Fig. 7 (snapshots).
#include <fmt/format.h>

#include <algorithm>

#include "neurohex/control/controller.hpp"
#include "neurohex/experiment/parallel.hpp"
#include "neurohex/experiment/recorder.hpp"
#include "neurohex/experiment/runner.hpp"
#include "neurohex/render/renderer.hpp"
#include "neurohex/report/series_access.hpp"
#include "neurohex/report/stages.hpp"
#include "neurohex/sim/robot_params.hpp"

namespace neurohex::report {

namespace {

constexpr int kSnapshotCount = 4;  // moments of each Fig. 7 run: ¼, ½, ¾ of the way and success

experiment::RunConfig adaptive_config(sim::TerrainKind scenario, std::optional<cpg::Gait> gait,
                                      const std::string& weights) {
  experiment::RunConfig c;
  c.scenario = scenario;
  c.gait = gait ? std::string(cpg::gait_name(*gait)) : std::string();
  c.weights = weights;
  return c;
}

/// The steps [begin, end) of the last `window` of the first `steps`.
std::pair<std::size_t, std::size_t> window_of(std::size_t n, long steps, long window) {
  const std::size_t end = std::min<std::size_t>(n, static_cast<std::size_t>(steps));
  const auto w = static_cast<std::size_t>(window);
  return {end > w ? end - w : 0, end};
}

template <class T>
std::vector<T> slice(const std::vector<double>& v, std::pair<std::size_t, std::size_t> range) {
  std::vector<T> out;
  for (std::size_t i = range.first; i < range.second; ++i) out.push_back(static_cast<T>(v[i]));
  return out;
}

std::vector<double> degrees(std::vector<double> rad) {
  for (double& v : rad) v = sim::rad_to_deg(v);
  return rad;
}

}  // namespace

std::vector<Fig5Trace> fig5_traces(const std::string& weights, const StageContext& ctx,
                                   std::vector<double>& sim_input,
                                   std::vector<double>& sim_target) {
  const auto& gaits = control::kTrainedGaits;
  const auto& s = ctx.settings;
  std::vector<Fig5Trace> traces(gaits.size());
  experiment::parallel_for(gaits.size(), ctx.threads, [&](std::size_t g) {
    experiment::RunConfig c = adaptive_config(sim::TerrainKind::Flat, gaits[g], weights);
    const bool is_fig3_gait = gaits[g] == cpg::Gait::Tetrapod;  // the real data's gait
    c.steps = is_fig3_gait ? std::max(s.fig5_steps, s.fig3_sim_steps) : s.fig5_steps;
    const experiment::RunResult r = experiment::run_scenario(c, experiment::RunOptions{});
    const auto cols = series_columns(r, {"step", "time_s", "input.R1", "foot.R1", "pred.R1"});
    const auto range = window_of(cols[0].size(), s.fig5_steps, s.fig5_window);
    Fig5Trace& t = traces[g];
    t.gait = gaits[g];
    t.step = slice<long>(cols[0], range);
    t.time_s = slice<double>(cols[1], range);
    t.input = slice<double>(cols[2], range);
    t.target = slice<double>(cols[3], range);
    t.prediction = slice<double>(cols[4], range);
    if (is_fig3_gait) {
      sim_input = cols[2];
      sim_target = cols[3];
    }
  });
  return traces;
}

Fig6Trace fig6_trace(const std::string& weights, const ReproduceSettings& settings) {
  experiment::RunConfig c = adaptive_config(sim::TerrainKind::Gap, std::nullopt, weights);
  if (settings.run_steps_cap > 0) c.steps = settings.run_steps_cap;
  experiment::RunOptions o;
  o.stop_on_flip = true;
  const experiment::RunResult r = experiment::run_scenario(c, o);
  auto m = series_columns(r, {"time_s", "error_filtered.R1", "A.R1", "A_prev.R1", "bj.command_deg",
                              "angle.BJ", "angle.R1.TC", "angle.R1.CTr", "angle.R1.FTi", "x_m"});
  Fig6Trace t;
  t.crossed = r.success.value_or(false);
  t.time_s = std::move(m[0]);
  t.error = std::move(m[1]);
  t.a = std::move(m[2]);
  t.a_prev = std::move(m[3]);
  t.bj_command_deg = std::move(m[4]);
  t.bj_angle_deg = degrees(std::move(m[5]));
  t.tc_deg = degrees(std::move(m[6]));
  t.ctr_deg = degrees(std::move(m[7]));
  t.fti_deg = degrees(std::move(m[8]));
  t.x_m = std::move(m[9]);
  return t;
}

Fig7Run fig7_snapshots(sim::TerrainKind scenario, const std::string& weights,
                       const StageContext& ctx) {
  experiment::RunConfig c = adaptive_config(scenario, std::nullopt, weights);
  if (ctx.settings.run_steps_cap > 0) c.steps = ctx.settings.run_steps_cap;
  experiment::RunOptions o;
  o.record_series = false;
  o.stop_on_flip = true;
  o.stop_on_success = true;
  const experiment::RunResult first = experiment::run_scenario(c, o);
  const long end = std::max(1L, first.steps_done);
  Fig7Run run;
  run.scenario = scenario;
  run.success = first.success.value_or(false);
  std::vector<experiment::SnapshotRequest> snaps;
  for (int k = 1; k <= kSnapshotCount; ++k) {
    run.steps.push_back(end * k / kSnapshotCount);
    run.files.push_back(fmt::format("fig7_{}_{}.png", sim::terrain_name(scenario), k));
    snaps.push_back({run.steps.back(), ctx.out / run.files.back()});
  }
  c.steps = end;
  o.stop_on_success = false;
  try {
    experiment::Recorder rec(experiment::RecorderParams{}, std::nullopt, snaps);
    o.observer = &rec;
    (void)experiment::run_scenario(c, o);
  } catch (const render::RenderError& e) {
    run.error = e.what();
  }
  return run;
}

}  // namespace neurohex::report
