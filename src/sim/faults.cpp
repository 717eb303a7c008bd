#include "neurohex/sim/faults.hpp"

#include <fmt/format.h>

#include <array>
#include <limits>
#include "neurohex/core/units.hpp"

#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"

namespace neurohex::sim {

namespace {
constexpr std::array<std::pair<SensorFaultMode, std::string_view>, 4> kModeNames{{
    {SensorFaultMode::None, "none"},
    {SensorFaultMode::Stuck, "stuck"},
    {SensorFaultMode::NaN, "nan"},
    {SensorFaultMode::Inf, "inf"},
}};
constexpr std::array<std::string_view, kRangeSensorCount> kSideNames = {"left", "right"};
/// Onsets beyond this are typos (a run is at most 10⁷ steps ≈ 3.7·10⁵ s).
constexpr double kMaxOnsetS = 1.0e6;

Leg leg_or_throw(std::string_view where, std::string_view name) {
  Leg leg{};
  if (!parse_leg(name, leg)) {
    throw InputError(
        fmt::format("{}: legs: unknown leg '{}'; valid: R1, R2, R3, L1, L2, L3", where, name));
  }
  return leg;
}

LegJoint joint_or_throw(std::string_view where, std::string_view name) {
  for (const LegJoint j : {LegJoint::TC, LegJoint::CTr, LegJoint::FTi}) {
    if (leg_joint_name(j) == name) return j;
  }
  throw InputError(fmt::format("{}: joint: unknown joint '{}'; valid: TC, CTr, FTi", where, name));
}

int side_or_throw(std::string_view where, std::string_view name) {
  for (int i = 0; i < kRangeSensorCount; ++i) {
    if (kSideNames[static_cast<std::size_t>(i)] == name) return i;
  }
  throw InputError(fmt::format("{}: sides: unknown side '{}'; valid: left, right", where, name));
}

void require_legs(std::string_view where, const std::vector<std::string>& legs, bool enabled) {
  for (const auto& l : legs) leg_or_throw(where, l);
  if (enabled && legs.empty()) {
    throw InputError(fmt::format("{}: legs: a fault with a mode needs at least one leg", where));
  }
}

void require_onset(std::string_view where, double from_s) {
  require_in(where, "from_s", from_s, 0.0, kMaxOnsetS);
}

/// The value a broken sensor reports in `mode`.
double broken_value(SensorFaultMode mode, double stuck_value) {
  switch (mode) {
    case SensorFaultMode::NaN:
      return std::numeric_limits<double>::quiet_NaN();
    case SensorFaultMode::Inf:
      return std::numeric_limits<double>::infinity();
    case SensorFaultMode::Stuck:
    case SensorFaultMode::None:
      break;
  }
  return stuck_value;
}
}  // namespace

std::span<const std::pair<SensorFaultMode, std::string_view>> enum_names(SensorFaultMode) {
  return kModeNames;
}

void FootFault::validate(std::string_view where) const {
  require_legs(where, legs, mode != SensorFaultMode::None);
  require_in(where, "value", value, 0.0, 1.0);
  require_onset(where, from_s);
}

void JointSensorFault::validate(std::string_view where) const {
  require_legs(where, legs, mode != SensorFaultMode::None);
  joint_or_throw(where, joint);
  require_in(where, "value", value, -kPi, kPi);
  require_onset(where, from_s);
}

void RangeFault::validate(std::string_view where) const {
  for (const auto& s : sides) side_or_throw(where, s);
  if (mode != SensorFaultMode::None && sides.empty()) {
    throw InputError(fmt::format("{}: sides: a fault with a mode needs at least one side", where));
  }
  require_in(where, "value", value, 0.0, 1.0);
  require_onset(where, from_s);
}

void JointStuckFault::validate(std::string_view where) const {
  require_legs(where, legs, false);
  joint_or_throw(where, joint);
  require_onset(where, from_s);
}

bool FaultParams::any() const {
  return foot.mode != SensorFaultMode::None || joint_sensor.mode != SensorFaultMode::None ||
         range.mode != SensorFaultMode::None || !joint_stuck.legs.empty();
}

void FaultParams::validate(std::string_view where) const {
  const std::string w(where);
  foot.validate(w + ".foot");
  joint_sensor.validate(w + ".joint_sensor");
  range.validate(w + ".range");
  joint_stuck.validate(w + ".joint_stuck");
}

FaultInjector::FaultInjector(const FaultParams& params) : params_(params) {
  params_.validate("faults");
  active_ = params_.any();
  for (const auto& l : params_.foot.legs) foot_[leg_index(leg_or_throw("faults.foot", l))] = true;
  const LegJoint sensed = joint_or_throw("faults.joint_sensor", params_.joint_sensor.joint);
  for (const auto& l : params_.joint_sensor.legs) {
    joint_sensor_[joint_index(leg_or_throw("faults.joint_sensor", l), sensed)] = true;
  }
  for (const auto& s : params_.range.sides) range_[side_or_throw("faults.range", s)] = true;
  const LegJoint held = joint_or_throw("faults.joint_stuck", params_.joint_stuck.joint);
  for (const auto& l : params_.joint_stuck.legs) {
    stuck_[joint_index(leg_or_throw("faults.joint_stuck", l), held)] = true;
  }
}

void FaultInjector::reset() {
  held_ = {};
}

void FaultInjector::corrupt(SensorFrame& frame) const {
  if (!active_) return;
  const auto& f = params_.foot;
  if (f.mode != SensorFaultMode::None && frame.time_s >= f.from_s) {
    for (int i = 0; i < kLegCount; ++i) {
      if (foot_[i]) frame.foot_contact[i] = broken_value(f.mode, f.value);
    }
  }
  const auto& j = params_.joint_sensor;
  if (j.mode != SensorFaultMode::None && frame.time_s >= j.from_s) {
    for (int i = 0; i < kJointCount; ++i) {
      if (joint_sensor_[i]) frame.joint_angle_rad[i] = broken_value(j.mode, j.value);
    }
  }
  const auto& r = params_.range;
  if (r.mode != SensorFaultMode::None && frame.time_s >= r.from_s) {
    for (int i = 0; i < kRangeSensorCount; ++i) {
      if (range_[i]) frame.range[i] = broken_value(r.mode, r.value);
    }
  }
}

void FaultInjector::hold(MotorCommand& command, const std::array<double, kJointCount>& measured,
                         double time_s) {
  if (!active_ || time_s < params_.joint_stuck.from_s) return;
  for (int i = 0; i < kJointCount; ++i) {
    if (!stuck_[i]) continue;
    if (!held_[i]) {
      held_[i] = true;
      held_angle_[i] = measured[i];
    }
    command.target_rad[i] = held_angle_[i];
  }
}

}  // namespace neurohex::sim
