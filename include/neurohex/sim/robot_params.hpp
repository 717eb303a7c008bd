#pragma once
/// @file robot_params.hpp
/// The simulated AMOS-II (model.md §1, v2 proportions): every physical number of the MuJoCo model.
///
/// Two groups of fields:
///  - **physical** (fixed by model.md §1 for every experiment: dimensions, masses, joint ranges,
///    torque and speed limits, friction). validate() refuses values above the model's limits
///    (torques, speed, friction), so no experiment can make a terrain easier by a stronger robot.
///  - **servo and integration** (ours to tune, model.md §1: "measured to walk here"): servo gains,
///    joint damping, armature, physics substeps per control step.
///
/// Geometry (body frame of the trunk: x forward, y left, z up, origin at the trunk centre):
/// the trunk box is split at the backbone joint (BJ) into a front and a rear segment; the legs
/// mount on the trunk's side faces at the trunk's centre height. Each leg is a chain
/// shoulder (fixed) → TC → coxa → CTr → femur → FTi → tibia (with the foot at its tip), all
/// segments pointing straight out sideways at zero angles (robot.hpp joint conventions).
#include <array>
#include <span>
#include <string_view>

#include "neurohex/core/config.hpp"
#include "neurohex/core/fields.hpp"
#include "neurohex/core/units.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::sim {

using neurohex::deg_to_rad;  // core/units.hpp
using neurohex::rad_to_deg;

/// All the numbers of the robot model. Defaults = model.md §1 [ref] unless marked "tuned".
struct RobotParams {
  // ---- trunk (model.md §1) ----
  double trunk_length_m = 0.43;   ///< whole trunk box length (x)
  double trunk_width_m = 0.07;    ///< trunk box width (y)
  double trunk_height_m = 0.065;  ///< trunk box height (z)
  double front_length_m = 0.12;   ///< front segment length; the rear segment is the rest
  double front_mass_kg = 0.84;    ///< front segment mass
  double rear_mass_kg = 2.16;     ///< rear segment mass
  double bj_normal_deg = -2.0;    ///< BJ posture in normal walking (model.md §1)
  // ---- leg mounts (x from the trunk centre; y = ± mount_y) ----
  double mount_x_front_m = 0.175;
  double mount_x_middle_m = 0.025;
  double mount_x_hind_m = -0.165;
  double mount_y_m = 0.035;
  // ---- leg segments (model.md §1) ----
  double shoulder_length_m = 0.045;  ///< fixed, from the mount to the TC axis
  double coxa_length_m = 0.035;      ///< TC axis → CTr axis
  double femur_length_m = 0.060;     ///< CTr axis → FTi axis
  double tibia_length_m = 0.115;     ///< FTi axis → foot tip (includes the foot)
  double segment_mass_kg = 0.19;     ///< shoulder, coxa, femur and tibia each
  double foot_mass_kg = 0.04;
  double segment_radius_m = 0.008;  ///< capsule radius of the leg segments [choose]
  double foot_radius_m = 0.01;      ///< foot sphere radius [choose]
  // ---- joint ranges (model.md §1; robot.hpp: the controller's limits have the same shape) ----
  JointLimits joint_limits;
  // ---- actuators (model.md §1: upper limits) ----
  double leg_torque_limit_nm = 26.8;
  double bj_torque_limit_nm = 80.3;
  double max_joint_speed_rad_s = 10.5;  ///< enforced by rate-limiting each servo target
  // ---- contact (model.md §1: μ ≤ 1.0) ----
  double foot_friction = 1.0;
  // ---- servos and integration (tuned; model.md §1 "measured to walk here") ----
  /// Position gain of the leg servos. model.md §1 measured 40; retuned to 25 (docs/sim.md: the
  /// foot signal then follows the stance flag on 87–90 % instead of 81–87 % of steps).
  double leg_kp_nm_per_rad = 25.0;
  double bj_kp_nm_per_rad = 100.0;  ///< position gain of the BJ servo
  double joint_damping = 0.5;       ///< N·m·s/rad on every joint
  double joint_armature = 0.005;    ///< kg·m² on every joint
  int substeps = 20;                ///< physics steps per control step: dt = (1/27 s) / substeps

  /// Physics timestep in seconds (an integer fraction of the control step).
  double timestep_s() const;
  /// Total mass of the robot (trunk + 6 legs of 4 segments and a foot).
  double total_mass_kg() const;
  /// Throws InputError naming the key and range for a bad or out-of-limit value.
  void validate(std::string_view where) const;
  /// Keys of earlier versions and what replaced them (named in the error for such a key).
  static std::span<const RetiredKey> retired_keys();

  NEUROHEX_FIELDS(trunk_length_m, trunk_width_m, trunk_height_m, front_length_m, front_mass_kg,
                  rear_mass_kg, bj_normal_deg, mount_x_front_m, mount_x_middle_m, mount_x_hind_m,
                  mount_y_m, shoulder_length_m, coxa_length_m, femur_length_m, tibia_length_m,
                  segment_mass_kg, foot_mass_kg, segment_radius_m, foot_radius_m, joint_limits,
                  leg_torque_limit_nm, bj_torque_limit_nm, max_joint_speed_rad_s, foot_friction,
                  leg_kp_nm_per_rad, bj_kp_nm_per_rad, joint_damping, joint_armature, substeps)
};

/// model.md §1 upper limits that validate() enforces.
inline constexpr double kSpecLegTorqueLimitNm = 26.8;
inline constexpr double kSpecBjTorqueLimitNm = 80.3;
inline constexpr double kSpecMaxJointSpeedRadS = 10.5;
inline constexpr double kSpecMaxFriction = 1.0;

}  // namespace neurohex::sim
