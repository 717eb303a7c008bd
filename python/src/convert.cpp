#include "convert.hpp"

#include <fmt/format.h>

#include <cmath>

#include "neurohex/core/error.hpp"

namespace neurohex::python {
namespace {

/// "(3, 2)" for a shape.
std::string shape_text(const py::array& arr) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < arr.ndim(); ++i) {
    s += fmt::format("{}{}", i > 0 ? ", " : "", arr.shape(i));
  }
  return s + (arr.ndim() == 1 ? ",)" : ")");
}

/// True for dtypes that convert to float64 without losing meaning (float, int, unsigned).
bool is_real_kind(char kind) {
  return kind == 'f' || kind == 'i' || kind == 'u';
}

/// obj as a float64 array; throws InputError with `expected` when it is not a real array.
py::array_t<double> as_float_array(const py::handle& obj, std::string_view what,
                                   const std::string& expected) {
  if (py::isinstance<py::array_t<double>>(obj)) return py::reinterpret_borrow<py::array>(obj);
  py::array arr = py::array::ensure(obj);
  if (!arr) {
    throw InputError(
        fmt::format("{}: expected {}, got a {}", what, expected,
                    py::str(py::type::handle_of(obj).attr("__name__")).cast<std::string>()));
  }
  if (!is_real_kind(arr.dtype().kind())) {
    throw InputError(fmt::format("{}: expected {}, got an array of shape {} and dtype {}", what,
                                 expected, shape_text(arr),
                                 py::str(arr.dtype()).cast<std::string>()));
  }
  return py::array_t<double, py::array::forcecast>::ensure(arr);
}

std::string float_text(double d) {
  if (std::isnan(d)) return ".nan";
  if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
  return fmt::format("{}", d);
}

/// Copies `n` values of a named dict entry into `out`.
template <std::size_t N>
void read_field(const py::dict& d, const char* key, std::array<double, N>& out,
                std::string_view what) {
  if (!d.contains(key)) return;
  const auto v = to_vector(d[key], N, fmt::format("{}[\"{}\"]", what, key));
  std::copy(v.begin(), v.end(), out.begin());
}

void read_field(const py::dict& d, const char* key, double& out, std::string_view what) {
  if (!d.contains(key)) return;
  try {
    out = py::cast<double>(d[key]);
  } catch (const py::cast_error&) {
    throw InputError(fmt::format("{}[\"{}\"]: expected a float", what, key));
  }
}

}  // namespace

std::vector<std::string> joint_names() {
  std::vector<std::string> names;
  for (int i = 0; i < kJointCount; ++i) names.push_back(joint_name(i));
  return names;
}

std::vector<std::string> observation_names() {
  auto names = joint_names();
  for (const Leg leg : kAllLegs) names.push_back(fmt::format("contact.{}", leg_name(leg)));
  names.insert(names.end(), {"range.left", "range.right", "roll", "pitch", "yaw"});
  return names;
}

YAML::Node to_yaml(const py::handle& value, const std::string& where) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value)) return YAML::Node(std::to_string(value.cast<long long>()));
  if (py::isinstance<py::float_>(value)) return YAML::Node(float_text(value.cast<double>()));
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::hasattr(value, "dtype") && py::hasattr(value, "item") &&
      py::getattr(value, "ndim", py::int_(1)).cast<int>() == 0) {
    return to_yaml(value.attr("item")(), where);  // a numpy scalar
  }
  if (py::isinstance<py::dict>(value)) {
    YAML::Node node(YAML::NodeType::Map);
    for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(value)) {
      const auto key = py::str(k).cast<std::string>();
      node[key] = to_yaml(v, where + "." + key);
    }
    return node;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
      py::isinstance<py::array>(value)) {
    YAML::Node node(YAML::NodeType::Sequence);
    for (const auto& v : value) node.push_back(to_yaml(v, where));
    return node;
  }
  throw InputError(
      fmt::format("{}: a value of type {} is not a number, bool, str, list or dict", where,
                  py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>()));
}

std::vector<double> to_vector(const py::handle& obj, std::size_t n, std::string_view what) {
  const std::string expected = fmt::format("a float array of shape ({},)", n);
  const auto arr = as_float_array(obj, what, expected);
  if (arr.ndim() != 1 || static_cast<std::size_t>(arr.shape(0)) != n) {
    throw InputError(fmt::format("{}: expected {}, got shape {}", what, expected, shape_text(arr)));
  }
  const auto a = arr.unchecked<1>();
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = a(static_cast<py::ssize_t>(i));
  return out;
}

