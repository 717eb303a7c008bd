/// neurohex.Reservoir: reservoir::Esn with numpy in and out, parameters as flat keyword
/// arguments (docs/python.md "Reservoir parameters"):
///   reservoir.<key> → <key>            size, spectral_radius, leak, leak_convention, ...
///   ip.<key>        → ip_<key>         ip_rule, ip_eta, ip_schedule, ip_warmup_steps, ...
///   rls.<key>       → rls_<key>        rls_forgetting, rls_beta, rls_forgetting_mode, ...
///   readout.<key>   → readout_<key>    readout_mode
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cmath>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/reservoir/esn.hpp"
#include "neurohex/reservoir/evaluate.hpp"
#include "neurohex/reservoir/model_file.hpp"

namespace neurohex::python {
namespace {

using reservoir::Esn;
using reservoir::EsnParams;

/// Collects the field names of one Params section.
struct NameCollector {
  std::vector<std::string> names;
  template <class T>
  void operator()(std::string_view key, T&) {
    names.emplace_back(key);
  }
};

/// One flat keyword: its section in EsnParams and its key there.
struct FlatKey {
  std::string flat;
  std::string section;
  std::string key;
};

template <class P>
void add_section(std::vector<FlatKey>& out, const std::string& section, const std::string& prefix,
                 P params) {
  NameCollector c;
  params.visit_fields(c);
  for (const auto& k : c.names) out.push_back({prefix + k, section, k});
}

/// Every keyword Reservoir() accepts, in EsnParams order.
const std::vector<FlatKey>& flat_keys() {
  static const std::vector<FlatKey> keys = [] {
    std::vector<FlatKey> k;
    const EsnParams p;
    add_section(k, "reservoir", "", p.reservoir);
    add_section(k, "ip", "ip_", p.ip);
    add_section(k, "rls", "rls_", p.rls);
    add_section(k, "readout", "readout_", p.readout);
    return k;
  }();
  return keys;
}

std::string flat_key_list() {
  std::string s;
  for (const auto& k : flat_keys()) s += (s.empty() ? "" : ", ") + k.flat;
  return s;
}

constexpr const char* kWhere = "Reservoir";

/// EsnParams from flat keyword arguments, through load_params (same checks as a YAML file).
EsnParams params_from_kwargs(const py::kwargs& kwargs) {
  YAML::Node node(YAML::NodeType::Map);
  for (const auto& [k, v] : kwargs) {
    const auto flat = py::str(k).cast<std::string>();
    const auto it = std::find_if(flat_keys().begin(), flat_keys().end(),
                                 [&](const FlatKey& f) { return f.flat == flat; });
    if (it == flat_keys().end()) {
      throw InputError(
          fmt::format("{}: unknown parameter \"{}\" (valid: inputs, outputs, seed, {})", kWhere,
                      flat, flat_key_list()));
    }
    node[it->section][it->key] = to_yaml(v, std::string(kWhere) + "." + flat);
  }
  EsnParams params;
  load_params(node, kWhere, params);
  params.validate(kWhere);
  return params;
}

/// The params as flat keywords (the inverse of params_from_kwargs).
py::dict params_to_flat_dict(const EsnParams& params) {
  const auto nested = params_to_dict(params);
  py::dict flat;
  for (const auto& k : flat_keys()) {
    flat[py::str(k.flat)] = nested[py::str(k.section)][py::str(k.key)];
  }
  return flat;
}

/// The largest Reservoir() the module builds: inputs and outputs at most kMaxReservoirSize
/// (as the CLI and the model and weights loaders allow), and at most kMaxStoredNumbers numbers
/// in its matrices (W, W_in, W_out and the RLS covariances: one size × size matrix per output,
/// or one shared) — 2·10⁸ doubles are 1.6 GB. Reservoir(outputs=10**6) would otherwise
/// allocate 7 GB before anything is checked.
constexpr double kMaxStoredNumbers = 2e8;

Esn make_esn(int inputs, int outputs, std::uint64_t seed, const py::kwargs& kwargs) {
  const EsnParams params = params_from_kwargs(kwargs);
  for (const auto& [name, value] : {std::pair{"inputs", inputs}, {"outputs", outputs}}) {
    if (value < 1 || value > reservoir::kMaxReservoirSize) {
      throw InputError(fmt::format("{}: {} = {} is outside [1, {}]", kWhere, name, value,
                                   reservoir::kMaxReservoirSize));
    }
  }
  const double n = params.reservoir.size;
  const double covariances =
      params.readout.mode == reservoir::ReadoutMode::PaperSum ? 1.0 : static_cast<double>(outputs);
  const double numbers = n * n * (1.0 + covariances) + n * (inputs + outputs);
  if (numbers > kMaxStoredNumbers) {
    throw InputError(fmt::format(
        "{}: size = {}, inputs = {}, outputs = {} need {:.3g} stored numbers, more than the {:.0g} "
        "allowed (1.6 GB); use fewer outputs or a smaller reservoir",
        kWhere, params.reservoir.size, inputs, outputs, numbers, kMaxStoredNumbers));
  }
  return Esn(params, inputs, outputs, seed);
}

/// Refuses NaN and Inf in data given to the network (it would stay NaN for good).
void require_finite(std::span<const double> values, std::string_view what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw NumericalError(
          fmt::format("{}: value {} is {} (inputs and targets must be finite; "
                      "the network was not changed)",
                      what, i, values[i]));
    }
  }
}

