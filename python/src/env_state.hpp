#pragma once
/// @file env_state.hpp
/// A saved neurohex.Env: the episode (experiment::EpisodeState: the world, the success judge,
/// the meters, the last frame and step), the Env's own bookkeeping (metrics, last action,
/// seed) and the built-in controller's state (a copy of the controller).
/// Restoring it makes the next steps bit-identical to those after the save.
///
/// env_state_to_bytes/from_bytes serialise all of it for pickle (state_codec.hpp), the built-in
/// controller included; the bytes are read back into an Env built with the same arguments.
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "env.hpp"
#include "neurohex/experiment/adaptive_agent.hpp"
#include "neurohex/experiment/cpg_agent.hpp"
#include "neurohex/experiment/episode.hpp"

namespace neurohex::python {

/// Version of the Env state byte format (bump on any change). 4: the controller inside in the
/// format of its public checkpoint (state_codec.cpp, version 2).
inline constexpr std::uint32_t kEnvStateVersion = 4;

struct EnvState {
  explicit EnvState(experiment::EpisodeState e) : episode(std::move(e)) {}

  experiment::EpisodeState episode;  ///< world, judge, meters, frame, last step, step count
  MotorCommand last_action;
  EpisodeMetrics metrics;
  std::uint64_t episode_seed = 0;
  bool started = false;
  bool done = false;
  /// The built-in controller's state, when the Env has one: the pure CPG, or the adaptive
  /// agent's statistics with a copy of its controller (not the Env's own).
  std::optional<experiment::CpgAgent> cpg_agent;
  std::optional<experiment::AdaptiveAgent> adaptive_agent;
  bool has_agent() const { return cpg_agent.has_value() || adaptive_agent.has_value(); }
};

std::string env_state_to_bytes(const Env& env, const EnvState& state);
EnvState env_state_from_bytes(const Env& env, const std::string& bytes);

}  // namespace neurohex::python
