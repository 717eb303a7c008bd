#include "neurohex/control/climb_extension.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "neurohex/core/validate.hpp"

namespace neurohex::control {

namespace {
constexpr double kMaxPitchDeg = 90.0;  // the body cannot pitch further and stay upright
constexpr double kMaxShiftDeg = 60.0;  // the bound of agent.gap.stroke_shift_deg; joint limits clip
}  // namespace

void ExtensionShifts::validate(std::string_view where) const {
  for (const double d : ctr_deg) require_in(where, "ctr_deg", d, -kMaxShiftDeg, kMaxShiftDeg);
  for (const double d : fti_deg) require_in(where, "fti_deg", d, -kMaxShiftDeg, kMaxShiftDeg);
  for (const double d : tc_deg) require_in(where, "tc_deg", d, -kMaxShiftDeg, kMaxShiftDeg);
}

void ClimbExtensionParams::validate(std::string_view where) const {
  require_in(where, "pitch_deg[0]", pitch_deg[0], 0.0, kMaxPitchDeg);
  require_in(where, "pitch_deg[1]", pitch_deg[1], pitch_deg[0], kMaxPitchDeg, Bounds::OpenLow);
  nose_up.validate(std::string(where) + ".nose_up");
  nose_down.validate(std::string(where) + ".nose_down");
}

double climb_extension_level(const ClimbExtensionParams& params, double pitch_deg) {
  if (!params.enabled || !std::isfinite(pitch_deg)) return 0.0;
  const auto& p = params.pitch_deg;
  const double s = std::clamp((std::abs(pitch_deg) - p[0]) / (p[1] - p[0]), 0.0, 1.0);
  return pitch_deg < 0.0 ? -s : s;
}

bool apply_climb_extension(const ClimbExtensionParams& params, double s, Leg leg,
                           cpg::LegOffsets& offsets) {
  const auto& shifts = s < 0.0 ? params.nose_down : params.nose_up;
  const double k = std::abs(s);
  const auto pos = static_cast<std::size_t>(leg_position(leg));
  // Network minimum ↦ the CTr stance angle (joint_mapping.hpp): only the stance end moves.
  offsets.min_shift_deg[static_cast<std::size_t>(LegJoint::CTr)] += k * shifts.ctr_deg[pos];
  offsets.shift(LegJoint::FTi, k * shifts.fti_deg[pos]);
  offsets.shift(LegJoint::TC, k * shifts.tc_deg[pos]);
  return k > 0.0 &&
         (shifts.ctr_deg[pos] != 0.0 || shifts.fti_deg[pos] != 0.0 || shifts.tc_deg[pos] != 0.0);
}

}  // namespace neurohex::control
