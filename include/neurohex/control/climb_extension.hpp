#pragma once
/// @file climb_extension.hpp
/// Hind-leg extension while climbing (not in the paper; docs/model.md §5.2, docs/results.md
/// "The climbing leg extension").
///
/// Climbing a box as high as a leg is long, the body pitches 30–50° nose-up with the front legs
/// on top and the hind feet tucked under the rear; a slip of a few centimetres then tips it over
/// backwards. While the body (the rear segment) pitches nose-up, the hind legs stand taller and
/// further back, which moves their feet behind the rear and widens the base against that tip:
///
///     s = clip((|pitch| − pitch_deg[0]) / (pitch_deg[1] − pitch_deg[0]), 0, 1)
///     CTr stance end += s·ctr_deg,  FTi range += s·fti_deg,  TC range += s·tc_deg
///
/// per leg position (front, middle, hind), with the `nose_up` shifts while the body pitches
/// nose-up and the `nose_down` ones (none by default) while it pitches nose-down. CTr < 0
/// depresses the leg in stance (its swing is unchanged), FTi > 0 extends the tibia, TC < 0 moves
/// the stroke back. It is a reflex of the climbing behaviour: it acts in the gaits whose backbone
/// mode is `climb` (wave) and is off in the no_reflexes and pure-CPG ablations.
#include <array>
#include <string_view>

#include "neurohex/core/fields.hpp"
#include "neurohex/cpg/joint_mapping.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::control {

/// The shifts at full extension, front / middle / hind, degrees.
struct ExtensionShifts {
  std::array<double, 3> ctr_deg{};
  std::array<double, 3> fti_deg{};
  std::array<double, 3> tc_deg{};

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(ctr_deg, fti_deg, tc_deg)
};

struct ClimbExtensionParams {
  bool enabled = true;
  /// |pitch| (deg) where the extension starts and where it is full [choose: the wave gait
  /// pitches within ±3° on flat ground and up to 20–22° on the default 6 cm stairs (seeds 1, 2),
  /// 30–50° climbing a 0.175 m box].
  std::array<double, 2> pitch_deg = {20.0, 40.0};
  /// Nose up: the hind legs stand taller and further back [measured: obstacle seeds 1–20,
  /// docs/results.md "The climbing leg extension"].
  ExtensionShifts nose_up{{0.0, 0.0, -20.0}, {0.0, 0.0, 20.0}, {0.0, 0.0, -15.0}};
  /// Nose down (stepping off the far side): none by default. The front legs standing taller and
  /// further forward (CTr −20°, FTi +20°, TC +15°) climbed the obstacle about as often (seeds
  /// 1–20) but cost the mixed course: wave 6/10 and --gait auto 9/10 against 8/10 and 10/10
  /// without them (docs/results.md, "The climbing leg extension").
  ExtensionShifts nose_down{};

  /// Throws InputError naming `where` and the key.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(enabled, pitch_deg, nose_up, nose_down)
};

/// s ∈ [−1, 1] for the body pitch: > 0 nose up, < 0 nose down (0 when disabled or the pitch is
/// not finite).
double climb_extension_level(const ClimbExtensionParams& params, double pitch_deg);

/// Adds the extension of level `s` to the offsets of `leg`; true if it moved any joint.
bool apply_climb_extension(const ClimbExtensionParams& params, double s, Leg leg,
                           cpg::LegOffsets& offsets);

}  // namespace neurohex::control
