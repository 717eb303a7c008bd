#pragma once
/// @file backbone_gap.hpp
/// Backbone control for gap crossing (model.md §5.1, caterpillar gait).
///
/// Each leg's stance drive of the previous stance, A_prev (error_integrator.hpp), capped at
/// A_cap, says how much ground that leg missed. While the mean capped A_prev of the two front
/// legs exceeds a trigger, a sequence starts and runs to its end:
///   1. *lean up*:   BJ = normal + Ā_prev / up_divisor (the front body rises over the gap),
///   2. *bend down*: BJ = down_command (the front legs reach the far side),
///   3. *normal*:    BJ = normal posture, then the sequence may start again.
/// At the same time every leg reaches forward and extends with its own A_prev:
///   TC max += min(tc_shift_max, A_prev/1000·1.15) (network units),
///   FTi max += A_prev/15° (front), /18° (middle), /52° (hind);
/// and the middle legs' whole TC stroke moves back by stroke_shift_deg (not in the [ref]).
/// Durations were 80/100/200 steps at the [ref] 0.1 s step; at 27 Hz they are scaled × 2.7.
#include <array>
#include <string>
#include <string_view>

#include "neurohex/control/error_integrator.hpp"
#include "neurohex/core/fields.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::control {

struct GapBackboneParams {
  double drive_cap = 260.0;  ///< A_cap [ref]
  /// Mean front A_prev that starts the sequence [retuned from the [ref] 50: at 27 Hz the front
  /// legs' A_prev over the gap peaks at 40–60 on the first stances; gap runs seeds 1–5 crossed
  /// 4/5 with 50 and 5/5 with 25, faster; then 15 with the stroke shift below: at a 0.18 m gap
  /// one front leg often still touches the near edge (A_prev 0) while the other misses (≈ 40),
  /// the mean stays under 25 and the robot tips forward with no sequence running: seeds 1–10
  /// 8/10 with 15 against 7/10 with 20 and 25 (docs/control.md)].
  double trigger = 15.0;
  /// BJ up = Ā_prev/up_divisor in [−1,1] units [retuned from the [ref] 400 with the trigger].
  double up_divisor = 250.0;
  double down_command = -0.1;        ///< BJ during the bend-down phase [ref]
  double normal_command = -0.05;     ///< BJ normal posture, −0.05·45° ≈ −2° [ref]
  int up_steps = 216;                ///< end of lean-up: 80 [ref] × 2.7
  int down_end_step = 270;           ///< end of bend-down: 100 [ref] × 2.7
  int sequence_steps = 540;          ///< end of the sequence: 200 [ref] × 2.7
  double tc_shift_divisor = 1000.0;  ///< [ref]
  double tc_shift_gain = 1.15;       ///< [ref]
  double tc_shift_max = 0.3;         ///< network units [ref]
  std::array<double, 3> fti_shift_divisor_deg = {15.0, 18.0, 52.0};  ///< front, middle, hind [ref]
  /// Shift of the whole TC stroke (degrees, negative = backward) of the front, middle and hind
  /// legs while the sequence runs [tuned; not in the [ref]]. The middle legs stand back so that
  /// their feet stay behind the centre of mass (≈ 2 cm behind their mounts) while the hind legs
  /// hang over the gap: without it the robot tips backwards into a 0.18 m gap about the middle
  /// feet (seeds 1–10 crossed 1/10; with −20° / −30° / −40°: 6–7 / 7 / 7 of 10 at trigger 25,
  /// 7 / 8 / 6 at trigger 15; front +10°/+20° or hind −10° gain nothing; docs/control.md).
  std::array<double, 3> stroke_shift_deg = {0.0, -30.0, 0.0};

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(drive_cap, trigger, up_divisor, down_command, normal_command, up_steps,
                  down_end_step, sequence_steps, tc_shift_divisor, tc_shift_gain, tc_shift_max,
                  fti_shift_divisor_deg, stroke_shift_deg)
};

/// Phase of the gap sequence.
enum class GapPhase { Idle, LeanUp, BendDown, Normal };

struct GapBackboneState {
  int counter = 0;  ///< steps since the sequence started; 0 = idle
};

/// What the gap control asks this step.
struct GapBackboneOutput {
  double bj_command = 0.0;  ///< BJ target in [−1, 1] units (× 45°)
  GapPhase phase = GapPhase::Idle;
  std::array<double, kLegCount> tc_max_shift{};         ///< network units
  std::array<double, kLegCount> fti_max_shift_deg{};    ///< degrees
  std::array<double, kLegCount> tc_stroke_shift_deg{};  ///< degrees, whole TC range
};

/// Advances the gap sequence from the six legs' integrator states.
GapBackboneOutput gap_backbone_step(const GapBackboneParams& params, GapBackboneState& state,
                                    const std::array<ErrorIntegratorState, kLegCount>& legs);

}  // namespace neurohex::control
