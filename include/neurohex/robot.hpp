#pragma once
/// @file robot.hpp
/// The shared vocabulary of every layer: legs, joints, the sensor frame the controller reads
/// and the motor command it writes. Nothing here knows whether the robot is simulated.
///
/// ## Joint conventions (model.md §2.7, measured to walk; one place for the whole project)
/// Angles are in radians in the robot's joint frame. Axes are mirrored left/right, so an angle
/// means the same on both sides. Zero pose: every leg segment points straight out sideways,
/// horizontal.
/// - **TC** (thoraco-coxal, about the vertical axis): + = foot forward (protraction),
///   0 = leg sideways.
/// - **CTr** (coxa-trochanteral, elevation): + = femur raised above horizontal.
///   Stance ≈ +45°, top of swing ≈ +75°.
/// - **FTi** (femur-tibia): angle of the tibia relative to the femur, negative = flexed
///   downward; −90° = tibia square to the femur; walking range ≈ −130°…−120°.
/// - **BJ** (backbone pitch between the front and the rear body segment): + = front segment
///   tilted up; normal posture ≈ −2°.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "neurohex/core/fields.hpp"

#include "neurohex/core/fields.hpp"

namespace neurohex {

/// Legs in the project's canonical order: right front, middle, hind, then left.
enum class Leg : int { R1 = 0, R2, R3, L1, L2, L3 };
/// The three joints of one leg.
enum class LegJoint : int { TC = 0, CTr, FTi };

inline constexpr int kLegCount = 6;
inline constexpr int kJointsPerLeg = 3;
/// Index of the backbone joint in joint arrays (after the 18 leg joints).
inline constexpr int kBackboneJoint = kLegCount * kJointsPerLeg;
/// All actuated joints: 6 legs × 3 + BJ.
inline constexpr int kJointCount = kBackboneJoint + 1;
/// Front range sensors (left, right).
inline constexpr int kRangeSensorCount = 2;

inline constexpr std::array<Leg, kLegCount> kAllLegs = {Leg::R1, Leg::R2, Leg::R3,
                                                        Leg::L1, Leg::L2, Leg::L3};

/// Index of a leg joint in a joint array: leg-major, TC CTr FTi.
constexpr int joint_index(Leg leg, LegJoint joint) {
  return static_cast<int>(leg) * kJointsPerLeg + static_cast<int>(joint);
}
constexpr int leg_index(Leg leg) {
  return static_cast<int>(leg);
}
constexpr bool is_left(Leg leg) {
  return static_cast<int>(leg) >= 3;
}
/// 0 = front, 1 = middle, 2 = hind.
constexpr int leg_position(Leg leg) {
  return static_cast<int>(leg) % 3;
}
constexpr bool is_front(Leg leg) {
  return leg_position(leg) == 0;
}
constexpr bool is_middle(Leg leg) {
  return leg_position(leg) == 1;
}
constexpr bool is_hind(Leg leg) {
  return leg_position(leg) == 2;
}

/// "R1" … "L3".
std::string_view leg_name(Leg leg);
/// "TC", "CTr", "FTi".
std::string_view leg_joint_name(LegJoint joint);
/// "R1.TC" … "L3.FTi", "BJ" for index kBackboneJoint.
std::string joint_name(int index);
/// The inverse of leg_name; returns false for an unknown name.
bool parse_leg(std::string_view name, Leg& leg);

/// The robot's joint limits in degrees, {min, max}: the simulated robot's joints have these
/// ranges (`world.robot.joint_limits`) and the controller clips its targets to them
/// (`agent.cpg.joints.limits`). One type, one shape, for both (docs/model.md, the robot).
struct JointLimits {
  std::array<double, 2> tc_deg{-70.0, 70.0};         ///< front and hind TC
  std::array<double, 2> tc_middle_deg{-60.0, 60.0};  ///< middle TC
  std::array<double, 2> ctr_deg{-75.0, 75.0};
  std::array<double, 2> fti_deg{-130.0, -20.0};
  std::array<double, 2> bj_deg{-45.0, 45.0};

  /// The range of joint `index` (a leg joint, or kBackboneJoint).
  const std::array<double, 2>& of_joint(int index) const;
  /// Throws InputError naming `where` and the key: each range within its joint's mechanical
  /// bound (TC, CTr, BJ ±90°, FTi ±180°) and at least 0.1° wide.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(tc_deg, tc_middle_deg, ctr_deg, fti_deg, bj_deg)
};

/// What the controller reads each control step.
struct SensorFrame {
  double time_s = 0.0;                                ///< simulated time since reset
  std::array<double, kJointCount> joint_angle_rad{};  ///< measured joint angles
  /// Foot contact f = min(1, F / F_ref), F_ref = m·g/6: ≈ 1 supporting, 0 in the air.
  std::array<double, kLegCount> foot_contact{};
  /// Front range signals (left, right): max(0, (range − distance)/range); 0 = nothing seen.
  std::array<double, kRangeSensorCount> range{};
  double roll_rad = 0.0;   ///< body (rear segment) roll
  double pitch_rad = 0.0;  ///< body (rear segment) pitch, + = nose up
  double yaw_rad = 0.0;    ///< body (rear segment) heading about world z
};

/// What the controller writes each control step: one position target per joint.
struct MotorCommand {
  std::array<double, kJointCount> target_rad{};
};

/// The control rate of the real AMOS-II and of this project (docs/model.md: one step = 1/27 s).
inline constexpr double kControlRateHz = 27.0;
inline constexpr double kControlStepS = 1.0 / kControlRateHz;

}  // namespace neurohex