/// After a step: a state or prediction that is no longer finite is reported, never returned.
double checked_prediction(const Esn& esn, int active, std::string_view what) {
  const double y = esn.predict(active);
  const auto& x = esn.reservoir().state();
  if (!std::isfinite(y) || !x.allFinite()) {
    throw NumericalError(fmt::format(
        "{}: the network's state or prediction is no longer finite (call reset_state() or "
        "build a new Reservoir)",
        what));
  }
  return y;
}

/// One input sample as a vector of inputs() values (a float is accepted for one input).
std::vector<double> sample(const Esn& esn, const py::handle& u) {
  if (esn.inputs() == 1 && (py::isinstance<py::float_>(u) || py::isinstance<py::int_>(u))) {
    const std::vector<double> v = {u.cast<double>()};
    require_finite(v, "Reservoir: u");
    return v;
  }
  auto v = to_vector(u, static_cast<std::size_t>(esn.inputs()), "Reservoir: u");
  require_finite(v, "Reservoir: u");
  return v;
}

void check_active(const Esn& esn, int active) {
  if (active < 0 || active >= esn.outputs()) {
    throw InputError(fmt::format("Reservoir: active = {} is outside 0..{} (the outputs)", active,
                                 esn.outputs() - 1));
  }
}

py::array_t<double> eigen_matrix(const Eigen::MatrixXd& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto a = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) a(i, j) = m(i, j);
  }
  return out;
}

py::array_t<double> eigen_vector(const Eigen::VectorXd& v) {
  return to_array(v.data(), static_cast<std::size_t>(v.size()));
}

py::object run_series(Esn& esn, const py::handle& u_obj, int active, bool with_states) {
  check_active(esn, active);
  const auto u = to_matrix(u_obj, static_cast<std::size_t>(esn.inputs()), "Reservoir.run: U");
  require_finite(u.values, "Reservoir.run: U");
  const auto n = static_cast<std::size_t>(esn.size());
  std::vector<double> predictions(u.rows);
  std::vector<double> states(with_states ? u.rows * n : 0);
  {
    py::gil_scoped_release release;
    for (std::size_t t = 0; t < u.rows; ++t) {
      esn.step(std::span<const double>(u.row(t), u.cols));
      predictions[t] = esn.predict(active);
      if (with_states) {
        const auto& x = esn.reservoir().state();
        std::copy(x.data(), x.data() + x.size(), states.begin() + static_cast<long>(t * n));
      }
    }
  }
  auto p = to_array(predictions.data(), predictions.size());
  require_finite(predictions, "Reservoir.run: prediction");
  if (!with_states) return p;
  return py::make_tuple(p, to_array(states.data(), u.rows, n));
}

