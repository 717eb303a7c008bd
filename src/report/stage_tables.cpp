// The table stages of `neurohex reproduce`: ablations, gait × scenario, limits.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>

#include "neurohex/experiment/parallel.hpp"
#include "neurohex/experiment/runner.hpp"
#include "neurohex/report/claims.hpp"
#include "neurohex/report/format.hpp"
#include "neurohex/report/stages.hpp"

namespace neurohex::report {

namespace {

constexpr std::size_t kProgressParts = 10;  // a progress line after every tenth of the runs

experiment::RunOptions fast_options() {
  experiment::RunOptions o;
  o.record_series = false;
  o.stop_on_success = true;
  o.stop_on_flip = true;
  return o;
}

/// Runs each config (stop on success or flip, no series) on the context's threads.
std::vector<RunRow> run_rows(const std::vector<experiment::RunConfig>& configs,
                             const std::vector<AblationKind>& ablations, const StageContext& ctx) {
  std::vector<RunRow> rows(configs.size());
  std::atomic<std::size_t> done{0};
  const std::size_t every = std::max<std::size_t>(1, configs.size() / kProgressParts);
  experiment::parallel_for(configs.size(), ctx.threads, [&](std::size_t i) {
    const experiment::RunConfig& c = configs[i];
    c.validate("reproduce");
    const experiment::RunResult r = experiment::run_scenario(c, fast_options());
    RunRow& row = rows[i];
    row.scenario = c.scenario;
    row.gait = c.resolved_gait();
    row.ablation = ablations[i];
    row.seed = c.seed;
    row.status = r.status;
    row.success = r.status == "ok" && r.success.value_or(false);
    row.time_s = row.success ? r.success_time_s : std::nullopt;
    row.distance_m = r.metrics.distance_m;
    row.flipped = r.flipped;
    const std::size_t d = ++done;
    if (d % every == 0 || d == configs.size())
      progress_line(ctx.progress, fmt::format("  {}/{} runs", d, configs.size()));
  });
  return rows;
}

}  // namespace

experiment::RunConfig scenario_config(sim::TerrainKind scenario, std::optional<cpg::Gait> gait,
                                      AblationKind ablation, const std::string& weights,
                                      const ReproduceSettings& settings) {
  experiment::RunConfig c;
  c.scenario = scenario;
  c.gait = gait ? std::string(cpg::gait_name(*gait)) : std::string();
  c.weights = weights;
  experiment::apply_ablation(ablation, c);
  if (settings.run_steps_cap > 0) c.steps = settings.run_steps_cap;
  return c;
}

std::vector<RunRow> ablation_rows(const std::string& weights, const StageContext& ctx) {
  std::vector<experiment::RunConfig> configs;
  std::vector<AblationKind> kinds;
  for (const auto s : kTableScenarios)
    for (const auto k : kTableAblations)
      for (int seed = 1; seed <= ctx.settings.table_seeds; ++seed) {
        configs.push_back(scenario_config(s, std::nullopt, k, weights, ctx.settings));
        configs.back().seed = seed;
        kinds.push_back(k);
      }
  progress_line(ctx.progress, fmt::format("ablation table: {} runs", configs.size()));
  return run_rows(configs, kinds, ctx);
}

std::vector<RunRow> matrix_rows(const std::string& weights, const StageContext& ctx) {
  std::vector<experiment::RunConfig> configs;
  for (const auto s : kTableScenarios)
    for (const auto g : control::kTrainedGaits)
      for (int seed = 1; seed <= ctx.settings.matrix_seeds; ++seed) {
        configs.push_back(scenario_config(s, g, AblationKind::Full, weights, ctx.settings));
        configs.back().seed = seed;
      }
  progress_line(ctx.progress, fmt::format("gait x scenario matrix: {} runs", configs.size()));
  return run_rows(configs, std::vector<AblationKind>(configs.size(), AblationKind::Full), ctx);
}

std::vector<LimitRow> limit_rows(const std::string& weights, const StageContext& ctx) {
  std::vector<AblationKind> kinds = {AblationKind::Full, AblationKind::PureCpg};
  if (ctx.settings.limits_all_ablations) {
    kinds.push_back(AblationKind::NoReflexes);
    kinds.push_back(AblationKind::NoBackbone);
    kinds.push_back(AblationKind::Template);
  }
  progress_line(ctx.progress, "limits (gap, obstacle)");
  std::vector<LimitRow> rows;
  for (const auto s : {sim::TerrainKind::Gap, sim::TerrainKind::Obstacle})
    for (const auto k : kinds)
      rows.push_back(
          {s,
           k,
           {},
           s == sim::TerrainKind::Gap ? experiment::kBodyLengthM : experiment::kLegLengthM});
  experiment::parallel_for(rows.size(), ctx.threads, [&](std::size_t i) {
    LimitRow& row = rows[i];
    const auto c = scenario_config(row.scenario, std::nullopt, row.ablation, weights, ctx.settings);
    experiment::LimitSearchParams p = experiment::LimitsConfig::defaults_for(row.scenario);
    p.resolution = ctx.settings.limit_resolution;
    row.search = experiment::search_limit(p, [&](double size) {
      return experiment::probe_size(c, size, ctx.settings.limit_seeds, 1);
    });
    progress_line(ctx.progress,
                  fmt::format("limits {} {}: {} m", sim::terrain_name(row.scenario),
                              experiment::ablation_kind_name(row.ablation),
                              row.search.limit_m ? number(*row.search.limit_m, 3) : "none"));
  });
  return rows;
}

}  // namespace neurohex::report
