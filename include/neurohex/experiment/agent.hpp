#pragma once
/// @file agent.hpp
/// The controller side of the loop, as the experiment runner sees it: one SensorFrame in, one
/// MotorCommand out, every control step. The pure CPG (cpg_agent.hpp) is the first agent; the
/// adaptive controller with forward models and reflexes plugs in behind the same interface.
#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "neurohex/robot.hpp"

namespace neurohex::experiment {
class SignalVisitor;
}

namespace neurohex::experiment {

/// What an agent reports about its own state after each step, for logs and metrics.
struct AgentReport {
  bool has_stance = false;               ///< true if `stance` is meaningful
  std::array<bool, kLegCount> stance{};  ///< commanded stance (true) / swing per leg
  /// VRN inputs I3 (left), I4 (right) the heading keeper set this step (−1, −1 = straight).
  std::array<double, 2> steering{-1.0, -1.0};
};

/// A controller driven by the runner.
class Agent {
 public:
  virtual ~Agent() = default;
  /// Called once before the first step of a run (after World::reset).
  virtual void reset(std::uint64_t seed) = 0;
  /// One control step: the sensor frame of now → the joint targets to apply next.
  virtual MotorCommand step(const SensorFrame& frame) = 0;
  /// State after the last step (stance flags …).
  virtual AgentReport report() const = 0;
  /// Short name for logs ("cpg").
  virtual std::string name() const = 0;
  /// The agent's own signals of its last step (signals.hpp), after the runner's in the CSV.
  virtual void signals(SignalVisitor& /*v*/) const {}
  /// Adds the agent's own metrics to the run summary.
  virtual void add_summary(nlohmann::json& /*summary*/) const {}
};

}  // namespace neurohex::experiment
