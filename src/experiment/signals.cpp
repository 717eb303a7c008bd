#include "neurohex/experiment/signals.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "neurohex/core/error.hpp"
#include "neurohex/core/units.hpp"

namespace neurohex::experiment {

namespace {

using F = SignalFormat;

// The runner's signals, in column order.
constexpr Signal kStep{"step", "", "control step (1 = the first step after reset)", F::Integer};
constexpr Signal kTime{"time_s", "s", "simulated time after the step", F::Fixed6};
constexpr Signal kTarget{"target", "rad", "joint target sent this step, per joint", F::Fixed6};
constexpr Signal kAngle{"angle", "rad", "measured joint angle after the step, per joint",
                        F::Fixed6};
constexpr Signal kContact{"contact", "", "foot contact sensor f in [0, 1], per leg", F::Fixed4};
constexpr Signal kStance{"stance", "", "1 = the CPG commanded stance, 0 = swing, per leg",
                         F::Integer};
constexpr Signal kRange{"range", "", "front range sensor (left, right), 0 = nothing seen",
                        F::Fixed4};
constexpr Signal kX{"x_m", "m", "rear segment's CoM, world x", F::Fixed5};
constexpr Signal kY{"y_m", "m", "rear segment's CoM, world y", F::Fixed5};
constexpr Signal kZ{"z_m", "m", "rear segment's CoM, world z", F::Fixed5};
constexpr Signal kRoll{"roll_deg", "deg", "rear segment's roll", F::Fixed3};
constexpr Signal kPitch{"pitch_deg", "deg", "rear segment's pitch", F::Fixed3};
constexpr Signal kYaw{"yaw_deg", "deg", "rear segment's yaw", F::Fixed3};
constexpr Signal kSteer{"steer", "", "VRN steering inputs I3 (left), I4 (right); -1 = straight",
                        F::Fixed5};
constexpr std::array kStepSignals{kStep, kTime, kTarget, kAngle, kContact, kStance, kRange,
                                  kX,    kY,    kZ,      kRoll,  kPitch,   kYaw,    kSteer};

// The adaptive controller's signals: per leg, in column order, then the BJ command.
constexpr Signal kInput{"input", "", "forward model input: the leg's efference copy (CTr signal)",
                        F::General5};
constexpr Signal kPred{"pred", "", "forward model prediction of the foot signal", F::General5};
constexpr Signal kFoot{"foot", "", "foot signal d: the low-passed contact signal 1 - 2f",
                       F::General5};
constexpr Signal kErrorRaw{"error_raw", "", "prediction error e = d - prediction", F::General5};
constexpr Signal kErrorFiltered{
    "error_filtered", "", "low-passed prediction error (what the reflexes read)", F::General5};
constexpr Signal kDrive{"A", "", "stance drive A of the searching reflex", F::General5};
constexpr Signal kDrivePrev{"A_prev", "", "A at the end of the previous stance", F::General5};
constexpr Signal kElevation{"E", "", "swing accumulator E of the elevation reflex", F::General5};
constexpr Signal kOffCtr{"off_ctr_deg", "deg", "searching reflex offset of the CTr joint",
                         F::General4};
constexpr Signal kOffFti{"off_fti_deg", "deg", "searching reflex offset of the FTi joint",
                         F::General4};
constexpr Signal kElevate{"elevate", "", "1 = the elevation reflex lifts the leg", F::Integer};
constexpr Signal kOffTcMax{"off_tc_max_deg", "deg", "gap control: shift of the TC swing end",
                           F::General4};
constexpr Signal kOffFtiMax{"off_fti_max_deg", "deg", "gap control: shift of the FTi extension",
                            F::General4};
constexpr Signal kFault{"fault", "",
                        "fault bits of the leg (foot 1 non-finite, 2 stuck; joint "
                        "4 non-finite, 8 not following)",
                        F::Integer};
constexpr Signal kGate{
    "gate", "",
    "1 while the leg's novelty gate lets its forward model learn (0 when the gate "
    "is off)",
    F::Integer};
constexpr Signal kBjCommand{"bj.command_deg", "deg", "backbone joint command of the step",
                            F::General4};
constexpr Signal kClimbExtension{
    "climb.extension", "",
    "level s of the climbing leg extension: > 0 nose up, < 0 nose down, −1…1", F::General4};
constexpr std::array kControllerSignals{
    kInput,     kPred,      kFoot,   kErrorRaw,  kErrorFiltered, kDrive,
    kDrivePrev, kElevation, kOffCtr, kOffFti,    kElevate,       kOffTcMax,
    kOffFtiMax, kFault,     kGate,   kBjCommand, kClimbExtension};

}  // namespace

std::string column_name(const Signal& signal, std::string_view item) {
  if (item.empty()) return std::string(signal.name);
  return fmt::format("{}.{}", signal.name, item);
}

void visit_step_signals(const StepRecord& r, SignalVisitor& v) {
  v(kStep, {}, static_cast<double>(r.step));
  v(kTime, {}, r.frame.time_s);
  for (int i = 0; i < kJointCount; ++i) {
    v(kTarget, joint_name(i), r.command.target_rad[static_cast<std::size_t>(i)]);
  }
  for (int i = 0; i < kJointCount; ++i) {
    v(kAngle, joint_name(i), r.frame.joint_angle_rad[static_cast<std::size_t>(i)]);
  }
  for (const Leg leg : kAllLegs) {
    v(kContact, leg_name(leg), r.frame.foot_contact[static_cast<std::size_t>(leg_index(leg))]);
  }
  for (const Leg leg : kAllLegs) {
    v(kStance, leg_name(leg), r.stance[static_cast<std::size_t>(leg_index(leg))] ? 1.0 : 0.0);
  }
  v(kRange, "left", r.frame.range[0]);
  v(kRange, "right", r.frame.range[1]);
  v(kX, {}, r.pose.com_m[0]);
  v(kY, {}, r.pose.com_m[1]);
  v(kZ, {}, r.pose.com_m[2]);
  v(kRoll, {}, rad_to_deg(r.pose.roll_rad));
  v(kPitch, {}, rad_to_deg(r.pose.pitch_rad));
  v(kYaw, {}, rad_to_deg(r.pose.yaw_rad));
  v(kSteer, "I3", r.steering[0]);
  v(kSteer, "I4", r.steering[1]);
}

void visit_controller_signals(const control::ControllerTelemetry& t, double bj_range_deg,
                              SignalVisitor& v) {
  for (const Leg leg : kAllLegs) {
    const auto& l = t.legs[static_cast<std::size_t>(leg_index(leg))];
    const std::string_view n = leg_name(leg);
    v(kInput, n, l.efference);
    v(kPred, n, l.fm.prediction);
    v(kFoot, n, l.fm.target);
    v(kErrorRaw, n, l.fm.error);
    v(kErrorFiltered, n, l.fm.filtered_error);
    v(kDrive, n, l.drive);
    v(kDrivePrev, n, l.drive_prev);
    v(kElevation, n, l.elevation);
    v(kOffCtr, n, l.reflex.ctr_offset_deg);
    v(kOffFti, n, l.reflex.fti_offset_deg);
    v(kElevate, n, l.reflex.elevate ? 1.0 : 0.0);
    v(kOffTcMax, n, l.tc_max_shift_deg);
    v(kOffFtiMax, n, l.fti_max_shift_deg);
    v(kFault, n, static_cast<double>(l.fault));
    v(kGate, n, l.gate_open ? 1.0 : 0.0);
  }
  v(kBjCommand, {}, t.bj_command * bj_range_deg);
  v(kClimbExtension, {}, t.climb_extension);
}

std::span<const Signal> step_signal_list() {
  return kStepSignals;
}

std::span<const Signal> controller_signal_list() {
  return kControllerSignals;
}

Series::Series(std::vector<std::string> names)
    : names_(std::move(names)), columns_(names_.size()) {}

void Series::add_row(std::span<const double> values) {
  if (values.size() != columns_.size()) {
    throw InputError(
        fmt::format("series: a row of {} values for {} columns", values.size(), columns_.size()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) columns_[i].push_back(values[i]);
}

bool Series::has(std::string_view name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& Series::column(std::string_view name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    throw InputError(
        fmt::format("series: no column '{}' (the run recorded {} columns)", name, names_.size()));
  }
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

void Series::reserve(std::size_t rows) {
  for (auto& c : columns_) c.reserve(rows);
}

}  // namespace neurohex::experiment