py::array_t<double> fit_series(Esn& esn, const py::handle& u_obj, const py::handle& d_obj,
                               int active) {
  check_active(esn, active);
  if (!esn.learning()) {
    throw InputError("Reservoir.fit: learning is off (set reservoir.learning = True to train)");
  }
  const auto u = to_matrix(u_obj, static_cast<std::size_t>(esn.inputs()), "Reservoir.fit: U");
  const auto d = to_matrix(d_obj, 1, "Reservoir.fit: D");
  require_finite(u.values, "Reservoir.fit: U");
  require_finite(d.values, "Reservoir.fit: D");
  if (d.rows != u.rows) {
    throw InputError(fmt::format(
        "Reservoir.fit: U has {} rows but D has {}; they must be equally long", u.rows, d.rows));
  }
  std::vector<double> predictions(u.rows);
  {
    py::gil_scoped_release release;
    for (std::size_t t = 0; t < u.rows; ++t) {
      esn.step(std::span<const double>(u.row(t), u.cols));
      predictions[t] = esn.predict(active);
      esn.train(active, d.values[t]);
    }
  }
  checked_prediction(esn, active, "Reservoir.fit");
  return to_array(predictions.data(), predictions.size());
}

const char* kReservoirDoc =
    R"(An echo state network forward model (C++ reservoir::Esn, model.md §3).

Reservoir(inputs=1, outputs=1, seed=1, **params)

Parameters are the C++ EsnParams keys, flattened: reservoir.<key> as <key> (size,
spectral_radius, density, input_density, input_scale, state_bias, leak, leak_convention,
input_filter), ip.<key> as ip_<key> (ip_rule, ip_eta, ip_schedule, ip_warmup_steps, ...),
rls.<key> as rls_<key> (rls_forgetting, rls_beta, ...), readout.mode as readout_mode.
Bad values raise ValueError with the C++ message. The same seed gives the same network as
`neurohex fm eval --seed`.)";

}  // namespace

