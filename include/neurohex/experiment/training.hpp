#pragma once
/// @file training.hpp
/// The training protocol of model.md §3.4: the robot walks flat ground with wave, tetrapod and
/// caterpillar in turn (steps_per_gait each), then tripod (control::kTrainedGaits: flat
/// ground's default gait, trained too so that the adaptive controller runs there), its six
/// forward models learning online from the pure CPG's efference copies and the felt foot
/// contacts; then it walks each gait again with learning off and every leg's NRMSE of
/// prediction against the foot signal is measured.
///
/// Protocols:
/// - **gated** (default): only the active gait's output is trained and read; one set of
///   networks serves all gaits without reloading.
/// - **paper**: the active output is trained toward the foot signal, the others toward 0, and
///   the prediction is their sum; at the end of each gait the readout is stored and later
///   recalled for that gait. The stored readouts are folded into an equivalent gated readout
///   (row g = Σ_j W_out^(g)[j]), so the saved file predicts exactly what the recalled snapshot
///   would. The evaluation also reports the final, un-recalled paper readout, which shows how
///   later gaits push earlier outputs toward zero.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "neurohex/control/controller.hpp"
#include "neurohex/experiment/weight_log.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::experiment {

enum class TrainProtocol { Gated, Paper };
std::span<const std::pair<TrainProtocol, std::string_view>> enum_names(TrainProtocol);

struct TrainConfig {
  TrainProtocol protocol = TrainProtocol::Gated;
  long steps_per_gait = 2500;  ///< model.md §3.4
  long eval_steps = 500;
  /// After a gait change, walk this long without learning or scoring: the foot-load pattern
  /// settles only ~300–500 steps after a change (measured; the heading keeper re-steers).
  long transition_steps = 500;
  /// Start every learning and measuring block from rest (a fresh start pose, CPG and heading
  /// keeper; the weights are kept), as a run starts, instead of walking on from the last gait.
  /// [choose] A run starts from rest, and the chiral gaits' steering state depends on the gait
  /// walked before: caterpillar's worst leg 0.26 walking on against 0.23 from rest (seed 1).
  bool restart_each_gait = true;
  long weight_log_every = 10;  ///< Fig. 4 sampling of R1's readout weights (steps)
  long long seed = 1;
  sim::WorldParams world;  ///< flat ground
  control::ControllerParams controller;

  void validate(std::string_view where) const;
};

/// What training produced.
struct TrainResult {
  std::unique_ptr<control::Controller> controller;  ///< trained, learning off
  /// NRMSE per gait (rows: control::kTrainedGaits, wave … tripod) and leg (R1 … L3).
  std::vector<std::array<double, kLegCount>> nrmse;
  /// Paper protocol only: the same with the final (un-recalled) summed readout.
  std::vector<std::array<double, kLegCount>> nrmse_unrecalled;
  WeightLog weight_log;  ///< R1's readout during learning (Fig. 4; `<path>.weights.csv`)
  nlohmann::json log;    ///< the training log (config, NRMSE, timing)
  double wall_time_s = 0.0;
};

/// Runs the protocol. Throws InputError for a bad config, NumericalError on an instability.
TrainResult train_forward_models(const TrainConfig& config, bool progress);

/// Writes the weights to `path` and the log next to it (`<path>.log.json`,
/// `<path>.weights.csv`), each atomically. Crash-safe as a set: an old `path` is removed first
/// and the new one written last, so `path` exists only when the three files are complete and
/// belong together; a process killed in between leaves no weights file.
void write_training_outputs(const std::filesystem::path& path, const TrainConfig& config,
                            const TrainResult& result);

}  // namespace neurohex::experiment