Matrix to_matrix(const py::handle& obj, std::size_t cols, std::string_view what) {
  const std::string expected =
      fmt::format("a float array of shape (T, {}){}", cols, cols == 1 ? " or (T,)" : "");
  const auto arr = as_float_array(obj, what, expected);
  const bool flat_ok = arr.ndim() == 1 && cols == 1;
  if (!flat_ok && (arr.ndim() != 2 || static_cast<std::size_t>(arr.shape(1)) != cols)) {
    throw InputError(fmt::format("{}: expected {}, got shape {}", what, expected, shape_text(arr)));
  }
  Matrix m;
  m.rows = static_cast<std::size_t>(arr.shape(0));
  m.cols = cols;
  m.values.resize(m.rows * cols);
  if (flat_ok) {
    const auto a = arr.unchecked<1>();
    for (std::size_t t = 0; t < m.rows; ++t) m.values[t] = a(static_cast<py::ssize_t>(t));
  } else {
    const auto a = arr.unchecked<2>();
    for (std::size_t t = 0; t < m.rows; ++t) {
      for (std::size_t j = 0; j < cols; ++j) {
        m.values[t * cols + j] = a(static_cast<py::ssize_t>(t), static_cast<py::ssize_t>(j));
      }
    }
  }
  return m;
}

py::array_t<double> to_array(const double* values, std::size_t n) {
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  std::copy(values, values + n, out.mutable_data());
  return out;
}

py::array_t<double> to_array(const double* values, std::size_t rows, std::size_t cols) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
  std::copy(values, values + rows * cols, out.mutable_data());
  return out;
}

void frame_to_values(const SensorFrame& frame, double* out) {
  out = std::copy(frame.joint_angle_rad.begin(), frame.joint_angle_rad.end(), out);
  out = std::copy(frame.foot_contact.begin(), frame.foot_contact.end(), out);
  out = std::copy(frame.range.begin(), frame.range.end(), out);
  out[0] = frame.roll_rad;
  out[1] = frame.pitch_rad;
  out[2] = frame.yaw_rad;
}

py::array_t<double> frame_to_array(const SensorFrame& frame) {
  py::array_t<double> out(kObservationSize);
  frame_to_values(frame, out.mutable_data());
  return out;
}

SensorFrame to_frame(const py::handle& obj, std::string_view what) {
  SensorFrame f;
  if (py::isinstance<py::dict>(obj)) {
    const auto d = py::reinterpret_borrow<py::dict>(obj);
    static const std::array<const char*, 7> kKeys = {
        "time_s", "joint_angle_rad", "foot_contact", "range", "roll_rad", "pitch_rad", "yaw_rad"};
    // The extra entries of an Env observation dict: accepted, not read by a controller.
    static const std::array<const char*, 5> kEnvKeys = {
        "joint_velocity_rad_s", "body_linear_velocity_m_s", "body_angular_velocity_rad_s",
        "body_quaternion", "foot_force_n"};
    for (const auto& kv : d) {
      const auto key = py::str(kv.first).cast<std::string>();
      if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end() &&
          std::find(kEnvKeys.begin(), kEnvKeys.end(), key) == kEnvKeys.end()) {
        throw InputError(fmt::format(
            "{}: unknown key \"{}\" (valid: time_s, joint_angle_rad, foot_contact, range, "
            "roll_rad, pitch_rad, yaw_rad)",
            what, key));
      }
    }
    read_field(d, "time_s", f.time_s, what);
    read_field(d, "joint_angle_rad", f.joint_angle_rad, what);
    read_field(d, "foot_contact", f.foot_contact, what);
    read_field(d, "range", f.range, what);
    read_field(d, "roll_rad", f.roll_rad, what);
    read_field(d, "pitch_rad", f.pitch_rad, what);
    read_field(d, "yaw_rad", f.yaw_rad, what);
    return f;
  }
  // An Env observation (kEnvObservationSize) starts with the sensor frame's entries.
  const bool env_obs = py::isinstance<py::array>(obj) &&
                       py::reinterpret_borrow<py::array>(obj).ndim() == 1 &&
                       py::reinterpret_borrow<py::array>(obj).shape(0) == kEnvObservationSize;
  auto v = to_vector(obj, env_obs ? kEnvObservationSize : kObservationSize, what);
  auto it = v.begin();
  it = std::next(it, kJointCount);
  std::copy(v.begin(), it, f.joint_angle_rad.begin());
  std::copy(it, it + kLegCount, f.foot_contact.begin());
  it += kLegCount;
  std::copy(it, it + kRangeSensorCount, f.range.begin());
  it += kRangeSensorCount;
  f.roll_rad = it[0];
  f.pitch_rad = it[1];
  f.yaw_rad = it[2];
  return f;
}

py::array_t<double> command_to_array(const MotorCommand& command) {
  return to_array(command.target_rad.data(), command.target_rad.size());
}

MotorCommand to_command(const py::handle& obj, std::string_view what) {
  MotorCommand c;
  if (py::isinstance<py::array_t<double>>(obj)) {  // fast path of Env.step
    const auto arr = py::reinterpret_borrow<py::array_t<double>>(obj);
    if (arr.ndim() == 1 && arr.shape(0) == kJointCount) {
      const auto a = arr.unchecked<1>();
      for (int i = 0; i < kJointCount; ++i) c.target_rad[static_cast<std::size_t>(i)] = a(i);
      return c;
    }
  }
  const auto v = to_vector(obj, kJointCount, what);
  std::copy(v.begin(), v.end(), c.target_rad.begin());
  return c;
}

}  // namespace neurohex::python
