#include "neurohex/control/reflexes.hpp"

#include <algorithm>

#include "neurohex/core/validate.hpp"

namespace neurohex::control {

void ReflexParams::validate(std::string_view where) const {
  require_positive(where, "drive_scale", drive_scale);
  require_in(where, "ctr_gain_deg", ctr_gain_deg, 0.0, 1e4);
  require_in(where, "fti_gain_deg", fti_gain_deg, 0.0, 1e4);
  require_positive(where, "divisor_front_middle", divisor_front_middle);
  require_positive(where, "divisor_hind", divisor_hind);
  require_in(where, "max_ctr_offset_deg", max_ctr_offset_deg, 0.0, 150.0);
  require_in(where, "max_fti_offset_deg", max_fti_offset_deg, 0.0, 150.0);
  require_positive(where, "elevation_trigger", elevation_trigger);
}

LegReflex leg_reflex(const ReflexParams& params, Leg leg, const ErrorIntegratorState& drives) {
  LegReflex out;
  if (params.searching && drives.was_stance && drives.drive > 0.0 && drives.drive_prev > 0.0) {
    const double divisor = is_hind(leg) ? params.divisor_hind : params.divisor_front_middle;
    const double amount = (drives.drive_prev / params.drive_scale) * drives.drive / divisor;
    out.ctr_offset_deg = -std::min(params.max_ctr_offset_deg, amount * params.ctr_gain_deg);
    out.fti_offset_deg = std::min(params.max_fti_offset_deg, amount * params.fti_gain_deg);
    out.searching = true;
  }
  if (params.elevation && !drives.was_stance && drives.elevation > params.elevation_trigger) {
    out.elevate = true;
  }
  return out;
}

}  // namespace neurohex::control
