#pragma once
/// @file cpg_agent.hpp
/// The pure CPG of model.md §2 as an Agent: a gait (MI preset), the heading keeper fed with the
/// measured yaw, no reflexes, backbone at its normal posture.
#include <string_view>

#include "neurohex/core/fields.hpp"
#include "neurohex/cpg/cpg.hpp"
#include "neurohex/experiment/agent.hpp"

namespace neurohex::experiment {

/// Parameters of the pure-CPG agent.
struct CpgAgentParams {
  cpg::Gait gait = cpg::Gait::Tripod;
  cpg::CpgParams cpg;  ///< the whole CPG layer (model.md §2 defaults)

  void validate(std::string_view where) const;
  NEUROHEX_FIELDS(gait, cpg)
};

/// Everything of a CpgAgent that its next steps depend on (plain data, for checkpoints):
/// CpgAgent::checkpoint() takes it, CpgAgent::restore() puts it back.
struct CpgAgentCheckpoint {
  CpgAgentParams params;
  cpg::Cpg cpg;         ///< the CPG: its params, state and last output
  cpg::CpgInput input;  ///< what the CPG reads next step
  AgentReport report;   ///< the last step's report
};

/// Pure CPG locomotion.
class CpgAgent final : public Agent {
 public:
  explicit CpgAgent(const CpgAgentParams& params);
  void reset(std::uint64_t seed) override;
  MotorCommand step(const SensorFrame& frame) override;
  AgentReport report() const override { return report_; }
  std::string name() const override { return "cpg"; }
  const cpg::Cpg& cpg() const { return cpg_; }

  /// A copy of the complete state (params, CPG, its next input, the report).
  CpgAgentCheckpoint checkpoint() const;
  /// Puts a checkpoint back: after restore(c), the same frames give bit for bit the commands
  /// the agent that took `c` gave. Throws InputError (and changes nothing) unless check(c).
  void restore(const CpgAgentCheckpoint& c);
  /// Throws InputError naming the problem unless `c` holds valid params (its own and the
  /// CPG's) and a known gait.
  void check(const CpgAgentCheckpoint& c) const;

 private:
  CpgAgentParams params_;
  cpg::Cpg cpg_;
  cpg::CpgInput input_;
  AgentReport report_;
};

}  // namespace neurohex::experiment
