#include "neurohex/cpg/pcpg.hpp"

#include <algorithm>
#include <string>

#include "neurohex/core/validate.hpp"

namespace neurohex::cpg {

void PcpgParams::validate(std::string_view where) const {
  const std::string w(where);
  require_in(w, "threshold", threshold, -1.0, 1.0, Bounds::Open);
  require_at_least(w, "initial_phase_steps", initial_phase_steps, 1);
}

PcpgState make_pcpg_state(const PcpgParams& params) {
  PcpgState state;
  state.up_steps = params.initial_phase_steps;
  state.down_steps = params.initial_phase_steps;
  return state;
}

namespace {

/// Records the length of the phase that just ended and starts counting the new one.
void switch_state(bool up, PcpgState& state) {
  if (state.up) {
    state.up_steps = std::max(1, state.count);
  } else {
    state.down_steps = std::max(1, state.count);
  }
  state.up = up;
  state.count = 0;
}

}  // namespace

double pcpg_step(const PcpgParams& params, double o, PcpgState& state) {
  const bool up = o >= params.threshold;
  if (up != state.up) switch_state(up, state);
  ++state.count;
  const double count = static_cast<double>(state.count);
  const double ramp = state.up ? 2.0 * count / static_cast<double>(state.up_steps) - 1.0
                               : 1.0 - 2.0 * count / static_cast<double>(state.down_steps);
  state.output = std::clamp(ramp, -1.0, 1.0);
  return state.output;
}

}  // namespace neurohex::cpg
