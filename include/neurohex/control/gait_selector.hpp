#pragma once
/// @file gait_selector.hpp
/// The behaviour selector of `--gait auto`: picks the gait (the CPG's MI) and with it the
/// backbone mode from what the controller itself senses, every control step:
///
///  - **climb** (wave gait, climbing backbone): something is seen ahead (either range signal
///    ≥ `range_enter` for `confirm_steps` steps in a row, the body not nose-down by more than
///    `pitch_level_deg` and no leg's A_prev ≥ `gap_enter`: from firm ground), or the body
///    pitches nose-up by more than `pitch_enter_deg`. It ends when nothing has been seen (range <
///    `range_exit`) and the body has been level (|pitch| < `pitch_level_deg`) for
///    `climb_hold_steps` steps.
///  - **gap** (caterpillar gait, gap backbone): both front legs lose ground in stance (R1's and
///    L1's stance drives A_prev ≥ `gap_enter`) while the body pitches nose-down by more than
///    `gap_pitch_deg` (the front sinks into the edge; on uneven ground legs lose ground too,
///    but the body stays nearly level). Entered from cruise only (a step down behind an
///    obstacle happens in the climb mode). It ends after `gap_hold_steps` steps in which every
///    leg's A_prev stayed below `quiet_drive`.
///  - **cruise** (caterpillar, with the backbone control the controller pairs with it: gap,
///    acting only when the front legs lose ground): everything else, and where a mode ends.
///
/// Hysteresis: a mode is entered only after its condition held `confirm_steps` steps, and left
/// only after the quiet condition held its hold time, so one noisy step never flips the gait.
/// Gait changes go through the CPG's MI (Controller::set_gait), the CPG is not reset. Nothing
/// accumulates during the controller's warm-up (the drives are 0 then), but the range and
/// attitude rules act from the first step.
///
/// The selector never reads the course, the position or the time: only GaitSelectorInput.
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "neurohex/control/controller.hpp"
#include "neurohex/core/fields.hpp"
#include "neurohex/cpg/gait.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::control {

/// What the selector chooses.
enum class Behaviour { Cruise, Gap, Climb };
std::span<const std::pair<Behaviour, std::string_view>> enum_names(Behaviour);
std::string_view behaviour_name(Behaviour b);

/// Thresholds and hold times [choose: measured on the course presets, docs/course.md].
struct GaitSelectorParams {
  /// Flat and uneven ground [measured: the fastest trained gait there, 0.063 m/s against
  /// tetrapod's 0.040 and wave's 0.04 (docs/results.md, gaits); the courses: docs/course.md].
  cpg::Gait cruise_gait = cpg::Gait::Caterpillar;
  cpg::Gait gap_gait = cpg::Gait::Caterpillar;  ///< model.md §5.1: gaps
  cpg::Gait climb_gait = cpg::Gait::Wave;       ///< model.md §5.2: obstacles and stairs
  double range_enter = 0.3;  ///< range signal that means "a riser ahead" (0.28 m away)
  /// Below this nothing is seen [measured: on flat ground the rays, dipping with the body's
  /// stride pitch, read up to 0.06–0.09 (hills, wave, seed 2); 0.05 never let climbing end].
  double range_exit = 0.15;
  double pitch_enter_deg = 8.0;  ///< nose-up body pitch that means climbing
  double pitch_level_deg = 4.0;  ///< |pitch| below this is level
  /// Both front legs' A_prev that means a leg lost the ground (the gap backbone's trigger when
  /// the selector was tuned; that trigger is 15 now, on the two front legs' mean).
  double gap_enter = 25.0;
  /// Nose-down pitch that, with both front legs losing ground, means a gap [measured: the body
  /// pitched 10–20° nose-down as the front legs reached the 0.15 m gap; on uneven ground
  /// (±3 and ±4 cm, tetrapod, seeds 1–3) never more than 5.3°].
  double gap_pitch_deg = 8.0;
  double quiet_drive = 10.0;   ///< every leg's A_prev below this = firm ground
  int confirm_steps = 5;       ///< a condition must hold this long to switch (0.19 s)
  int climb_hold_steps = 270;  ///< level and nothing seen this long ends climbing (10 s)
  int gap_hold_steps = 540;    ///< quiet legs this long end the gap mode (20 s)

  void validate(const std::string& where) const;

  NEUROHEX_FIELDS(cruise_gait, gap_gait, climb_gait, range_enter, range_exit, pitch_enter_deg,
                  pitch_level_deg, gap_enter, gap_pitch_deg, quiet_drive, confirm_steps,
                  climb_hold_steps, gap_hold_steps)
};

/// What the selector reads: the controller's senses of one step.
struct GaitSelectorInput {
  std::array<double, kRangeSensorCount> range{};  ///< range signals (left, right)
  double pitch_rad = 0.0;                         ///< body pitch, + = nose up
  std::array<double, kLegCount> drive_prev{};     ///< A_prev per leg (error integrators)
  std::array<double, kLegCount> elevation{};      ///< E per leg
};

/// Which signal caused a change (for the summary's gait_changes).
enum class SelectorCause { None, Range, Pitch, FrontDrive, Quiet };
std::string_view cause_name(SelectorCause c);

/// The selector's memory.
struct GaitSelectorState {
  Behaviour behaviour = Behaviour::Cruise;
  int enter_climb_count = 0;  ///< consecutive steps the climb condition held
  int enter_gap_count = 0;    ///< consecutive steps the gap condition held
  int quiet_count = 0;        ///< consecutive steps the current mode's end condition held
};

/// One step's decision.
struct GaitSelectorOutput {
  Behaviour behaviour = Behaviour::Cruise;
  cpg::Gait gait = cpg::Gait::Tetrapod;
  BackboneMode backbone = BackboneMode::None;  ///< the behaviour's backbone mode
  bool changed = false;
  SelectorCause cause = SelectorCause::None;
};

/// The gait of a behaviour.
cpg::Gait behaviour_gait(const GaitSelectorParams& params, Behaviour b);

/// Advances the selector one control step. Allocates nothing.
GaitSelectorOutput gait_selector_step(const GaitSelectorParams& params, GaitSelectorState& state,
                                      const GaitSelectorInput& input);

/// The selector's input from a sensor frame and the controller's telemetry of the same step.
GaitSelectorInput selector_input(const SensorFrame& frame, const ControllerTelemetry& telemetry);

}  // namespace neurohex::control
