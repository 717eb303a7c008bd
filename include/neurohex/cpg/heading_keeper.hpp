#pragma once
/// @file heading_keeper.hpp
/// Heading keeper (model.md §2.5): steers through the VRN inputs from the measured yaw, so that the
/// 48-step lag of the left side does not make the robot drift (up to 17° in 30 s without it).
///
///     e  = wrap(target − yaw)                      (radians, + = the robot must turn left)
///     I3 = clip(base_I3 + gain·e, −1, 1)           (left VRN)
///     I4 = clip(base_I4 − gain·e, −1, 1)           (right VRN)
///
/// Raising a side's input shrinks that side's TC amplitude, so the robot turns toward it.
/// The target is the first yaw seen after reset, unless the caller gives one.
///
/// The gains are scheduled on the gait (HeadingSchedule): each preset has its own, and the CPG
/// uses the preset whose MI is nearest the requested MI.
#include <string_view>

#include "neurohex/core/fields.hpp"
#include "neurohex/core/units.hpp"
#include "neurohex/cpg/gait.hpp"

namespace neurohex::cpg {

/// One keeper law: P (model.md §2.5) or, with an integral gain, PI.
struct HeadingKeeperParams {
  bool enabled = true;  ///< on by default
  double gain = 4.5;    ///< per radian of yaw error (model.md §2.5: 4.5)
  /// Integral gain per radian·step of accumulated yaw error; 0 = the model's P keeper.
  double integral_gain = 0.0;

  void validate(std::string_view where) const;
};

/// The gains of one gait.
struct HeadingGains {
  double gain = 4.5;           ///< model.md §2.5
  double integral_gain = 0.0;  ///< 0 = the model's P keeper

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(gain, integral_gain)
};

/// The keeper of the CPG layer (the `heading` section of a config): on/off and the gains per
/// gait. Only tetrapod departs from docs/model.md [retuned, docs/results.md "Forward models"]:
/// under the P keeper it holds ≈ 10° off course with a two-stride ±4° yaw limit cycle that
/// modulates the right legs' stance load (its forward models: 0.31–0.39 NRMSE); a PI keeper
/// with a low P gain removes both (0.12). Caterpillar keeps the P keeper: it has two straight-
/// walking steering states, the P keeper's strong first correction reaches the same one from
/// every start, and the gap crossing is tuned on it.
struct HeadingSchedule {
  bool enabled = true;  ///< on by default
  HeadingGains wave{};
  HeadingGains tetrapod{1.0, 0.005};
  HeadingGains caterpillar{};
  HeadingGains tripod{};

  void validate(std::string_view where) const;
  const HeadingGains& gains(Gait gait) const;
  /// The law for a CPG running at `mi`: the gains of the preset nearest to it.
  HeadingKeeperParams at_mi(double mi) const;

  NEUROHEX_FIELDS(enabled, wave, tetrapod, caterpillar, tripod)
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

using neurohex::wrap_angle;  // core/units.hpp: wraps an angle to [−π, π)

/// Steering for measured `yaw_rad`, starting from the caller's base inputs. When disabled, the
/// base inputs pass unchanged. `target_rad`, if not NaN, replaces the latched target.
Steering keep_heading(const HeadingKeeperParams& params, double yaw_rad, double target_rad,
                      Steering base, HeadingKeeperState& state);

}  // namespace neurohex::cpg
