#pragma once
/// @file fault_monitor.hpp
/// Sensor and servo fault detection of the controller. Every step the monitor looks at
/// the raw SensorFrame and the command of the previous step, raises latched per-leg and
/// per-range-sensor fault flags, and hands the controller a cleaned frame:
///
/// | fault | detected when | cleaned frame | controller reaction |
/// |---|---|---|---|
/// | foot_nonfinite | foot reading NaN/Inf | last finite reading (0 before any) | leg's drives held
/// at 0, no learning | | foot_stuck | bit-identical foot reading for `stuck_steps` steps |
/// unchanged | same | | joint_nonfinite | a joint angle NaN/Inf | the previous target | none (flag)
/// | | joint_not_following | in `follow_windows` windows in a row the joint moved < `follow_ratio`
/// of the commanded span | unchanged | none (flag) | | range_nonfinite / range_stuck | range
/// NaN/Inf / bit-identical non-zero reading for `stuck_steps` | 0 (nothing seen) | climbing control
/// sees no obstacle from it |
///
/// A real foot sensor under 2 % noise never repeats a value for long (the noise is clipped at
/// 0, so even a foot in the air reads 0 only about half the time); with the noise switched off a
/// foot that hangs in the air for `stuck_steps` is flagged as stuck, which only switches its
/// reflexes off. Flags latch until reset(). Allocates nothing.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "neurohex/core/fields.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::control {

/// Fault bits of one leg.
enum LegFaultBit : std::uint8_t {
  kFootNonFinite = 1U << 0U,
  kFootStuck = 1U << 1U,
  kJointNonFinite = 1U << 2U,
  kJointNotFollowing = 1U << 3U,
};
/// Fault bits of one range sensor.
enum RangeFaultBit : std::uint8_t {
  kRangeNonFinite = 1U << 0U,
  kRangeStuck = 1U << 1U,
};
/// Names of the set bits, e.g. "foot_stuck,joint_not_following" ("" when none).
std::string leg_fault_names(std::uint8_t bits);
std::string range_fault_names(std::uint8_t bits);
/// True when the leg's foot signal can no longer be trusted.
constexpr bool foot_faulty(std::uint8_t bits) {
  return (bits & (kFootNonFinite | kFootStuck)) != 0;
}

struct FaultMonitorParams {
  bool enabled = true;
  /// Identical readings in a row that mean "stuck" [choose: 10 s at 27 Hz, longer than a leg
  /// hangs over the widest gap crossed (≈ 4 s) and than any stance].
  int stuck_steps = 270;
  /// Window of the following check [choose: 4 s, ≥ 2 periods of the slowest gait (wave, 55 steps)].
  int follow_window_steps = 108;
  /// Commanded span (deg) below which a window says nothing [choose: 10°, a held TC during
  /// elevation and the BJ at rest move less].
  double follow_min_span_deg = 10.0;
  /// The joint follows when its measured span is ≥ this fraction of the commanded span
  /// [choose: 0.5. Healthy runs (gap, obstacle, stairs, uneven and rough uneven, seeds 1–3,
  /// 3601 windows after the first) measured ≥ 0.71; the first window, with the change from the
  /// stand posture, 0.25; a servo held by `world.faults.joint_stuck` on the gap, pushed around
  /// by the body, 0.10–0.26].
  double follow_ratio = 0.5;
  /// Windows in a row that must fail [choose: 3, 12 s; a leg blocked by an edge recovers sooner].
  int follow_windows = 3;

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(enabled, stuck_steps, follow_window_steps, follow_min_span_deg, follow_ratio,
                  follow_windows)
};

class FaultMonitor {
 public:
  FaultMonitor() : FaultMonitor(FaultMonitorParams{}) {}
  explicit FaultMonitor(const FaultMonitorParams& params) : params_(params) { reset(); }

  /// Checks `raw` (the previous step's command is `last_command`, its first step `has_last`
  /// false) and returns the cleaned frame (valid until the next call).
  const SensorFrame& observe(const SensorFrame& raw, const MotorCommand& last_command,
                             bool has_last);
  /// Clears every flag, counter and window (a fresh monitor).
  void reset();

  std::uint8_t leg_faults(int leg) const { return leg_faults_[static_cast<std::size_t>(leg)]; }
  std::uint8_t range_faults(int side) const {
    return range_faults_[static_cast<std::size_t>(side)];
  }
  /// Control step (1 = first observe) at which the leg's first fault was raised; 0 = none.
  long leg_fault_step(int leg) const { return leg_fault_step_[static_cast<std::size_t>(leg)]; }
  bool any() const;

 private:
  void check_feet(const SensorFrame& raw);
  void check_joints(const SensorFrame& raw, const MotorCommand& last, bool has_last);
  void check_following(int joint, double measured, double commanded);
  void check_range(const SensorFrame& raw);
  void raise_leg(int leg, std::uint8_t bit);

  FaultMonitorParams params_;
  SensorFrame clean_;
  long step_ = 0;
  std::array<std::uint8_t, kLegCount> leg_faults_{};
  std::array<long, kLegCount> leg_fault_step_{};
  std::array<std::uint8_t, kRangeSensorCount> range_faults_{};
  std::array<double, kLegCount> last_foot_{};
  std::array<int, kLegCount> foot_repeats_{};
  std::array<double, kRangeSensorCount> last_range_{};
  std::array<int, kRangeSensorCount> range_repeats_{};
  // Following check, per joint: min/max of measured and commanded angle in the current window.
  std::array<double, kJointCount> meas_lo_{}, meas_hi_{}, cmd_lo_{}, cmd_hi_{};
  std::array<int, kJointCount> failed_windows_{};
  int window_fill_ = 0;
};

}  // namespace neurohex::control
