#pragma once
/// @file convert.hpp
/// Conversions between Python objects and the C++ types of the bindings, with the error rules
/// of docs/python.md: a wrong dtype or shape raises ValueError naming the expected shape; a bad
/// parameter raises ValueError with the C++ InputError message.
///
///  - Python values ↔ YAML nodes, so every Params struct is set from keyword arguments or
///    nested dicts through core/config.hpp's load_params (same keys, same messages as the
///    YAML config files);
///  - numpy arrays ↔ vectors, matrices, SensorFrame and MotorCommand.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "neurohex/core/config.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::python {

namespace py = pybind11;

/// Length of an observation vector: 19 joint angles, 6 foot contacts, 2 range signals, roll,
/// pitch, yaw (SensorFrame order, robot.hpp).
inline constexpr int kObservationSize = kJointCount + kLegCount + kRangeSensorCount + 3;
/// Length of neurohex.Env's observation: the sensor frame's entries, then joint velocities (19),
/// rear-segment linear and angular velocity (3 + 3), orientation quaternion (4), foot forces (6).
inline constexpr int kEnvObservationSize = kObservationSize + kJointCount + 3 + 3 + 4 + kLegCount;

/// Names of the observation entries ("R1.TC" … "BJ", "contact.R1" …, "range.left",
/// "range.right", "roll", "pitch", "yaw").
std::vector<std::string> observation_names();
/// Names of the 19 joints in robot.hpp order.
std::vector<std::string> joint_names();

/// A Python scalar, dict, list or tuple as a YAML node (bool → true/false, int, float in its
/// shortest round-trip form, str). Throws InputError naming `where` for other types.
YAML::Node to_yaml(const py::handle& value, const std::string& where);

/// Loads `params` from a Python dict of (nested) keys, as load_params does from YAML.
template <class P>
void load_from_dict(const py::handle& dict, const std::string& where, P& params) {
  if (dict.is_none()) return;
  load_params(to_yaml(dict, where), where, params);
}

/// Writes every field of a Params struct into a dict, typed (float, int, bool, enum name,
/// list, nested dict).
class DictWriter {
 public:
  explicit DictWriter(py::dict& out) : out_(out) {}
  template <class T>
  void operator()(std::string_view key, T& field) {
    out_[py::str(std::string(key))] = value(field);
  }

 private:
  template <class T>
  static py::object value(T& field) {
    if constexpr (config_detail::HasFields<T>) {
      py::dict sub;
      DictWriter w(sub);
      field.visit_fields(w);
      return sub;
    } else if constexpr (config_detail::NamedEnum<T>) {
      for (const auto& [e, name] : enum_names(field)) {
        if (e == field) return py::str(std::string(name));
      }
      return py::none();
    } else {
      return py::cast(field);
    }
  }
  py::dict& out_;
};

/// The params as a nested Python dict (the YAML config layout).
template <class P>
py::dict params_to_dict(const P& params) {
  py::dict out;
  DictWriter w(out);
  const_cast<P&>(params).visit_fields(w);
  return out;
}

/// A 1-D float array of length n (any real dtype; lists too). Throws InputError
/// "<what>: expected a float array of shape (n,), got ..." otherwise.
std::vector<double> to_vector(const py::handle& obj, std::size_t n, std::string_view what);

/// A 2-D (time × cols) float array as a row-major copy; a 1-D array is accepted when
/// cols == 1. Throws InputError naming the expected shape (T, cols).
struct Matrix {
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<double> values;  ///< row-major
  const double* row(std::size_t t) const { return values.data() + t * cols; }
};
Matrix to_matrix(const py::handle& obj, std::size_t cols, std::string_view what);

/// A float64 numpy array copied from `n` values.
py::array_t<double> to_array(const double* values, std::size_t n);
/// A float64 numpy array of shape (rows, cols) copied from row-major values.
py::array_t<double> to_array(const double* values, std::size_t rows, std::size_t cols);

/// The observation vector of a frame.
py::array_t<double> frame_to_array(const SensorFrame& frame);
/// Writes a frame's observation into `out` (kObservationSize values).
void frame_to_values(const SensorFrame& frame, double* out);
/// A SensorFrame from an observation array (kObservationSize values) or a dict with the
/// SensorFrame's field names (joint_angle_rad, foot_contact, range, roll_rad, pitch_rad,
/// yaw_rad, time_s; absent keys are 0; the extra keys of an Env observation dict are ignored),
/// or an Env observation array (kEnvObservationSize, the first kObservationSize are read).
/// Throws InputError for anything else.
SensorFrame to_frame(const py::handle& obj, std::string_view what);

/// The 19 targets of a command as a numpy array.
py::array_t<double> command_to_array(const MotorCommand& command);
/// A MotorCommand from 19 targets (radians); throws InputError naming the shape (19,).
MotorCommand to_command(const py::handle& obj, std::string_view what);

}  // namespace neurohex::python