void bind_reservoir(py::module_& m) {
  py::class_<Esn>(m, "Reservoir", kReservoirDoc)
      .def(py::init(&make_esn), py::arg("inputs") = 1, py::arg("outputs") = 1, py::arg("seed") = 1)
      .def(
          "step",
          [](Esn& e, const py::handle& u, int active) {
            check_active(e, active);
            const auto v = sample(e, u);
            e.step(std::span<const double>(v));
            return checked_prediction(e, active, "Reservoir.step");
          },
          py::arg("u"), py::arg("active") = 0,
          "One state update with input u (a float, or shape (inputs,)); returns the prediction "
          "of output `active` (the readout mode's rule). Runs IP while learning.")
      .def(
          "train",
          [](Esn& e, const py::handle& u, double d, int active) {
            check_active(e, active);
            const auto v = sample(e, u);
            require_finite(std::span<const double>(&d, 1), "Reservoir.train: d");
            e.step(std::span<const double>(v));
            const double y = checked_prediction(e, active, "Reservoir.train");
            e.train(active, d);
            checked_prediction(e, active, "Reservoir.train");
            return y;
          },
          py::arg("u"), py::arg("d"), py::arg("active") = 0,
          "One online step: step(u), then one RLS update of output `active` toward d. Returns "
          "the prediction made before the update. Does nothing to the weights while learning "
          "is off.")
      .def(
          "predict",
          [](const Esn& e, int active) {
            check_active(e, active);
            return e.predict(active);
          },
          py::arg("active") = 0, "The prediction of output `active` for the current state.")
      .def("run", &run_series, py::arg("U"), py::arg("active") = 0,
           py::arg("return_states") = false,
           "Steps through U (shape (T, inputs); (T,) for one input) and returns the T "
           "predictions of output `active`; with return_states=True also the states (T, size). "
           "Learns (IP) only if learning is on; the state continues from where it is.")
      .def("fit", &fit_series, py::arg("U"), py::arg("D"), py::arg("active") = 0,
           "Online training over a series, one step at a time (as `neurohex fm eval` trains): "
           "U (T, inputs), D (T,) or (T, 1). Returns the T predictions made before each update.")
      .def_property("learning", &Esn::learning, &Esn::set_learning,
                    "True: IP (by its schedule) and RLS adapt; False: frozen.")
      .def("reset_state", &Esn::reset_state,
           "Clears the state and the input filter; keeps every learned weight.")
      .def_property_readonly("size", &Esn::size)
      .def_property_readonly("inputs", &Esn::inputs)
      .def_property_readonly("outputs", &Esn::outputs)
      .def_property_readonly("seed", &Esn::seed)
      .def_property_readonly("learning_steps", &Esn::learning_steps)
      .def_property_readonly(
          "params", [](const Esn& e) { return params_to_flat_dict(e.params()); },
          "The parameters as the flat keywords Reservoir() takes.")
      .def_property_readonly(
          "state", [](const Esn& e) { return eigen_vector(e.reservoir().state()); },
          "x(t), shape (size,) (a copy).")
      .def_property_readonly(
          "readout_weights", [](const Esn& e) { return eigen_matrix(e.readout().weights()); },
          "W_out, shape (outputs, size) (a copy).")
      .def_property_readonly(
          "weights", [](const Esn& e) { return eigen_matrix(e.reservoir().weights()); },
          "W, shape (size, size), scaled to the spectral radius (a copy).")
      .def_property_readonly(
          "input_weights", [](const Esn& e) { return eigen_matrix(e.reservoir().input_weights()); },
          "W_in, shape (size, inputs) (a copy).")
      .def(
          "save", [](const Esn& e, const std::string& path) { reservoir::save_model(path, e); },
          py::arg("path"), "Writes the model file (JSON, reservoir/model_file.hpp), atomically.")
      .def_static(
          "load", [](const std::string& path) { return reservoir::load_model(path); },
          py::arg("path"), "Reads a model file written by save() or `neurohex fm eval --save`.")
      .def("to_json", &reservoir::model_to_json, "The model file's text.")
      .def_static(
          "from_json",
          [](const std::string& text) { return reservoir::model_from_json(text, "from_json"); },
          py::arg("text"))
      .def("__repr__", [](const Esn& e) {
        return fmt::format("Reservoir(inputs={}, outputs={}, seed={}, size={}, learning={})",
                           e.inputs(), e.outputs(), e.seed(), e.size(),
                           e.learning() ? "True" : "False");
      });

  m.def(
      "nrmse",
      [](const py::handle& p, const py::handle& t) {
        const auto pm = to_matrix(p, 1, "nrmse: prediction");
        const auto tm = to_matrix(t, 1, "nrmse: target");
        for (const auto* mat : {&pm, &tm}) {
          for (const double v : mat->values) {
            if (!std::isfinite(v)) {
              throw InputError(fmt::format("nrmse: the {} holds {}; both must be finite",
                                           mat == &pm ? "prediction" : "target", v));
            }
          }
        }
        const double e = reservoir::nrmse(pm.values, tm.values);
        if (!std::isfinite(e)) {
          throw NumericalError("nrmse: the target is constant (zero variance): NRMSE undefined");
        }
        return e;
      },
      py::arg("prediction"), py::arg("target"),
      "RMSE / population std of the target, computed as `neurohex fm eval` does.");
  m.def(
      "read_series",
      [](const std::string& path) {
        const auto v = read_series(path);
        return to_array(v.data(), v.size());
      },
      py::arg("path"),
      "A one-number-per-line file as a float array, parsed as the C++ tools parse it.");
  m.def("train_length", &reservoir::train_length, py::arg("length"), py::arg("train_fraction"),
        "Training steps of `neurohex fm eval` for a series length and --train-fraction.");
}

}  // namespace neurohex::python
