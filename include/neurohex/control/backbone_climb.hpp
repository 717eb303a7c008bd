#pragma once
/// @file backbone_climb.hpp
/// Backbone control for climbing (model.md §5.2, wave gait): an obstacle seen ahead tilts the front
/// body up; front feet in the air with nothing ahead bring it back down.
///
/// Inputs: I0 = mean preprocessed front range signal, I1 = mean front-foot target d (+1 = in
/// the air), I2 = min(0, θ_BJ), I3 = max(0, θ_BJ), θ_BJ the low-passed measured BJ angle / 45°.
/// Θ(x) = 1 if x > 0.9 else 0.
///     N0 = max(0, I0)
///     N1 = Θ(I1 − 10·N0)               front feet in the air and no obstacle ahead
///     N2 = Θ(−I2 − 10·N0 − 10·N1 + 0.8)  [fix] BJ tilted down: raise it back to normal
///     N3 = Θ( I3 − 10·N0 − 10·N1 + 0.8)  BJ tilted up, nothing ahead: lower it
///     N4 = 0.95·N4 − 0.05·N1 + 0.05·N2 − 0.05·N3
///     BJ = BJ_rest + N0 + N4  (+ = up, [−1, 1] units; BJ_rest = the normal posture ≈ −2°)
/// the model's N2 reads I2 (≤ 0), so its input never exceeds 0.8 < 0.9 and it can never fire; here
/// it reads −I2 so that a downward-tilted BJ returns to normal (docs/control.md).
///
/// Range preprocessing [ref]: low-pass, amplify, low-pass, delay, amplify, clip to [0, 1].
#include <array>
#include <string>
#include <string_view>

#include "neurohex/core/fields.hpp"

namespace neurohex::control {

/// The longest range delay the fixed-size buffer holds (control steps).
inline constexpr int kMaxRangeDelaySteps = 512;

struct ClimbBackboneParams {
  double range_retention = 0.9;  ///< low-pass weight of the previous value ("low-pass 0.1") [ref]
  double range_gain_1 = 2.0;     ///< first amplification [ref]
  double range_gain_2 = 2.0;     ///< second amplification [ref]
  int range_delay_steps = 0;     ///< [choose; ref 250 at 0.1 s per step]
  double angle_retention = 0.9;  ///< low-pass of the measured BJ angle [choose]
  double threshold = 0.9;        ///< Θ [ref]
  double inhibition = 10.0;      ///< weight of N0 and N1 in N1..N3 [ref]
  double bias = 0.8;             ///< bias of N2, N3 [ref]
  double n4_retention = 0.95;    ///< [ref]
  double n4_rate = 0.05;         ///< [ref]
  double rest_command = -0.05;   ///< normal posture, −0.05·45° ≈ −2° [ref]
  double bj_max = 1.0;           ///< clip of the BJ command ([−1,1] units)
  double middle_push = 0.1;  ///< middle legs: CTr −= k·N0, FTi += k·N0 (network units) [ref]

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(range_retention, range_gain_1, range_gain_2, range_delay_steps, angle_retention,
                  threshold, inhibition, bias, n4_retention, n4_rate, rest_command, bj_max,
                  middle_push)
};

struct ClimbBackboneState {
  double range_lp1 = 0.0;
  double range_lp2 = 0.0;
  std::array<double, kMaxRangeDelaySteps> delay{};  ///< ring buffer of the range signal
  int delay_head = 0;
  double angle = 0.0;  ///< low-passed θ_BJ in [−1, 1] units
  double n4 = 0.0;
};

struct ClimbBackboneInput {
  std::array<double, 2> range{};    ///< raw front range signals, 0 = nothing seen
  double front_foot_target = -1.0;  ///< mean d of the two front legs (+1 = in the air)
  double bj_angle = 0.0;            ///< measured BJ angle in [−1, 1] units (angle / 45°)
};

struct ClimbBackboneOutput {
  double bj_command = 0.0;   ///< BJ target in [−1, 1] units
  double obstacle = 0.0;     ///< N0, the preprocessed obstacle signal
  bool feet_in_air = false;  ///< N1
  double middle_push = 0.0;  ///< k·N0, network units for the middle legs
};

/// Advances the climbing network by one control step.
ClimbBackboneOutput climb_backbone_step(const ClimbBackboneParams& params,
                                        ClimbBackboneState& state, const ClimbBackboneInput& input);

}  // namespace neurohex::control
