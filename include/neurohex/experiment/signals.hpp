#pragma once
/// @file signals.hpp
/// Every signal a run records, named once. A signal is a `Signal` (name, unit, meaning, how the
/// CSV prints it) and one value per step; per-leg and per-joint signals come once per leg or
/// joint, the name then being `<name>.<leg>` (`pred.R1`) or `<name>.<joint>` (`target.R1.TC`).
///
/// visit_step_signals() walks the runner's own signals of one step, an Agent adds its own
/// (Agent::signals), and visit_controller_signals() walks the adaptive controller's. Whatever
/// reads or writes signals walks these: the CSV header and rows (SeriesLog), the typed series in
/// memory (Series, RunResult::series), the Python telemetry and docs/signals.md. So a column has
/// one name and one meaning everywhere.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "neurohex/control/controller.hpp"
#include "neurohex/robot.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::experiment {

/// How the CSV prints a value.
enum class SignalFormat { Integer, Fixed3, Fixed4, Fixed5, Fixed6, General4, General5 };

/// What one signal is.
struct Signal {
  std::string_view name;  ///< column name, or its stem before `.<leg>` / `.<joint>`
  std::string_view unit;  ///< "rad", "deg", "m", "" (dimensionless) …
  std::string_view meaning;
  SignalFormat format = SignalFormat::General5;
};

/// Receives signals one by one; `item` is the leg or joint name ("" for a single signal).
class SignalVisitor {
 public:
  virtual ~SignalVisitor() = default;
  virtual void operator()(const Signal& signal, std::string_view item, double value) = 0;
};

/// The column name of `signal` for `item`.
std::string column_name(const Signal& signal, std::string_view item);

/// The runner's view of one control step: the command sent and what followed it.
struct StepRecord {
  long step = 0;
  MotorCommand command;
  SensorFrame frame;
  std::array<bool, kLegCount> stance{};
  sim::BodyPose pose;
  std::array<double, 2> steering{-1.0, -1.0};  ///< VRN inputs I3, I4
};

/// The runner's own signals of one step (step, time, targets, angles, contacts, stance flags,
/// range, pose, steering).
void visit_step_signals(const StepRecord& record, SignalVisitor& v);

/// The adaptive controller's signals of its last step: per leg the forward model (input,
/// prediction, foot signal, raw and filtered error), the integrators (A, A_prev, E), the
/// reflexes' offsets, the gap reach shifts and the fault bits; then the BJ command.
/// `bj_range_deg` converts the BJ command's network units to degrees.
void visit_controller_signals(const control::ControllerTelemetry& t, double bj_range_deg,
                              SignalVisitor& v);

/// Every signal definition, in column order: the runner's, then the controller's (for docs).
std::span<const Signal> step_signal_list();
std::span<const Signal> controller_signal_list();

/// The recorded signals of a run, typed: one vector of values per column, one value per step.
class Series {
 public:
  Series() = default;
  explicit Series(std::vector<std::string> names);
  /// Appends one step: `values` in column order (values.size() == names().size()).
  void add_row(std::span<const double> values);
  const std::vector<std::string>& names() const { return names_; }
  /// The values of column `name`; throws InputError naming the column when there is none.
  const std::vector<double>& column(std::string_view name) const;
  bool has(std::string_view name) const;
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  void reserve(std::size_t rows);

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace neurohex::experiment
