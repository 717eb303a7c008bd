#pragma once
/// @file joint_mapping.hpp
/// From network signals to joint targets (model.md §2.7, [ref]): each signal is clipped to its
/// network range, then mapped linearly onto the joint's walking range; network minimum → the
/// *first* value of the range, network maximum → the *second*. Walking ranges (degrees):
///
///     joint  front        middle       hind
///     TC     0…50         −30…20       −60…−10     (network [−0.91, 0.91])
///     CTr    45…75        45…75        45…75       (network [−1, 0.96]; 45° = stance)
///     FTi    −130…−120    −130…−120    −130…−120   (network [−1, 1])
///
/// The stance posture (shared by the full system and every ablation) and the per-leg offsets of
/// the reflexes (searching, elevation, gap crossing; control layer) shift these ranges. Every
/// final target is clipped to the robot's joint limits (model.md §1). Joint sign conventions are
/// those of robot.hpp; left and right legs use the same numbers (mirrored axes).
/// BJ: network units [−1, 1] ↦ ±45°; normal walking holds −0.05 (≈ −2°).
#include <array>
#include <optional>
#include <string_view>

#include "neurohex/core/fields.hpp"
#include "neurohex/cpg/leg_coordination.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::cpg {

/// Walking ranges of the three joints of one leg position, degrees: {network min, network max}.
struct LegRanges {
  std::array<double, 2> tc_deg{0.0, 0.0};
  std::array<double, 2> ctr_deg{45.0, 75.0};
  std::array<double, 2> fti_deg{-130.0, -120.0};

  NEUROHEX_FIELDS(tc_deg, ctr_deg, fti_deg)
};

/// The walking ranges of model.md §2.7 ([ref]).
struct WalkingRanges {
  LegRanges front{{0.0, 50.0}, {45.0, 75.0}, {-130.0, -120.0}};
  LegRanges middle{{-30.0, 20.0}, {45.0, 75.0}, {-130.0, -120.0}};
  LegRanges hind{{-60.0, -10.0}, {45.0, 75.0}, {-130.0, -120.0}};

  /// Ranges of a leg position: 0 front, 1 middle, 2 hind (robot.hpp leg_position).
  const LegRanges& at(int position) const;

  NEUROHEX_FIELDS(front, middle, hind)
};

/// Stance posture: offsets (degrees) added to the CTr and FTi walking ranges of every leg,
/// {at network min, at network max}. Default 0 = the [ref] posture (belly ≈ 3.7 cm high).
/// model.md §2.7 measured a higher stance (CTr stance 20° instead of 45°, FTi −105…−95°) that lifts
/// the belly to ≈ 5.8 cm: StancePosture::high().
struct StancePosture {
  std::array<double, 2> ctr_offset_deg{0.0, 0.0};
  std::array<double, 2> fti_offset_deg{0.0, 0.0};

  /// The higher stance of model.md §2.7: CTr {−25, 0}, FTi {+25, +25}.
  static StancePosture high();

  NEUROHEX_FIELDS(ctr_offset_deg, fti_offset_deg)
};

/// Joint limits of the robot (robot.hpp): targets are clipped to them.
using JointLimits = neurohex::JointLimits;

/// Everything the mapping needs; defaults = model.md §1, §2.7.
struct JointMapParams {
  WalkingRanges ranges;
  StancePosture posture;
  JointLimits limits;
  std::array<double, 2> tc_network{-0.91, 0.91};  ///< model.md §2.7
  std::array<double, 2> ctr_network{-1.0, 0.96};  ///< model.md §2.7
  std::array<double, 2> fti_network{-1.0, 1.0};   ///< model.md §2.7
  double bj_normal = -0.05;    ///< BJ command in normal walking, network units (model.md §2.7)
  double bj_range_deg = 45.0;  ///< BJ network ±1 ↦ ±45° (model.md §2.7)
  double elevation_fti = 0.8;  ///< FTi signal while a leg elevates, network units (model.md §4)

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(ranges, posture, limits, tc_network, ctr_network, fti_network, bj_normal,
                  bj_range_deg, elevation_fti)
};

/// What the reflexes of the control layer add to one leg each step. Shifts are in degrees, in
/// the joint conventions of robot.hpp, per joint (index = LegJoint: TC, CTr, FTi):
/// `min_shift_deg` moves the angle that the network minimum maps to, `max_shift_deg` the angle
/// of the network maximum. Examples (model.md §4, §5.1):
/// - searching (stance): shift(CTr, −off_CTr) depresses, shift(FTi, +off_FTi) extends;
/// - gap crossing: max_shift_deg[TC] += …, max_shift_deg[FTi] += … (front legs forward, extended).
struct LegOffsets {
  std::array<double, kJointsPerLeg> min_shift_deg{};
  std::array<double, kJointsPerLeg> max_shift_deg{};
  /// Elevation reflex: CTr signal to the top of its network range, FTi to elevation_fti.
  bool elevate = false;
  /// Hold the TC target at its value of the previous step (elevation reflex).
  bool hold_tc = false;

  /// Shifts the whole walking range of one joint by `deg`.
  void shift(LegJoint joint, double deg) {
    min_shift_deg[static_cast<std::size_t>(joint)] += deg;
    max_shift_deg[static_cast<std::size_t>(joint)] += deg;
  }
};

/// Linear map of a signal, clipped to `network`, onto {first, second} (degrees → radians).
double map_signal_rad(double signal, const std::array<double, 2>& network, double first_deg,
                      double second_deg);

/// Joint targets (radians) of all 19 joints. `previous` holds last step's targets (for
/// hold_tc). `bj_command` (network units [−1, 1]) overrides the normal posture when present.
MotorCommand map_to_joints(const JointMapParams& params,
                           const std::array<LegSignals, kLegCount>& legs,
                           const std::array<LegOffsets, kLegCount>& offsets,
                           std::optional<double> bj_command, const MotorCommand& previous);

}  // namespace neurohex::cpg
