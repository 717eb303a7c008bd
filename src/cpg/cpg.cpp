#include "neurohex/cpg/cpg.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"

namespace neurohex::cpg {

void CpgParams::validate(std::string_view where) const {
  const std::string w(where);
  oscillator.validate(fmt::format("{}.oscillator", w));
  pcpg.validate(fmt::format("{}.pcpg", w));
  psn.validate(fmt::format("{}.psn", w));
  vrn.validate(fmt::format("{}.vrn", w));
  premotor.validate(fmt::format("{}.premotor", w));
  legs.validate(fmt::format("{}.legs", w));
  joints.validate(fmt::format("{}.joints", w));
  heading.validate(fmt::format("{}.heading", w));
  require_in(w, "mi_slew_per_step", mi_slew_per_step, 0.0, kMaxMi);
}

CpgState make_cpg_state(const CpgParams& params, double initial_mi) {
  require_valid_mi("cpg", "initial_mi", initial_mi);
  CpgState state;
  state.oscillator = make_so2_state(params.oscillator);
  state.pcpg = {make_pcpg_state(params.pcpg), make_pcpg_state(params.pcpg)};
  state.mi = initial_mi;
  return state;
}

namespace {

void check_input(const CpgInput& in) {
  require_valid_mi("cpg input", "mi", in.mi);
  constexpr double kHuge = std::numeric_limits<double>::max();
  require_in("cpg input", "i2", in.i2, -kHuge, kHuge);
  require_in("cpg input", "steering.i3", in.steering.i3, -kHuge, kHuge);
  require_in("cpg input", "steering.i4", in.steering.i4, -kHuge, kHuge);
  require_in("cpg input", "yaw_rad", in.yaw_rad, -kHuge, kHuge);
  if (in.bj_command) require_in("cpg input", "bj_command", *in.bj_command, -1.0, 1.0);
  for (const auto& leg : in.offsets) {
    for (std::size_t j = 0; j < leg.min_shift_deg.size(); ++j) {
      if (!std::isfinite(leg.min_shift_deg[j]) || !std::isfinite(leg.max_shift_deg[j])) {
        throw InputError("cpg input: offsets must be finite");
      }
    }
  }
}

/// Moves the effective MI toward the requested one by at most the slew rate.
double slew_mi(double current, double requested, double max_step) {
  if (max_step <= 0.0) return requested;
  return current + std::clamp(requested - current, -max_step, max_step);
}

}  // namespace

CpgOutput cpg_step(const CpgParams& params, CpgState& state, const CpgInput& input) {
  check_input(input);
  CpgOutput out;
  state.mi = slew_mi(state.mi, input.mi, params.mi_slew_per_step);
  so2_step(params.oscillator, state.mi, state.oscillator);
  const auto& o = state.oscillator.output;
  const double p0 = pcpg_step(params.pcpg, o[0], state.pcpg[0]);
  const double p1 = pcpg_step(params.pcpg, o[1], state.pcpg[1]);
  psn_step(params.psn, p0, p1, input.i2, state.psn);
  const auto& n = state.psn.n;
  out.steering = keep_heading(params.heading.at_mi(input.mi), input.yaw_rad,
                              input.heading_target_rad, input.steering, state.heading);
  const double v_left = vrn_output(params.vrn, n[11], out.steering.i3);
  const double v_right = vrn_output(params.vrn, n[11], out.steering.i4);
  const PremotorSignals premotor = premotor_signals(params.premotor, n[10], n[11], v_left, v_right);
  out.legs = coordinate_legs(params.legs, premotor, out.steering.i3, out.steering.i4, state.legs);
  out.command =
      map_to_joints(params.joints, out.legs, input.offsets, input.bj_command, state.previous);
  for (std::size_t i = 0; i < out.legs.size(); ++i) {
    out.stance[i] = out.legs[i].stance;
    out.efference_copy[i] = out.legs[i].ctr;
  }
  out.oscillator = o;
  out.pcpg = {p0, p1};
  out.mi = state.mi;
  state.previous = out.command;
  ++state.steps;
  return out;
}

Cpg::Cpg(const CpgParams& params, double initial_mi) : params_(params) {
  params_.validate("cpg");
  reset(initial_mi);
}

const CpgOutput& Cpg::step(const CpgInput& input) {
  output_ = cpg_step(params_, state_, input);
  return output_;
}

void Cpg::reset(double initial_mi) {
  state_ = make_cpg_state(params_, initial_mi);
  output_ = CpgOutput{};
}

}  // namespace neurohex::cpg
