#pragma once
/// @file runner.hpp
/// The scenario runner: World + Agent in the 27 Hz loop, metrics, success, logs, outputs.
///
/// @code
///   experiment::RunConfig config;               // or load_run_config(path, config)
///   config.scenario = sim::TerrainKind::Gap;
///   config.validate("run");                     // InputError before anything starts
///   experiment::RunResult r = experiment::run_scenario(config);
///   experiment::write_run_outputs("runs/gap", config, r);  // config.yaml, series.csv,
///   summary.json
/// @endcode
///
/// Loop, per control step t: command = agent.step(frame); frame = world.step(command); then
/// metrics, success judge, contact agreement, CSV row and observers see the new state.
/// An unstable simulation (sim::SimulationError) ends the run early with status "unstable" and
/// the error message in the summary; nothing after it is recorded.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "neurohex/experiment/agent.hpp"
#include "neurohex/experiment/contact_agreement.hpp"
#include "neurohex/experiment/metrics.hpp"
#include "neurohex/experiment/run_config.hpp"
#include "neurohex/experiment/signals.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::experiment {

/// Sees the world after reset (step 0) and after every control step (1…N): video, snapshots.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(sim::World& world, long step) = 0;
  /// Called once when the run ends (also after an instability).
  virtual void finish() {}
  /// Adds what the observer wrote to the run summary (after finish()).
  virtual void add_summary(nlohmann::json& /*summary*/) const {}
};

/// Options of the loop that are not part of the experiment.
struct RunOptions {
  bool progress = false;             ///< progress bar on stderr (when it is a terminal)
  bool record_series = true;         ///< build the CSV text and the typed series
  StepObserver* observer = nullptr;  ///< optional
  int agreement_max_lag = 3;         ///< issue 4: best fixed lag ≤ 3 steps
  long agreement_skip_steps = 0;     ///< warm-up steps left out of the agreement
  bool stop_on_success = false;      ///< end the run when the success criterion is met
  bool stop_on_flip = false;         ///< end the run when the robot flips (it cannot succeed)
};

/// What a run produced.
struct RunResult {
  std::string status = "ok";  ///< "ok" or "unstable"
  std::string error;          ///< the instability message, if any
  long steps_done = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double cpu_time_s = 0.0;  ///< process CPU time of the loop (machine-load independent)
  WalkMetrics metrics;
  bool flipped = false;
  std::optional<bool> success;  ///< nullopt for flat
  std::optional<double> success_time_s;
  ContactAgreement agreement;
  sim::StartPose start;
  sim::TerrainLayout layout;
  double mass_kg = 0.0;
  std::string series_csv;  ///< series.csv (the columns of docs/signals.md)
  /// The same signals typed, unrounded: `series.column("pred.R1")` (empty without
  /// RunOptions::record_series).
  Series series;
  nlohmann::json summary;  ///< the summary.json content
};

/// Runs the scenario with `agent` (reset with the config's seed). Throws InputError for a bad
/// config; instabilities are reported in the result, not thrown.
RunResult run_scenario(const RunConfig& config, Agent& agent, const RunOptions& options = {});
/// Same with the agent the config asks for (make_agent).
RunResult run_scenario(const RunConfig& config, const RunOptions& options = {});
/// The agent of a config: the pure CPG (adaptation off, no weights), or the adaptive controller
/// with the forward models of `weights` (learning off) and the config's ablation. Throws
/// InputError for a missing or bad weights file or a gait without a trained output.
std::unique_ptr<Agent> make_agent(const RunConfig& config);

/// Writes config.yaml, series.csv and summary.json (each atomically) into `dir` (created).
/// summary.json is the set's commit mark: an old one is removed first and the new one written
/// last, so a folder holds a summary.json only when its three files are one complete run.
void write_run_outputs(const std::filesystem::path& dir, const RunConfig& config,
                       const RunResult& result);

/// Exit code of a run for the CLI: 1 if unstable or success == false, else 0.
int run_exit_code(const RunResult& result);

}  // namespace neurohex::experiment
