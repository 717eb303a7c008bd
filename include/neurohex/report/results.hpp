#pragma once
/// @file results.hpp
/// Everything the paper report measures, typed: produced by the stages (stages.hpp), judged by
/// the claims (claims.hpp), and written as CSV, PNG and Markdown only at the end (figures.hpp,
/// markdown.hpp).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "neurohex/cpg/gait.hpp"
#include "neurohex/experiment/adapt.hpp"
#include "neurohex/experiment/course.hpp"
#include "neurohex/experiment/limits.hpp"
#include "neurohex/experiment/weight_log.hpp"
#include "neurohex/robot.hpp"
#include "neurohex/sim/terrain.hpp"

namespace neurohex::report {

using experiment::AblationKind;

/// The forward models' scores after training (learning off, flat ground).
struct TrainSummary {
  /// NRMSE per trained gait (wave, tetrapod, caterpillar) and leg (R1 … L3); NaN = not finite.
  /// Empty when the weights came without a training log.
  std::vector<std::array<double, kLegCount>> nrmse;
  /// R1's readout during training (Fig. 4); nullopt when the weights came without one.
  std::optional<experiment::WeightLog> weight_log;
};

// ---- Fig. 3: forward-model error vs spectral radius and reservoir size ----

enum class Fig3Sweep { SpectralRadius, Size };
/// "spectral_radius" or "size".
const char* fig3_sweep_name(Fig3Sweep sweep);

/// One trial of one point.
struct Fig3Point {
  Fig3Sweep sweep = Fig3Sweep::SpectralRadius;
  double value = 0.0;
  bool ip = false;  ///< the figure's IP (FigureSettings::ip), else IP off
  int trial = 0;    ///< the network seed is trial + 1
  double nrmse = 0.0;
  double mse = 0.0;
};

/// Median NRMSE of one point (NaN when absent).
double fig3_median(const std::vector<Fig3Point>& points, Fig3Sweep sweep, double value, bool ip);

// ---- Fig. 5 and 6: time series of single runs ----

/// The last window of a flat run of one gait: R1's input, target and prediction.
struct Fig5Trace {
  cpg::Gait gait = cpg::Gait::Wave;
  std::vector<long> step;
  std::vector<double> time_s, input, target, prediction;
};

/// The adaptive gap run (seed 1): R1's error and its integrals, the backbone, R1's joints.
struct Fig6Trace {
  bool crossed = false;
  std::vector<double> time_s, error, a, a_prev, bj_command_deg, bj_angle_deg, tc_deg, ctr_deg,
      fti_deg, x_m;
};

/// Fig. 7: the snapshots of one adaptive run.
struct Fig7Run {
  sim::TerrainKind scenario = sim::TerrainKind::Obstacle;
  bool success = false;
  std::vector<long> steps;           ///< the control step of each snapshot
  std::vector<std::string> files;    ///< PNG file names (in the report folder)
  std::optional<std::string> error;  ///< rendering failed (no snapshots)
};

// ---- tables ----

/// One scenario run of a table.
struct RunRow {
  sim::TerrainKind scenario = sim::TerrainKind::Flat;
  cpg::Gait gait = cpg::Gait::Wave;
  AblationKind ablation = AblationKind::Full;
  long long seed = 1;
  std::string status;  ///< the run's status ("ok", "unstable")
  bool success = false;
  std::optional<double> time_s;  ///< time to success
  double distance_m = 0.0;
  bool flipped = false;
};

/// One limit of the limits table.
struct LimitRow {
  sim::TerrainKind scenario = sim::TerrainKind::Gap;
  AblationKind ablation = AblationKind::Full;
  experiment::LimitSearch search;
  double reference_length_m = 0.0;
};

/// One `neurohex adapt` comparison of the report (stage_adapt.cpp).
struct AdaptRun {
  experiment::AdaptRequest request;
  experiment::AdaptResult result;
};

struct Results {
  std::string weights;  ///< the forward models used
  TrainSummary train;   ///< the training of those models (the robot's RLS defaults)
  /// Fig. 4: the sequential training with the report's converging RLS (FigureSettings::fig4_rls);
  /// its models are scored but not used by the scenario runs.
  TrainSummary fig4;
  std::vector<Fig3Point> fig3_real, fig3_sim;  ///< empty = not run
  std::vector<Fig5Trace> fig5;
  Fig6Trace fig6;
  std::vector<Fig7Run> fig7;
  std::vector<RunRow> table;   ///< ablation table
  std::vector<RunRow> matrix;  ///< gait × scenario, full system
  std::vector<LimitRow> limits;
  /// `--gait auto` against the fixed gaits and the oracle on ReproduceSettings::course_preset;
  /// empty = not run.
  std::vector<experiment::CourseVariantResult> course;
  /// The halved front-foot sensor on flat ground, all six variants, with the changed leg's
  /// trace (the adaptation figure); nullopt = not run.
  std::optional<AdaptRun> adapt;
  /// The weak front-foot sensor on the course: gated, frozen, template; nullopt = not run.
  std::optional<AdaptRun> earn;
  std::vector<std::string> notes;  ///< what was skipped (also in the report)
};

}  // namespace neurohex::report
