#include "neurohex/control/backbone_gap.hpp"

#include <algorithm>

#include "neurohex/core/validate.hpp"

namespace neurohex::control {

void GapBackboneParams::validate(std::string_view where) const {
  require_positive(where, "drive_cap", drive_cap);
  require_in(where, "trigger", trigger, 0.0, 1e6);
  require_positive(where, "up_divisor", up_divisor);
  require_in(where, "down_command", down_command, -1.0, 1.0);
  require_in(where, "normal_command", normal_command, -1.0, 1.0);
  require_at_least(where, "up_steps", up_steps, 1);
  require_at_least(where, "down_end_step", down_end_step, up_steps);
  require_at_least(where, "sequence_steps", sequence_steps, down_end_step);
  require_positive(where, "tc_shift_divisor", tc_shift_divisor);
  require_in(where, "tc_shift_gain", tc_shift_gain, 0.0, 100.0);
  require_in(where, "tc_shift_max", tc_shift_max, 0.0, 2.0);
  for (const double d : fti_shift_divisor_deg) require_positive(where, "fti_shift_divisor_deg", d);
  // A shift may not exceed the narrowest TC joint range (JointLimits::tc_middle_deg, ±60°).
  for (const double d : stroke_shift_deg) require_in(where, "stroke_shift_deg", d, -60.0, 60.0);
}

namespace {
GapPhase phase_of(const GapBackboneParams& p, int counter) {
  if (counter <= 0) return GapPhase::Idle;
  if (counter <= p.up_steps) return GapPhase::LeanUp;
  if (counter <= p.down_end_step) return GapPhase::BendDown;
  return GapPhase::Normal;
}

double capped_drive(const GapBackboneParams& p, const ErrorIntegratorState& leg) {
  return std::min(p.drive_cap, leg.drive_prev);
}
}  // namespace

GapBackboneOutput gap_backbone_step(const GapBackboneParams& params, GapBackboneState& state,
                                    const std::array<ErrorIntegratorState, kLegCount>& legs) {
  GapBackboneOutput out;
  const double front = 0.5 * (capped_drive(params, legs[leg_index(Leg::R1)]) +
                              capped_drive(params, legs[leg_index(Leg::L1)]));
  if (state.counter == 0 && front > params.trigger) state.counter = 1;
  out.phase = phase_of(params, state.counter);
  const bool running = out.phase != GapPhase::Idle;
  switch (out.phase) {
    case GapPhase::LeanUp:
      out.bj_command = std::min(1.0, params.normal_command + front / params.up_divisor);
      break;
    case GapPhase::BendDown:
      out.bj_command = params.down_command;
      break;
    default:
      out.bj_command = params.normal_command;
  }
  if (state.counter > 0)
    state.counter = state.counter >= params.sequence_steps ? 0 : state.counter + 1;
  for (const Leg leg : kAllLegs) {
    const double a = capped_drive(params, legs[leg_index(leg)]);
    const auto i = static_cast<std::size_t>(leg_index(leg));
    out.tc_max_shift[i] =
        std::min(params.tc_shift_max, a / params.tc_shift_divisor * params.tc_shift_gain);
    out.fti_max_shift_deg[i] =
        a / params.fti_shift_divisor_deg[static_cast<std::size_t>(leg_position(leg))];
    out.tc_stroke_shift_deg[i] =
        running ? params.stroke_shift_deg[static_cast<std::size_t>(leg_position(leg))] : 0.0;
  }
  return out;
}

}  // namespace neurohex::control
