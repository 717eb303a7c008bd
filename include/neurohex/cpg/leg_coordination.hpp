#pragma once
/// @file leg_coordination.hpp
/// Delay-line leg coordination and the stance clamp (model.md §2.2, §2.6, [ref]). The premotor
/// signals of R3 are pushed into five delay lines; each leg reads its TC, CTr and FTi signals at
/// its own delays. The gait emerges from these fixed delays read against the period set by MI.
///
/// Default delays (steps; left legs add τ_L = 48):
///
///     leg   TC   CTr   FTi
///     R3     0     0     0   (FTi_fh  × 1.5)
///     R2    16    17    15   (FTi_mid × −1.2)
///     R1    32    34    32   (FTi_fh  × −1.5)
///     L3    48    48    48   … same signals and scales as the right leg of the same position
///     L2    64    65    63
///     L1    80    82    80
///
/// Right legs read TC_right, left legs TC_left. FTi is further multiplied by (−I4) on the right
/// and (−I3) on the left (= 1 walking straight).
///
/// **Stance clamp / stance flag**: a leg is in *swing* while its delayed CTr signal is rising
/// (it rose by more than `swing_rise_threshold` since the previous step), otherwise in *stance*
/// (falling or flat). In stance the CTr signal is forced to `stance_ctr` (−1, leg down). The
/// clamped CTr signal is the leg's **efference copy** (input of its forward model, model.md §3).
#include <array>
#include <string_view>

#include "neurohex/core/fields.hpp"
#include "neurohex/cpg/delay_line.hpp"
#include "neurohex/cpg/premotor.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::cpg {

/// Delays per leg (order R1 R2 R3 L1 L2 L3) and joint, and the FTi scalings.
struct LegCoordinationParams {
  std::array<int, kLegCount> tc_delay{32, 16, 0, 80, 64, 48};   ///< model.md §2.6 table
  std::array<int, kLegCount> ctr_delay{34, 17, 0, 82, 65, 48};  ///< model.md §2.6 table
  std::array<int, kLegCount> fti_delay{32, 15, 0, 80, 63, 48};  ///< model.md §2.6 table
  /// Scale of the FTi signal per leg position (front, middle, hind): model.md §2.6 ×(−1.5),
  /// ×(−1.2), ×1.5. Front and hind read FTi_fh, middle FTi_mid.
  std::array<double, 3> fti_scale{-1.5, -1.2, 1.5};
  /// Extra delay added to every TC line (steps). model.md §2.7: 2–3 steps give a clean swing (the
  /// leg lifts before it swings forward). Default 0 = [ref] timing.
  int tc_extra_delay = 0;
  /// A rise of the delayed CTr signal larger than this (network units per step) is swing.
  /// 0 = any rise [ref: falling test of model.md §2.6].
  double swing_rise_threshold = 0.0;
  double stance_ctr = -1.0;  ///< CTr signal forced in stance (model.md §2.6: −1, leg down)

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(tc_delay, ctr_delay, fti_delay, fti_scale, tc_extra_delay, swing_rise_threshold,
                  stance_ctr)
};

/// The network-unit signals of one leg after the delay lines and the stance clamp.
struct LegSignals {
  double tc = 0.0;             ///< TC signal (network units, before clipping)
  double ctr = 0.0;            ///< clamped CTr signal = the efference copy
  double ctr_unclamped = 0.0;  ///< delayed CTr signal before the clamp
  double fti = 0.0;            ///< FTi signal incl. scaling and steering (may reach ±1.5)
  bool stance = true;          ///< stance (CTr signal not rising) or swing
};

/// Delay lines of the five premotor signals plus each leg's previous delayed CTr value.
struct LegCoordinationState {
  DelayLine<> tc_right, tc_left, ctr, fti_front_hind, fti_middle;
  std::array<double, kLegCount> previous_ctr{};
};

/// Pushes this step's premotor signals and returns every leg's signals. `steer_left` = I3,
/// `steer_right` = I4 (FTi × (−I)).
std::array<LegSignals, kLegCount> coordinate_legs(const LegCoordinationParams& params,
                                                  const PremotorSignals& premotor,
                                                  double steer_left, double steer_right,
                                                  LegCoordinationState& state);

}  // namespace neurohex::cpg
