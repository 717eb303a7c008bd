#include "neurohex/experiment/cpg_agent.hpp"

#include <string>

namespace neurohex::experiment {

void CpgAgentParams::validate(std::string_view where) const {
  cpg.validate(std::string(where) + ".cpg");
}

CpgAgent::CpgAgent(const CpgAgentParams& params)
    : params_(params), cpg_(params.cpg, cpg::gait_mi(params.gait)) {
  input_.mi = cpg::gait_mi(params_.gait);
  report_.has_stance = true;
}

void CpgAgent::reset(std::uint64_t /*seed: the CPG is deterministic*/) {
  cpg_.reset(cpg::gait_mi(params_.gait));
  input_ = cpg::CpgInput{};
  input_.mi = cpg::gait_mi(params_.gait);
}

MotorCommand CpgAgent::step(const SensorFrame& frame) {
  input_.yaw_rad = frame.yaw_rad;
  const cpg::CpgOutput& out = cpg_.step(input_);
  report_.stance = out.stance;
  report_.steering = {out.steering.i3, out.steering.i4};
  return out.command;
}

}  // namespace neurohex::experiment
