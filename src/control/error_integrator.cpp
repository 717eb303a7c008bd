#include "neurohex/control/error_integrator.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "neurohex/core/validate.hpp"

namespace neurohex::control {

namespace {
constexpr std::array<std::pair<ElevationRule, std::string_view>, 2> kElevationRuleNames = {
    {{ElevationRule::Reference, "reference"}, {ElevationRule::NegativeOnly, "negative_only"}}};

void stance_step(const ErrorIntegratorParams& p, ErrorIntegratorState& s, double e, double mi) {
  s.elevation = 0.0;
  const double magnitude = std::abs(e);
  if (magnitude <= p.search_threshold) {
    s.drive = 0.0;
    return;
  }
  const double k_exp = std::exp(p.gain_mi_exponent * mi);
  const double kp = p.kp_base + k_exp;
  const double ki = p.ki_base + k_exp;
  s.integral += magnitude;
  s.derivative = e - s.last_error;
  s.drive = std::min(p.drive_max, kp * magnitude + ki * s.integral + ki * s.derivative);
}

bool signals_hit(const ErrorIntegratorParams& p, double e) {
  return p.elevation_rule == ElevationRule::Reference ? e < p.elevation_threshold : e < 0.0;
}

void swing_step(const ErrorIntegratorParams& p, ErrorIntegratorState& s, double e, double d) {
  if (s.was_stance) {
    s.drive_prev = s.drive;
    s.drive = s.integral = s.derivative = 0.0;
    s.unloaded = false;
  }
  s.unloaded = s.unloaded || d > p.unload_level;
  const bool counts = !p.elevation_after_unload || s.unloaded;
  s.elevation = counts && signals_hit(p, e) ? s.elevation + std::abs(e) : 0.0;
}
}  // namespace

std::span<const std::pair<ElevationRule, std::string_view>> enum_names(ElevationRule) {
  return kElevationRuleNames;
}

void ErrorIntegratorParams::validate(std::string_view where) const {
  require_in(where, "search_threshold", search_threshold, 0.0, 2.0);
  require_positive(where, "drive_max", drive_max);
  require_in(where, "kp_base", kp_base, 0.0, 1e6);
  require_in(where, "ki_base", ki_base, 0.0, 1e6);
  require_in(where, "gain_mi_exponent", gain_mi_exponent, 0.0, 100.0);
  require_in(where, "elevation_threshold", elevation_threshold, -2.0, 2.0);
  require_in(where, "unload_level", unload_level, -1.0, 1.0);
  require_at_least(where, "warmup_steps", warmup_steps, 0);
}

bool warmed_up(const ErrorIntegratorParams& params, const ErrorIntegratorState& state) {
  return state.steps >= params.warmup_steps;
}

void error_integrator_step(const ErrorIntegratorParams& params, ErrorIntegratorState& state,
                           const ErrorIntegratorIn& in) {
  const bool stance = in.stance;
  const double filtered_error = in.filtered_error;
  if (!warmed_up(params, state)) {
    ++state.steps;
    state.last_error = filtered_error;
    state.was_stance = stance;
    return;
  }
  if (stance) {
    stance_step(params, state, filtered_error, in.mi);
  } else {
    swing_step(params, state, filtered_error, in.target);
  }
  state.last_error = filtered_error;
  state.was_stance = stance;
}

}  // namespace neurohex::control
