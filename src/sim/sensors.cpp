#include "neurohex/sim/sensors.hpp"

#include <algorithm>

#include "neurohex/core/validate.hpp"

namespace neurohex::sim {

namespace {
constexpr double kMaxNoise = 0.5;
constexpr double kMaxRangeM = 5.0;
constexpr double kMaxAngleDeg = 80.0;
constexpr double kMaxSiteScale = 5.0;
}  // namespace

void SensorParams::validate(std::string_view where) const {
  require_in(where, "noise_sigma", noise_sigma, 0.0, kMaxNoise);
  require_in(where, "range_m", range_m, 0.0, kMaxRangeM, Bounds::OpenLow);
  require_in(where, "range_yaw_deg", range_yaw_deg, -kMaxAngleDeg, kMaxAngleDeg);
  require_in(where, "range_pitch_deg", range_pitch_deg, -kMaxAngleDeg, kMaxAngleDeg);
  require_in(where, "range_y_m", range_y_m, 0.0, 0.1);
  require_in(where, "touch_site_scale", touch_site_scale, 1.0, kMaxSiteScale);
}

double foot_contact_signal(double force_n, double reference_force_n) {
  return std::clamp(force_n / reference_force_n, 0.0, 1.0);
}

double range_signal(double distance_m, double range_m) {
  if (distance_m < 0.0 || distance_m >= range_m) return 0.0;
  return (range_m - distance_m) / range_m;
}

}  // namespace neurohex::sim
