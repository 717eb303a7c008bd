#pragma once
/// @file faults.hpp
/// Fault injection in the simulated robot: broken sensors and a servo that stops
/// following, to test that the controller notices them and never emits NaN or an out-of-range
/// command. Config key `world.faults`; every fault is off by default.
///
/// @code
///   world:
///     faults:
///       foot:   {legs: [R1], mode: stuck, value: 0.0, from_s: 5}   # stuck | nan | inf
///       joint_sensor: {legs: [L2], joint: CTr, mode: nan, from_s: 2}
///       range:  {sides: [left], mode: stuck, value: 1.0, from_s: 0} # "always an obstacle"
///       joint_stuck: {legs: [R3], joint: FTi, from_s: 3}            # servo holds its angle
/// @endcode
///
/// A sensor fault replaces what the sensor reports (after noise), from `from_s` on; the physics
/// is untouched. A stuck joint's servo keeps the angle the joint had when the fault began,
/// whatever the controller commands.
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "neurohex/core/fields.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::sim {

/// What a broken sensor reports.
enum class SensorFaultMode { None, Stuck, NaN, Inf };
std::span<const std::pair<SensorFaultMode, std::string_view>> enum_names(SensorFaultMode);

/// Foot touch sensors of `legs`.
struct FootFault {
  std::vector<std::string> legs;  ///< "R1" … "L3"
  SensorFaultMode mode = SensorFaultMode::None;
  double value = 0.0;   ///< Stuck: the reported contact, [0, 1]
  double from_s = 0.0;  ///< onset (simulated s since reset), ≥ 0

  void validate(std::string_view where) const;
  NEUROHEX_FIELDS(legs, mode, value, from_s)
};

/// Joint angle sensors of one joint in each of `legs`.
struct JointSensorFault {
  std::vector<std::string> legs;
  std::string joint = "CTr";  ///< TC | CTr | FTi
  SensorFaultMode mode = SensorFaultMode::None;
  double value = 0.0;  ///< Stuck: the reported angle (rad), within ±π
  double from_s = 0.0;

  void validate(std::string_view where) const;
  NEUROHEX_FIELDS(legs, joint, mode, value, from_s)
};

/// Front range sensors of `sides` ("left", "right").
struct RangeFault {
  std::vector<std::string> sides;
  SensorFaultMode mode = SensorFaultMode::None;
  double value = 1.0;  ///< Stuck: the reported range signal, [0, 1] (1 = obstacle at the sensor)
  double from_s = 0.0;

  void validate(std::string_view where) const;
  NEUROHEX_FIELDS(sides, mode, value, from_s)
};

/// Servos of one joint in each of `legs` that stop following their commands.
struct JointStuckFault {
  std::vector<std::string> legs;
  std::string joint = "CTr";
  double from_s = 0.0;

  void validate(std::string_view where) const;
  NEUROHEX_FIELDS(legs, joint, from_s)
};

struct FaultParams {
  FootFault foot;
  JointSensorFault joint_sensor;
  RangeFault range;
  JointStuckFault joint_stuck;

  /// True when any fault is configured.
  bool any() const;
  /// Throws InputError naming `where`, the key and the allowed values.
  void validate(std::string_view where) const;
  NEUROHEX_FIELDS(foot, joint_sensor, range, joint_stuck)
};

/// The resolved faults (indices instead of names) and the stuck joints' held angles.
class FaultInjector {
 public:
  FaultInjector() = default;
  explicit FaultInjector(const FaultParams& params);

  /// Forgets the held angles (call at reset).
  void reset();
  /// Replaces the readings of broken sensors in `frame` (frame.time_s decides the onset).
  void corrupt(SensorFrame& frame) const;
  /// Overrides the targets of stuck joints with the angle they had at onset; `measured` is the
  /// true joint angles of now, `time_s` the simulated time.
  void hold(MotorCommand& command, const std::array<double, kJointCount>& measured, double time_s);
  bool active() const { return active_; }

 private:
  FaultParams params_;
  bool active_ = false;
  std::array<bool, kLegCount> foot_{};
  std::array<bool, kJointCount> joint_sensor_{};
  std::array<bool, kRangeSensorCount> range_{};
  std::array<bool, kJointCount> stuck_{};
  std::array<bool, kJointCount> held_{};
  std::array<double, kJointCount> held_angle_{};
};

}  // namespace neurohex::sim
