#pragma once
/// @file stages.hpp
/// The stages of `neurohex reproduce`, each filling its part of the typed Results. Every stage
/// is deterministic for its seeds; independent runs go to `threads` threads (one World each).
#include <filesystem>
#include <string>
#include <vector>

#include "neurohex/experiment/run_config.hpp"
#include "neurohex/report/results.hpp"
#include "neurohex/report/settings.hpp"

namespace neurohex::report {

/// Where a stage writes and how it runs.
struct StageContext {
  const ReproduceSettings& settings;
  int threads = 2;
  bool progress = true;
  std::filesystem::path out;  ///< the report folder (Fig. 7's snapshots and trained weights)
};

/// Trains the forward models into out/weights.json (in memory: the scores and R1's weight
/// trajectory) and returns the weights path.
std::string train_weights(const StageContext& ctx, TrainSummary& train);
/// Fig. 4: the same training protocol with the report's RLS (FigureSettings::fig4_rls), in
/// memory only: R1's weight trajectory and the scores of its models.
TrainSummary fig4_training(const StageContext& ctx);
/// The scores and weight trajectory saved next to `weights` by an earlier training (the
/// `.log.json` and `.weights.csv` files); parts that are absent stay empty. InputError for a
/// file that does not parse.
TrainSummary read_training_files(const std::string& weights);

/// The network of one Fig. 3 point: the sweep's base reservoir (FigureSettings::radius_sweep or
/// size_sweep) at the point's radius or size, with the figure's IP adapting alone on
/// `ip_warmup_share` of the `train_steps`, or IP off.
reservoir::EsnParams fig3_point_params(const Fig3Point& point, const FigureSettings& figures,
                                       std::size_t train_steps);
/// Fig. 3: both sweeps on (input, target), trained on the first 80 % and scored on the rest.
std::vector<Fig3Point> fig3_sweeps(const std::vector<double>& input,
                                   const std::vector<double>& target,
                                   const ReproduceSettings& settings, int threads);
/// Fig. 3 on a recording folder (InputData_4000.txt, TargetData_4000.txt); empty when absent.
std::vector<Fig3Point> fig3_recording(const std::filesystem::path& folder, const StageContext& ctx);

/// Fig. 5: a flat run of each trained gait (learning off). The tetrapod run is longer: its R1
/// input and target (all steps) go to `sim_input`, `sim_target` for Fig. 3 on the simulation.
std::vector<Fig5Trace> fig5_traces(const std::string& weights, const StageContext& ctx,
                                   std::vector<double>& sim_input, std::vector<double>& sim_target);
/// Fig. 6: one adaptive gap run (seed 1).
Fig6Trace fig6_trace(const std::string& weights, const ReproduceSettings& settings);
/// Fig. 7: snapshots (PNG) of an adaptive run of `scenario` at four moments up to success, into
/// `ctx.out`; a rendering failure is recorded in the result.
Fig7Run fig7_snapshots(sim::TerrainKind scenario, const std::string& weights,
                       const StageContext& ctx);

/// The config of a scenario run with the default terrain, the given gait (nullopt = the
/// scenario's) and ablation, learning off.
experiment::RunConfig scenario_config(sim::TerrainKind scenario, std::optional<cpg::Gait> gait,
                                      AblationKind ablation, const std::string& weights,
                                      const ReproduceSettings& settings);
/// The ablation table: every table scenario × ablation × seed.
std::vector<RunRow> ablation_rows(const std::string& weights, const StageContext& ctx);
/// The gait × scenario matrix of the full system.
std::vector<RunRow> matrix_rows(const std::string& weights, const StageContext& ctx);
/// The course comparison (auto, oracle, each fixed gait) on the settings' course and seeds.
std::vector<experiment::CourseVariantResult> course_results(const std::string& weights,
                                                            const StageContext& ctx);
/// The adaptation claim's comparison: settings.adapt_change on flat ground (tetrapod,
/// settings.adapt_steps), every `neurohex adapt` variant, the changed leg traced.
AdaptRun adapt_comparison(const std::string& weights, const StageContext& ctx);
/// The reservoir-earns-its-place comparison: settings.earn_change on the course_preset course,
/// --gait auto, gated against frozen and template.
AdaptRun earn_comparison(const std::string& weights, const StageContext& ctx);
/// The limits of gap and obstacle for the full system and the settings' ablations.
std::vector<LimitRow> limit_rows(const std::string& weights, const StageContext& ctx);

}  // namespace neurohex::report
