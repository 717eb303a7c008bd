#pragma once
/// @file env_state.hpp
/// A saved neurohex.Env: the world (sim/world_state.hpp), the episode's bookkeeping (metrics,
/// judge, last frame and action, start pose, seed) and a copy of the built-in controller.
/// Restoring it makes the next steps bit-identical to those after the save.
///
/// env_state_to_bytes/from_bytes serialise it for pickle, without the controller (a
/// controller's episode state has no serial form): an Env with a controller is refused there.
#include <memory>
#include <string>
#include <utility>

#include "env.hpp"
#include "neurohex/sim/world_state.hpp"

namespace neurohex::python {

/// Version of the Env state byte format (bump on any change).
inline constexpr std::uint32_t kEnvStateVersion = 1;

struct EnvState {
  EnvState(sim::WorldState w, sim::SuccessJudge j) : world(std::move(w)), judge(std::move(j)) {}

  sim::WorldState world;
  sim::SuccessJudge judge;
  SensorFrame frame;
  MotorCommand last_action;
  EpisodeMetrics metrics;
  sim::BodyPose start_pose;
  double last_x_m = 0.0;
  std::uint64_t episode_seed = 0;
  bool started = false;
  bool done = false;
  std::shared_ptr<PyController> controller;  ///< a copy; null when the Env has none
};

std::string env_state_to_bytes(const Env& env, const EnvState& state);
EnvState env_state_from_bytes(const Env& env, const std::string& bytes);

}  // namespace neurohex::python
