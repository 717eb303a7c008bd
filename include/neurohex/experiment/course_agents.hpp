#pragma once
/// @file course_agents.hpp
/// Agents that change gait while walking a course:
///  - AutoAgent (`--gait auto`): the adaptive controller plus the behaviour selector of
///    control/gait_selector.hpp, which reads only the controller's own senses;
///  - OracleAgent: the same controller, switched by the known terrain under the robot (the
///    course layout and the robot's true position: the yardstick `neurohex course` compares
///    against, never used by `auto`).
/// Both log every change (time, from, to, cause) into the summary's `gait_changes` and add the
/// columns `gait` and `backbone_mode` to series.csv.
#include <memory>
#include <string>
#include <vector>

#include "neurohex/control/gait_selector.hpp"
#include "neurohex/experiment/adaptive_agent.hpp"
#include "neurohex/experiment/runner.hpp"
#include "neurohex/sim/course.hpp"

namespace neurohex::experiment {

/// One gait change.
struct GaitChange {
  double time_s = 0.0;
  cpg::Gait from = cpg::Gait::Tetrapod;
  cpg::Gait to = cpg::Gait::Tetrapod;
  std::string cause;
};

/// An adaptive agent whose gait is switched while it walks; the base of Auto and Oracle.
class SwitchingAgent : public Agent {
 public:
  SwitchingAgent(std::unique_ptr<AdaptiveAgent> inner, std::string variant);
  void reset(std::uint64_t seed) override;
  AgentReport report() const override { return inner_->report(); }
  std::string name() const override { return variant_; }
  void signals(SignalVisitor& v) const override;
  /// The inner summary, then gait = variant, gait_changes = [{time_s, from, to, cause}].
  void add_summary(nlohmann::json& summary) const override;
  const std::vector<GaitChange>& changes() const { return changes_; }
  const AdaptiveAgent& inner() const { return *inner_; }

 protected:
  /// Switches the controller to `gait` (through the CPG's MI) and logs the change.
  void change_gait(cpg::Gait gait, double time_s, std::string cause);
  std::unique_ptr<AdaptiveAgent> inner_;
  std::string variant_;
  std::vector<GaitChange> changes_;
  cpg::Gait start_gait_;
};

/// `--gait auto`.
class AutoAgent final : public SwitchingAgent {
 public:
  /// Throws InputError when the controller's forward models lack a gait the selector uses.
  AutoAgent(std::unique_ptr<AdaptiveAgent> inner, const control::GaitSelectorParams& params);
  void reset(std::uint64_t seed) override;
  MotorCommand step(const SensorFrame& frame) override;
  const control::GaitSelectorOutput& decision() const { return decision_; }

 private:
  control::GaitSelectorParams params_;
  control::GaitSelectorState state_;
  control::GaitSelectorOutput decision_;
};

/// How far ahead of the rear segment's CoM the oracle looks (m) [choose: the front legs are
/// ≈ 0.3 m ahead of it; 0.35 m more gives the CPG time to change its MI].
struct OracleParams {
  double behind_m = 0.15;
  double ahead_m = 0.65;
};

/// The oracle: the behaviour of the hardest section in [x − behind, x + ahead] of the rear
/// CoM x (climb for obstacles, stairs and uphill slopes, gap for gaps, else cruise). It is also
/// a StepObserver: pass it as RunOptions::observer so it sees the robot's position.
class OracleAgent final : public SwitchingAgent, public StepObserver {
 public:
  OracleAgent(std::unique_ptr<AdaptiveAgent> inner, sim::Course course,
              const control::GaitSelectorParams& gaits, OracleParams params = {});
  void reset(std::uint64_t seed) override;
  MotorCommand step(const SensorFrame& frame) override;
  void on_step(sim::World& world, long step) override;

 private:
  control::Behaviour wanted() const;
  sim::Course course_;
  std::vector<sim::SectionExtent> extents_;
  control::GaitSelectorParams gaits_;
  OracleParams params_;
  double rear_x_m_ = -1.0;
  control::Behaviour behaviour_ = control::Behaviour::Cruise;
};

/// Throws InputError (naming the file, the gait, the mode and `neurohex train`) when the weights
/// file's "gaits" lack a gait the selector walks; read before the file is loaded, so the message
/// names the gait. A file that is not readable as weights is left to the weights loader.
void require_selector_gaits(const std::string& weights_path,
                            const control::GaitSelectorParams& params);

/// The agent of `--gait auto` for a config (its controller starts in the cruise gait).
std::unique_ptr<Agent> make_auto_agent(const RunConfig& config);

/// The adaptive agent of a config with the gait the run starts in (make_agent's controller).
std::unique_ptr<AdaptiveAgent> make_adaptive_agent(const RunConfig& config, cpg::Gait gait);

}  // namespace neurohex::experiment
