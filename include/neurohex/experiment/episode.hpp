#pragma once
/// @file episode.hpp
/// One episode of the robot: the World, the Agent that drives it, and what is measured on the
/// way (walking metrics, the scenario's success judge, the agreement of commanded stance with
/// felt contact). The scenario runner, training and the Python Env all walk through it, so a
/// step means the same everywhere.
///
/// @code
///   experiment::Episode episode(world_params, &agent, /*contact_threshold=*/0.5);
///   episode.reset(seed);                      // World::reset, then Agent::reset
///   for (long t = 1; t <= steps; ++t) {
///     const auto& s = episode.step();         // the agent acts on the current frame
///     if (episode.judge().success().value_or(false)) break;
///   }
///   episode.metrics().distance_m;
/// @endcode
///
/// Per step: command = agent.step(frame) (or the caller's action); frame = world.step(command);
/// then the metrics, the success judge and, when the agent reports stance flags, the contact
/// agreement see the new state. An unstable simulation throws sim::SimulationError out of
/// reset() or step(); the caller decides what it means.
#include <cstdint>
#include <optional>

#include "neurohex/experiment/agent.hpp"
#include "neurohex/experiment/contact_agreement.hpp"
#include "neurohex/experiment/metrics.hpp"
#include "neurohex/sim/success.hpp"
#include "neurohex/sim/world.hpp"
#include "neurohex/sim/world_state.hpp"

namespace neurohex::experiment {

/// What one step did.
struct EpisodeStep {
  MotorCommand command;  ///< the targets applied
  AgentReport report;    ///< the agent's report (has_stance false when the caller acted)
  sim::BodyPose pose;    ///< the rear segment after the step
  double reward = 0.0;   ///< forward progress of the rear segment's CoM along x in the step (m)
};

/// Everything of an Episode that changes while it runs, but the agent's own state (its owner
/// saves that): restoring it makes the next steps bit-identical to those after the save.
struct EpisodeState {
  sim::WorldState world;
  sim::SuccessJudge judge;
  ContactAgreementMeter agreement;
  std::optional<MetricsMeter> meter;  ///< empty before the first reset()
  SensorFrame frame;
  EpisodeStep last;
  long steps = 0;
};

class Episode {
 public:
  /// `world.terrain.kind` is the scenario. `agent` may be null (then every step needs an
  /// action); it must outlive the episode. `reserve_steps` sizes the agreement buffers.
  Episode(const sim::WorldParams& world, Agent* agent, double contact_threshold,
          long reserve_steps = 0);

  /// Starts from `seed`: terrain noise and start pose (World::reset), then the agent.
  const SensorFrame& reset(std::uint64_t seed);
  /// One control step toward `action`, or toward what the agent commands for the current frame
  /// when `action` is null. Call reset() first.
  const EpisodeStep& step(const MotorCommand* action = nullptr);

  const SensorFrame& frame() const { return frame_; }
  const EpisodeStep& last_step() const { return last_; }
  const WalkMetrics& metrics() const { return meter_->metrics(); }
  const sim::SuccessJudge& judge() const { return judge_; }
  /// Agreement of the recorded steps after `skip` warm-up steps, lags 0…max_lag.
  ContactAgreement agreement(int max_lag, long skip = 0) const;
  /// Control steps since reset.
  long steps() const { return steps_; }
  /// Simulated time since reset as the frames tell it (s).
  double time_s() const { return frame_.time_s; }
  bool started() const { return meter_.has_value(); }
  /// Wall time spent inside World::step since construction (s).
  double world_step_seconds() const { return world_step_s_; }

  /// Save and restore (the agent excluded). restore_state throws InputError for a state of
  /// another scene (World::restore_state).
  EpisodeState save_state() const;
  void restore_state(const EpisodeState& state);

  sim::World& world() { return world_; }
  const sim::World& world() const { return world_; }
  Agent* agent() const { return agent_; }

 private:
  sim::World world_;
  Agent* agent_;
  double contact_threshold_;
  long reserve_steps_;
  sim::SuccessJudge judge_;
  ContactAgreementMeter agreement_;
  std::optional<MetricsMeter> meter_;
  SensorFrame frame_;
  EpisodeStep last_;
  long steps_ = 0;
  double world_step_s_ = 0.0;
};

}  // namespace neurohex::experiment
