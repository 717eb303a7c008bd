#pragma once
/// @file env.hpp
/// A Gymnasium-style episode loop, in C++ (bind_env.cpp makes it neurohex.Env). It is an
/// experiment::Episode, the loop the CLI's runs and the training walk through, so its steps,
/// metrics and success judging are theirs.
///
///  - reset(seed) draws the terrain and the start from the seed (World::reset) and restarts the
///    built-in controller, if any (with gait "auto", in the selector's cruise gait);
///  - step(action) advances one control step (1/27 s) toward 19 joint targets, or, with no
///    action, toward what the built-in controller commands for the current observation;
///  - reward = forward progress of the rear segment's CoM along world x during the step (m);
///  - terminated = success (model.md §6, sim/success.hpp), a flip (up axis z < 0.5) or an
///    instability (sim::SimulationError, caught; its message is kept in metrics().failure);
///  - truncated = the scenario's time limit (TerrainLayout::time_limit_s) reached without
///    terminating.
/// step() after the episode ended, or before the first reset(), throws std::runtime_error.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "controller_py.hpp"
#include "neurohex/cpg/gait.hpp"
#include "neurohex/experiment/agent.hpp"
#include "neurohex/experiment/episode.hpp"
#include "neurohex/render/renderer.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::python {

/// The run summary so far (the metrics plus the model.md §6 verdict).
struct EpisodeMetrics {
  double distance_m = 0.0;                  ///< rear CoM x progress since reset
  double lateral_drift_m = 0.0;             ///< rear CoM y change since reset
  double heading_change_deg = 0.0;          ///< wrap(yaw − yaw at reset)
  double max_roll_deg = 0.0;                ///< largest |roll| of the rear segment
  double max_pitch_deg = 0.0;               ///< largest |pitch| of the rear segment
  double energy_j = 0.0;                    ///< World::energy_j
  std::optional<double> cost_of_transport;  ///< energy / (m·g·distance), distance > 0 only
  std::optional<bool> success;              ///< nullopt on flat (no criterion)
  std::optional<double> reached_at_s;
  bool flipped = false;
  bool unstable = false;
  std::string failure;  ///< what went wrong when unstable
  double time_s = 0.0;
  long steps = 0;
};

/// One step's outcome.
struct EnvStep {
  SensorFrame frame;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
};

/// How Env is built.
struct EnvConfig {
  sim::WorldParams world;
  cpg::Gait gait = cpg::Gait::Tripod;
  std::uint64_t seed = 0;
  /// The controller that acts when step() gets no action; null = Python always acts (or the
  /// pure CPG acts, see pure_cpg).
  std::shared_ptr<PyController> controller;
  /// The pure CPG of the CLI (experiment::CpgAgent: no forward models) acts; no controller.
  bool pure_cpg = false;
  /// gait="auto" (`neurohex run --gait auto`): the behaviour selector switches the controller's
  /// gait while it walks (experiment::AutoAgent); every episode starts in its cruise gait
  /// (`gait` holds it). Needs an adaptive controller.
  bool auto_gait = false;
  int render_width = 320;
  int render_height = 240;
  render::CameraParams camera;
};

struct EnvState;

class Env {
 public:
  /// Threshold of the contact agreement the episode records (the CLI's, RunConfig).
  static const double kContactThreshold;

  explicit Env(EnvConfig config);

  /// Starts an episode from `seed`, or from the previous episode's seed + 1 (the first
  /// episode: the constructor's seed).
  const SensorFrame& reset(std::optional<std::uint64_t> seed);
  /// One control step toward `action`; nullptr = the built-in controller acts (throws
  /// InputError when there is none). Throws InputError for a non-finite target.
  EnvStep step(const MotorCommand* action);
  /// The current scene as an RGB image (the Renderer is created on the first call).
  const render::RgbImage& render();

  const EpisodeMetrics& metrics() const { return metrics_; }
  const SensorFrame& frame() const { return episode_.frame(); }
  const MotorCommand& last_action() const { return last_action_; }
  const sim::World& world() const { return episode_.world(); }
  sim::World& world() { return episode_.world(); }
  const EnvConfig& config() const { return config_; }
  std::uint64_t episode_seed() const { return episode_seed_; }
  bool done() const { return done_; }
  /// Wall time spent inside World::step since construction (s): what the overhead
  /// measurement subtracts from the time of a whole Env.step (docs/python.md).
  double world_step_seconds() const { return episode_.world_step_seconds(); }
  /// Save and restore (env_state.hpp, env_state.cpp).
  EnvState save_state() const;
  void restore_state(const EnvState& state);

 private:
  void observe();

  EnvConfig config_;
  std::unique_ptr<experiment::Agent> agent_;  ///< the built-in controller, if any
  experiment::Episode episode_;
  std::optional<render::Renderer> renderer_;
  bool renderer_stale_ = false;
  render::RgbImage image_;
  MotorCommand last_action_;
  EpisodeMetrics metrics_;
  std::uint64_t episode_seed_ = 0;
  bool started_ = false;
  bool done_ = false;
};

}  // namespace neurohex::python
