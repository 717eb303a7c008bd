#pragma once
/// @file heading_keeper.hpp
/// Heading keeper (SPEC §2.5): steers through the VRN inputs from the measured yaw, so that the
/// 48-step lag of the left side does not make the robot drift (up to 17° in 30 s without it).
///
///     e  = wrap(target − yaw)                      (radians, + = the robot must turn left)
///     I3 = clip(base_I3 + gain·e, −1, 1)           (left VRN)
///     I4 = clip(base_I4 − gain·e, −1, 1)           (right VRN)
///
/// Raising a side's input shrinks that side's TC amplitude, so the robot turns toward it.
/// The target is the first yaw seen after reset, unless the caller gives one.
#include <string_view>

namespace neurohex::cpg {

struct HeadingKeeperParams {
  bool enabled = true;  ///< on by default (issue 3)
  double gain = 4.5;    ///< per radian of yaw error (SPEC §2.5: 4.5)
  /// Integral gain per radian·step of accumulated yaw error; 0 = the SPEC's P keeper.
  double integral_gain = 0.0;

  void validate(std::string_view where) const;

  template <class V>
  void visit_fields(V& v) {
    v("enabled", enabled);
    v("gain", gain);
    v("integral_gain", integral_gain);
  }
};

struct HeadingKeeperState {
  bool has_target = false;    ///< target latched yet
  double target_rad = 0.0;    ///< heading to keep
  double integral_rad = 0.0;  ///< Σ yaw error (rad·steps), clamped against wind-up
};

/// Steering inputs of one step.
struct Steering {
  double i3 = -1.0;  ///< left VRN input
  double i4 = -1.0;  ///< right VRN input
};

/// Wraps an angle to [−π, π).
double wrap_angle(double rad);

/// Steering for measured `yaw_rad`, starting from the caller's base inputs. When disabled, the
/// base inputs pass unchanged. `target_rad`, if not NaN, replaces the latched target.
Steering keep_heading(const HeadingKeeperParams& params, double yaw_rad, double target_rad,
                      Steering base, HeadingKeeperState& state);

}  // namespace neurohex::cpg
