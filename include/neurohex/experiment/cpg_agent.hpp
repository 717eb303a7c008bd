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

/// Pure CPG locomotion.
class CpgAgent final : public Agent {
 public:
  explicit CpgAgent(const CpgAgentParams& params);
  void reset(std::uint64_t seed) override;
  MotorCommand step(const SensorFrame& frame) override;
  AgentReport report() const override { return report_; }
  std::string name() const override { return "cpg"; }
  const cpg::Cpg& cpg() const { return cpg_; }

 private:
  CpgAgentParams params_;
  cpg::Cpg cpg_;
  cpg::CpgInput input_;
  AgentReport report_;
};

}  // namespace neurohex::experiment
