#pragma once
/// @file units.hpp
/// Angle units, defined once for the whole project: π, degrees ↔ radians and wrapping an angle
/// to [−π, π). Nothing else defines them.
#include <cmath>
#include <numbers>

namespace neurohex {

inline constexpr double kPi = std::numbers::pi;
/// Radians per degree (π / 180).
inline constexpr double kRadPerDeg = kPi / 180.0;

/// Degrees → radians.
constexpr double deg_to_rad(double deg) {
  return deg * kRadPerDeg;
}
/// Radians → degrees.
constexpr double rad_to_deg(double rad) {
  return rad * 180.0 / kPi;
}

/// Wraps an angle to [−π, π).
inline double wrap_angle(double rad) {
  constexpr double kTwoPi = 2.0 * kPi;
  double r = std::fmod(rad + kPi, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  return r - kPi;
}

}  // namespace neurohex
