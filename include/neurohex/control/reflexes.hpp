#pragma once
/// @file reflexes.hpp
/// Searching and elevation reflexes of model.md §4, per leg, from the drives of
/// error_integrator.hpp:
/// - **Searching** (stance, lost ground): depress the leg and extend the tibia by
///   off_CTr = (A_prev/100)·A·(115/230)° and off_FTi = (A_prev/100)·A·(110/230)°
///   (hind legs divide by 270 instead of 230). A leg searches only when the previous stance
///   also lacked ground (A_prev > 0): one short slip does not move it.
/// - **Elevation** (swing, hit something): when E > E_trigger the leg is lifted to the top of
///   its CTr range, the tibia goes to a fixed extension and TC is held, to step over the object.
#include <string>
#include <string_view>

#include "neurohex/control/error_integrator.hpp"
#include "neurohex/core/fields.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::control {

/// Constants of model.md §4 (defaults are the [ref] values).
struct ReflexParams {
  double drive_scale = 100.0;           ///< A_prev/100 [ref]
  double ctr_gain_deg = 115.0;          ///< numerator of the CTr offset [ref]
  double fti_gain_deg = 110.0;          ///< numerator of the FTi offset [ref]
  double divisor_front_middle = 230.0;  ///< [ref]
  double divisor_hind = 270.0;          ///< [ref]
  double max_ctr_offset_deg = 60.0;     ///< cap of the depression [choose: joint range 75°]
  double max_fti_offset_deg = 60.0;     ///< cap of the extension [choose]
  double elevation_trigger = 0.7;       ///< E above which the leg elevates [ref]
  bool searching = true;                ///< searching reflex on
  bool elevation = true;                ///< elevation reflex on

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(drive_scale, ctr_gain_deg, fti_gain_deg, divisor_front_middle, divisor_hind,
                  max_ctr_offset_deg, max_fti_offset_deg, elevation_trigger, searching, elevation)
};

/// What the reflexes ask of one leg this step.
struct LegReflex {
  double ctr_offset_deg = 0.0;  ///< added to the CTr walking range (− = depress)
  double fti_offset_deg = 0.0;  ///< added to the FTi walking range (+ = extend)
  bool elevate = false;         ///< lift the leg over an obstacle, hold TC
  bool searching = false;       ///< the searching reflex is acting
};

/// The reflex output of one leg from its integrator state.
LegReflex leg_reflex(const ReflexParams& params, Leg leg, const ErrorIntegratorState& drives);

}  // namespace neurohex::control
