#include "neurohex/cpg/heading_keeper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "neurohex/core/validate.hpp"

namespace neurohex::cpg {

namespace {
constexpr double kSteerMin = -1.0;  ///< VRN input range (SPEC §2.5: clip)
constexpr double kSteerMax = 1.0;
/// The integral term never asks for more than the whole steering span (anti-wind-up).
constexpr double kMaxIntegralCorrection = kSteerMax - kSteerMin;
}  // namespace

void HeadingKeeperParams::validate(std::string_view where) const {
  HeadingGains{gain, integral_gain}.validate(where);
}

void HeadingGains::validate(std::string_view where) const {
  require_in(std::string(where), "gain", gain, 0.0, std::numeric_limits<double>::max());
  require_in(std::string(where), "integral_gain", integral_gain, 0.0, 1.0);
}

void HeadingSchedule::validate(std::string_view where) const {
  for (const auto& [gait, name] : enum_names(Gait{})) {
    gains(gait).validate(std::string(where) + "." + std::string(name));
  }
}

const HeadingGains& HeadingSchedule::gains(Gait gait) const {
  switch (gait) {
    case Gait::Wave:
      return wave;
    case Gait::Tetrapod:
      return tetrapod;
    case Gait::Caterpillar:
      return caterpillar;
    case Gait::Tripod:
      break;
  }
  return tripod;
}

HeadingKeeperParams HeadingSchedule::at_mi(double mi) const {
  Gait nearest = Gait::Wave;
  for (const auto& [gait, name] : enum_names(Gait{})) {
    if (std::abs(gait_mi(gait) - mi) < std::abs(gait_mi(nearest) - mi)) nearest = gait;
  }
  const HeadingGains& g = gains(nearest);
  return HeadingKeeperParams{enabled, g.gain, g.integral_gain};
}

Steering keep_heading(const HeadingKeeperParams& params, double yaw_rad, double target_rad,
                      Steering base, HeadingKeeperState& state) {
  if (!std::isnan(target_rad)) {
    state.target_rad = target_rad;
    state.has_target = true;
  } else if (!state.has_target) {
    state.target_rad = yaw_rad;
    state.has_target = true;
  }
  if (!params.enabled) return base;
  const double error = wrap_angle(state.target_rad - yaw_rad);
  double integral_term = 0.0;
  if (params.integral_gain > 0.0) {
    const double limit = kMaxIntegralCorrection / params.integral_gain;
    state.integral_rad = std::clamp(state.integral_rad + error, -limit, limit);
    integral_term = params.integral_gain * state.integral_rad;
  }
  const double correction = params.gain * error + integral_term;
  return Steering{std::clamp(base.i3 + correction, kSteerMin, kSteerMax),
                  std::clamp(base.i4 - correction, kSteerMin, kSteerMax)};
}

}  // namespace neurohex::cpg
