#include "neurohex/control/foot_signal.hpp"

#include <algorithm>
#include <cmath>

#include "neurohex/core/validate.hpp"

namespace neurohex::control {

void FootSignalParams::validate(std::string_view where) const {
  require_in(where, "target_retention", target_retention, 0.0, 1.0, Bounds::OpenHigh);
  require_in(where, "error_retention", error_retention, 0.0, 1.0, Bounds::OpenHigh);
}

double contact_to_signal(double foot_contact) {
  const double f = std::isfinite(foot_contact) ? std::clamp(foot_contact, 0.0, 1.0) : 0.0;
  return 1.0 - 2.0 * f;
}

double foot_target_step(const FootSignalParams& params, FootSignalState& state,
                        double foot_contact) {
  const double a = params.target_retention;
  state.target = (1.0 - a) * contact_to_signal(foot_contact) + a * state.target;
  return state.target;
}

double foot_error_step(const FootSignalParams& params, FootSignalState& state, double prediction) {
  const double a = params.error_retention;
  state.error = state.target - prediction;
  state.filtered_error = a * state.filtered_error + (1.0 - a) * state.error;
  return state.filtered_error;
}

}  // namespace neurohex::control
