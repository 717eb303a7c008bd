#pragma once
/// @file robot_params.hpp
/// The simulated AMOS-II (SPEC §1, v2 proportions): every physical number of the MuJoCo model.
///
/// Two groups of fields:
///  - **physical** (fixed by SPEC §1 for every experiment: dimensions, masses, joint ranges,
///    torque and speed limits, friction). validate() refuses values above SPEC's limits
///    (torques, speed, friction), so no experiment can make a terrain easier by a stronger robot.
///  - **servo and integration** (ours to tune, SPEC §1: "measured to walk here"): servo gains,
///    joint damping, armature, physics substeps per control step.
///
/// Geometry (body frame of the trunk: x forward, y left, z up, origin at the trunk centre):
/// the trunk box is split at the backbone joint (BJ) into a front and a rear segment; the legs
/// mount on the trunk's side faces at the trunk's centre height. Each leg is a chain
/// shoulder (fixed) → TC → coxa → CTr → femur → FTi → tibia (with the foot at its tip), all
/// segments pointing straight out sideways at zero angles (robot.hpp joint conventions).
#include <array>
#include <string_view>

#include "neurohex/core/units.hpp"

namespace neurohex::sim {

using neurohex::deg_to_rad;  // core/units.hpp
using neurohex::rad_to_deg;

/// A closed joint range in degrees.
struct RangeDeg {
  double lo = 0.0;
  double hi = 0.0;
  template <class V>
  void visit_fields(V& v) {
    v("lo_deg", lo);
    v("hi_deg", hi);
  }
};

/// All the numbers of the robot model. Defaults = SPEC §1 [ref] unless marked "tuned".
struct RobotParams {
  // ---- trunk (SPEC §1) ----
  double trunk_length_m = 0.43;    ///< whole trunk box length (x)
  double trunk_width_m = 0.07;     ///< trunk box width (y)
  double trunk_height_m = 0.065;   ///< trunk box height (z)
  double front_length_m = 0.12;    ///< front segment length; the rear segment is the rest
  double front_mass_kg = 0.84;     ///< front segment mass
  double rear_mass_kg = 2.16;      ///< rear segment mass
  double bj_normal_deg = -2.0;     ///< BJ posture in normal walking (SPEC §1)
  RangeDeg bj_range{-45.0, 45.0};  ///< BJ range (SPEC §1)
  // ---- leg mounts (x from the trunk centre; y = ± mount_y) ----
  double mount_x_front_m = 0.175;
  double mount_x_middle_m = 0.025;
  double mount_x_hind_m = -0.165;
  double mount_y_m = 0.035;
  // ---- leg segments (SPEC §1) ----
  double shoulder_length_m = 0.045;  ///< fixed, from the mount to the TC axis
  double coxa_length_m = 0.035;      ///< TC axis → CTr axis
  double femur_length_m = 0.060;     ///< CTr axis → FTi axis
  double tibia_length_m = 0.115;     ///< FTi axis → foot tip (includes the foot)
  double segment_mass_kg = 0.19;     ///< shoulder, coxa, femur and tibia each
  double foot_mass_kg = 0.04;
  double segment_radius_m = 0.008;  ///< capsule radius of the leg segments [choose]
  double foot_radius_m = 0.01;      ///< foot sphere radius [choose]
  // ---- joint ranges (SPEC §1) ----
  RangeDeg tc_range{-70.0, 70.0};         ///< front and hind legs
  RangeDeg tc_range_middle{-60.0, 60.0};  ///< middle legs
  RangeDeg ctr_range{-75.0, 75.0};
  RangeDeg fti_range{-130.0, -20.0};
  // ---- actuators (SPEC §1: upper limits) ----
  double leg_torque_limit_nm = 26.8;
  double bj_torque_limit_nm = 80.3;
  double max_joint_speed_rad_s = 10.5;  ///< enforced by rate-limiting each servo target
  // ---- contact (SPEC §1: μ ≤ 1.0) ----
  double foot_friction = 1.0;
  // ---- servos and integration (tuned; SPEC §1 "measured to walk here") ----
  /// Position gain of the leg servos. SPEC §1 measured 40; retuned to 25 (docs/sim.md: the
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
  /// Throws InputError naming the key and range for a bad or SPEC-exceeding value.
  void validate(std::string_view where) const;

  template <class V>
  void visit_fields(V& v) {
    v("trunk_length_m", trunk_length_m);
    v("trunk_width_m", trunk_width_m);
    v("trunk_height_m", trunk_height_m);
    v("front_length_m", front_length_m);
    v("front_mass_kg", front_mass_kg);
    v("rear_mass_kg", rear_mass_kg);
    v("bj_normal_deg", bj_normal_deg);
    v("bj_range", bj_range);
    v("mount_x_front_m", mount_x_front_m);
    v("mount_x_middle_m", mount_x_middle_m);
    v("mount_x_hind_m", mount_x_hind_m);
    v("mount_y_m", mount_y_m);
    v("shoulder_length_m", shoulder_length_m);
    v("coxa_length_m", coxa_length_m);
    v("femur_length_m", femur_length_m);
    v("tibia_length_m", tibia_length_m);
    v("segment_mass_kg", segment_mass_kg);
    v("foot_mass_kg", foot_mass_kg);
    v("segment_radius_m", segment_radius_m);
    v("foot_radius_m", foot_radius_m);
    v("tc_range", tc_range);
    v("tc_range_middle", tc_range_middle);
    v("ctr_range", ctr_range);
    v("fti_range", fti_range);
    v("leg_torque_limit_nm", leg_torque_limit_nm);
    v("bj_torque_limit_nm", bj_torque_limit_nm);
    v("max_joint_speed_rad_s", max_joint_speed_rad_s);
    v("foot_friction", foot_friction);
    v("leg_kp_nm_per_rad", leg_kp_nm_per_rad);
    v("bj_kp_nm_per_rad", bj_kp_nm_per_rad);
    v("joint_damping", joint_damping);
    v("joint_armature", joint_armature);
    v("substeps", substeps);
  }
};

/// SPEC §1 upper limits that validate() enforces.
inline constexpr double kSpecLegTorqueLimitNm = 26.8;
inline constexpr double kSpecBjTorqueLimitNm = 80.3;
inline constexpr double kSpecMaxJointSpeedRadS = 10.5;
inline constexpr double kSpecMaxFriction = 1.0;

}  // namespace neurohex::sim
