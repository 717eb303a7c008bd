#include "neurohex/control/backbone_climb.hpp"

#include <algorithm>
#include <cmath>

#include "neurohex/core/validate.hpp"

namespace neurohex::control {

void ClimbBackboneParams::validate(std::string_view where) const {
  require_in(where, "range_retention", range_retention, 0.0, 1.0, Bounds::OpenHigh);
  require_in(where, "range_gain_1", range_gain_1, 0.0, 100.0);
  require_in(where, "range_gain_2", range_gain_2, 0.0, 100.0);
  require_in(where, "range_delay_steps", range_delay_steps, 0, kMaxRangeDelaySteps - 1);
  require_in(where, "angle_retention", angle_retention, 0.0, 1.0, Bounds::OpenHigh);
  require_in(where, "threshold", threshold, -10.0, 10.0);
  require_in(where, "inhibition", inhibition, 0.0, 1e3);
  require_in(where, "bias", bias, -10.0, 10.0);
  require_in(where, "n4_retention", n4_retention, 0.0, 1.0, Bounds::OpenHigh);
  require_in(where, "n4_rate", n4_rate, 0.0, 1.0);
  require_in(where, "rest_command", rest_command, -1.0, 1.0);
  require_in(where, "bj_max", bj_max, 0.0, 1.0);
  require_in(where, "middle_push", middle_push, 0.0, 1.0);
}

namespace {
double finite_or_zero(double x) {
  return std::isfinite(x) ? x : 0.0;
}

/// Low-pass, amplify, low-pass, delay, amplify, clip: the [ref] range preprocessing.
double preprocess_range(const ClimbBackboneParams& p, ClimbBackboneState& s, double raw) {
  const double a = p.range_retention;
  s.range_lp1 = a * s.range_lp1 + (1.0 - a) * finite_or_zero(raw);
  s.range_lp2 = a * s.range_lp2 + (1.0 - a) * p.range_gain_1 * s.range_lp1;
  const auto size = static_cast<int>(s.delay.size());
  s.delay[static_cast<std::size_t>(s.delay_head)] = s.range_lp2;
  const int read = (s.delay_head - p.range_delay_steps + size) % size;
  s.delay_head = (s.delay_head + 1) % size;
  return std::clamp(p.range_gain_2 * s.delay[static_cast<std::size_t>(read)], 0.0, 1.0);
}

double step_fn(const ClimbBackboneParams& p, double x) {
  return x > p.threshold ? 1.0 : 0.0;
}
}  // namespace

ClimbBackboneOutput climb_backbone_step(const ClimbBackboneParams& params,
                                        ClimbBackboneState& state,
                                        const ClimbBackboneInput& input) {
  const double i0 = preprocess_range(params, state, 0.5 * (input.range[0] + input.range[1]));
  const double a = params.angle_retention;
  state.angle = a * state.angle + (1.0 - a) * finite_or_zero(input.bj_angle);
  const double i1 = finite_or_zero(input.front_foot_target);
  const double i2 = std::min(0.0, state.angle);
  const double i3 = std::max(0.0, state.angle);
  const double w = params.inhibition;
  const double n0 = std::max(0.0, i0);
  const double n1 = step_fn(params, i1 - w * n0);
  const double n2 = step_fn(params, -i2 - w * n0 - w * n1 + params.bias);
  const double n3 = step_fn(params, i3 - w * n0 - w * n1 + params.bias);
  const double r = params.n4_rate;
  state.n4 = params.n4_retention * state.n4 - r * n1 + r * n2 - r * n3;
  ClimbBackboneOutput out;
  out.obstacle = n0;
  out.feet_in_air = n1 > 0.0;
  out.bj_command = std::clamp(params.rest_command + n0 + state.n4, -params.bj_max, params.bj_max);
  out.middle_push = params.middle_push * n0;
  return out;
}

}  // namespace neurohex::control
