#include "neurohex/control/fault_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "neurohex/core/units.hpp"
#include "neurohex/core/validate.hpp"

namespace neurohex::control {

namespace {
constexpr int kMaxWindowSteps = 100000;  ///< bounds of the step counts: > 1 h at 27 Hz is a typo
constexpr double kMaxSpanDeg = 360.0;    ///< no joint turns further than a full circle

template <std::size_t N>
std::string bit_names(std::uint8_t bits,
                      const std::array<std::pair<std::uint8_t, const char*>, N>& names) {
  std::string out;
  for (const auto& [bit, name] : names) {
    if ((bits & bit) == 0) continue;
    if (!out.empty()) out += ',';
    out += name;
  }
  return out;
}

void reset_window(std::array<double, kJointCount>& lo, std::array<double, kJointCount>& hi) {
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
}
}  // namespace

std::string leg_fault_names(std::uint8_t bits) {
  static constexpr std::array<std::pair<std::uint8_t, const char*>, 4> kNames{{
      {kFootNonFinite, "foot_nonfinite"},
      {kFootStuck, "foot_stuck"},
      {kJointNonFinite, "joint_nonfinite"},
      {kJointNotFollowing, "joint_not_following"},
  }};
  return bit_names(bits, kNames);
}

std::string range_fault_names(std::uint8_t bits) {
  static constexpr std::array<std::pair<std::uint8_t, const char*>, 2> kNames{{
      {kRangeNonFinite, "range_nonfinite"},
      {kRangeStuck, "range_stuck"},
  }};
  return bit_names(bits, kNames);
}

void FaultMonitorParams::validate(std::string_view where) const {
  require_in(where, "stuck_steps", stuck_steps, 2, kMaxWindowSteps);
  require_in(where, "follow_window_steps", follow_window_steps, 2, kMaxWindowSteps);
  require_in(where, "follow_min_span_deg", follow_min_span_deg, 0.0, kMaxSpanDeg, Bounds::OpenLow);
  require_in(where, "follow_ratio", follow_ratio, 0.0, 1.0, Bounds::OpenLow);
  require_in(where, "follow_windows", follow_windows, 1, kMaxWindowSteps);
}

void FaultMonitor::reset() {
  step_ = 0;
  leg_faults_ = {};
  leg_fault_step_ = {};
  range_faults_ = {};
  last_foot_ = {};
  foot_repeats_ = {};
  last_range_ = {};
  range_repeats_ = {};
  failed_windows_ = {};
  window_fill_ = 0;
  reset_window(meas_lo_, meas_hi_);
  reset_window(cmd_lo_, cmd_hi_);
}

bool FaultMonitor::any() const {
  return std::any_of(leg_faults_.begin(), leg_faults_.end(), [](auto b) { return b != 0; }) ||
         std::any_of(range_faults_.begin(), range_faults_.end(), [](auto b) { return b != 0; });
}

void FaultMonitor::raise_leg(int leg, std::uint8_t bit) {
  const auto i = static_cast<std::size_t>(leg);
  if (leg_faults_[i] == 0) leg_fault_step_[i] = step_;
  leg_faults_[i] |= bit;
}

const SensorFrame& FaultMonitor::observe(const SensorFrame& raw, const MotorCommand& last_command,
                                         bool has_last) {
  ++step_;
  clean_ = raw;
  if (!params_.enabled) return clean_;
  check_feet(raw);
  check_joints(raw, last_command, has_last);
  check_range(raw);
  return clean_;
}

void FaultMonitor::check_feet(const SensorFrame& raw) {
  for (int i = 0; i < kLegCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double v = raw.foot_contact[k];
    if (!std::isfinite(v)) {
      raise_leg(i, kFootNonFinite);
      clean_.foot_contact[k] = last_foot_[k];
      continue;
    }
    foot_repeats_[k] = (step_ > 1 && v == last_foot_[k]) ? foot_repeats_[k] + 1 : 0;
    if (foot_repeats_[k] + 1 >= params_.stuck_steps) raise_leg(i, kFootStuck);
    last_foot_[k] = v;
  }
}

void FaultMonitor::check_joints(const SensorFrame& raw, const MotorCommand& last, bool has_last) {
  for (int j = 0; j < kJointCount; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const double q = raw.joint_angle_rad[k];
    const int leg = j / kJointsPerLeg;
    if (!std::isfinite(q)) {
      if (j != kBackboneJoint) raise_leg(leg, kJointNonFinite);
      clean_.joint_angle_rad[k] = has_last ? last.target_rad[k] : 0.0;
      continue;
    }
    if (has_last && j != kBackboneJoint) check_following(j, q, last.target_rad[k]);
  }
  if (!has_last) return;
  if (++window_fill_ < params_.follow_window_steps) return;
  for (int j = 0; j < kBackboneJoint; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const double commanded = rad_to_deg(cmd_hi_[k] - cmd_lo_[k]);
    const double measured = rad_to_deg(meas_hi_[k] - meas_lo_[k]);
    if (commanded < params_.follow_min_span_deg) continue;  // nothing to follow: no verdict
    const bool follows = measured >= params_.follow_ratio * commanded;
    failed_windows_[k] = follows ? 0 : failed_windows_[k] + 1;
    if (failed_windows_[k] >= params_.follow_windows)
      raise_leg(j / kJointsPerLeg, kJointNotFollowing);
  }
  window_fill_ = 0;
  reset_window(meas_lo_, meas_hi_);
  reset_window(cmd_lo_, cmd_hi_);
}

void FaultMonitor::check_following(int joint, double measured, double commanded) {
  const auto k = static_cast<std::size_t>(joint);
  meas_lo_[k] = std::min(meas_lo_[k], measured);
  meas_hi_[k] = std::max(meas_hi_[k], measured);
  cmd_lo_[k] = std::min(cmd_lo_[k], commanded);
  cmd_hi_[k] = std::max(cmd_hi_[k], commanded);
}

void FaultMonitor::check_range(const SensorFrame& raw) {
  for (int i = 0; i < kRangeSensorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double v = raw.range[k];
    if (!std::isfinite(v)) {
      range_faults_[k] |= kRangeNonFinite;
    } else {
      const bool same = step_ > 1 && v == last_range_[k] && v > 0.0;
      range_repeats_[k] = same ? range_repeats_[k] + 1 : 0;
      if (range_repeats_[k] + 1 >= params_.stuck_steps) range_faults_[k] |= kRangeStuck;
      last_range_[k] = v;
    }
    if (range_faults_[k] != 0) clean_.range[k] = 0.0;
  }
}

}  // namespace neurohex::control
