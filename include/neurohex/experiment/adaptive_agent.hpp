#pragma once
/// @file adaptive_agent.hpp
/// The adaptive controller of control/ (CPG + six reservoir forward models + reflexes +
/// backbone control) as an Agent, with the per-run statistics the summary reports: each leg's
/// forward-model NRMSE, how often each reflex acted, the BJ extremes.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "neurohex/control/controller.hpp"
#include "neurohex/experiment/agent.hpp"

namespace neurohex::experiment {

/// Running statistics of one leg's prediction against its foot signal (Welford).
struct PredictionStats {
  long n = 0;
  double mean = 0.0;
  double m2 = 0.0;  ///< Σ (d − mean)²
  double sq_error = 0.0;
  void add(double target, double prediction);
  /// RMSE / std of the target; NaN when undefined (no steps or a constant target).
  double nrmse() const;
};

/// The run state of an AdaptiveAgent (plain data, for checkpoints): its statistics, event
/// counts and step count, not its controller (shared; control::Controller::checkpoint()).
struct AdaptiveAgentCheckpoint {
  long stats_skip_steps = 0;  ///< leading steps left out of the NRMSE
  long steps = 0;             ///< steps since reset
  AgentReport report;
  std::array<PredictionStats, kLegCount> stats{};
  std::array<long, kLegCount> searching_events{};
  std::array<long, kLegCount> elevation_events{};
  std::array<bool, kLegCount> was_searching{};  ///< the searching reflex acted last step
  std::array<bool, kLegCount> was_elevating{};  ///< the elevation reflex acted last step
  double bj_max_deg = 0.0;  ///< BJ extremes so far (±1e9 before any finite angle)
  double bj_min_deg = 0.0;
};

class AdaptiveAgent final : public Agent {
 public:
  /// Drives a constructed controller (shared: Python keeps a handle on it). `stats_skip_steps`
  /// leading steps are left out of the NRMSE (filters charging after reset).
  AdaptiveAgent(std::shared_ptr<control::Controller> controller, long stats_skip_steps);

  /// Restarts the controller (Controller::reset: weights and learning kept) and the statistics.
  void reset(std::uint64_t seed) override;
  MotorCommand step(const SensorFrame& frame) override;
  AgentReport report() const override { return report_; }
  std::string name() const override;

  /// The controller's signals (visit_controller_signals).
  void signals(SignalVisitor& v) const override;
  /// fm_nrmse, searching_events, elevation_events, bj_max_deg, bj_min_deg and
  /// faults: {any, legs: {R1: {faults: "foot_stuck", first_step: 271}}, range: {left: …}}.
  void add_summary(nlohmann::json& summary) const override;

  const control::Controller& controller() const { return *controller_; }
  control::Controller& controller() { return *controller_; }
  const std::shared_ptr<control::Controller>& shared_controller() const { return controller_; }
  /// Takes `other`'s run statistics and step count (not its controller: this agent keeps
  /// driving its own), for restoring a saved episode.
  void copy_run_state(const AdaptiveAgent& other);

  /// A copy of the run state (not the controller).
  AdaptiveAgentCheckpoint checkpoint() const;
  /// Puts a run state back (the controller is left alone: restore it on its own): with the
  /// controller restored too, the same frames give bit for bit the same statistics. Throws
  /// InputError (and changes nothing) unless check(c).
  void restore(const AdaptiveAgentCheckpoint& c);
  /// Throws InputError unless the step counts of `c` are >= 0.
  void check(const AdaptiveAgentCheckpoint& c) const;

 private:
  nlohmann::json faults_json() const;

  std::shared_ptr<control::Controller> controller_;
  long skip_steps_;
  long steps_ = 0;
  AgentReport report_;
  std::array<PredictionStats, kLegCount> stats_{};
  std::array<long, kLegCount> searching_events_{};
  std::array<long, kLegCount> elevation_events_{};
  std::array<bool, kLegCount> was_searching_{};
  std::array<bool, kLegCount> was_elevating_{};
  /// Start values of the BJ extremes: any measured angle replaces them.
  static constexpr double kNoBjMaxDeg = -1e9;
  static constexpr double kNoBjMinDeg = 1e9;
  double bj_max_deg_ = kNoBjMaxDeg;
  double bj_min_deg_ = kNoBjMinDeg;
};

/// The ablation a controller runs, as a name: "full", "pure_cpg", "no_reflexes", "no_backbone",
/// "template" (and combinations joined by '+').
std::string ablation_name(const control::ControllerParams& params);

}  // namespace neurohex::experiment
