/// neurohex.Controller: the adaptive controller of model.md §5 from a sensor array/dict to 19 joint
/// targets.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "controller_py.hpp"
#include "convert.hpp"
#include "neurohex/control/weights_file.hpp"
#include "neurohex/cpg/gait.hpp"
#include "neurohex/experiment/signals.hpp"

namespace neurohex::python {
namespace {

control::ControllerParams load_controller_params(const py::handle& params,
                                                 std::optional<bool> adaptation) {
  control::ControllerParams p;
  load_from_dict(params, "Controller.params", p);
  if (adaptation) p.ablation.adaptation = *adaptation;
  p.validate("Controller.params");
  return p;
}

/// Collects the controller's signals (experiment/signals.hpp) by name: a per-leg signal as an
/// array in leg order (R1 … L3), a single one as a float.
class TelemetryCollector final : public experiment::SignalVisitor {
 public:
  void operator()(const experiment::Signal& signal, std::string_view item, double value) override {
    if (item.empty()) {
      singles_.emplace_back(std::string(signal.name), value);
      return;
    }
    Leg leg = Leg::R1;
    if (!parse_leg(item, leg)) return;  // not a leg: the controller has no such signals
    per_leg_[std::string(signal.name)][static_cast<std::size_t>(leg_index(leg))] = value;
  }
  py::dict to_dict() const {
    py::dict d;
    for (const auto& [name, legs] : per_leg_) d[py::str(name)] = to_array(legs.data(), legs.size());
    for (const auto& [name, value] : singles_) d[py::str(name)] = value;
    return d;
  }

 private:
  std::map<std::string, std::array<double, kLegCount>> per_leg_;
  std::vector<std::pair<std::string, double>> singles_;
};

/// The novelty gate's state per leg (control/novelty_gate.hpp), arrays in leg order: whether
/// the forward model learned in the step, the gate's stride counters, how often it opened and
/// the last whole stride's RMS error and NRMSE (NaN before the first). "gate" (open, 0/1) is
/// one of the controller's signals.
void add_gate_state(const control::Controller& c, py::dict& d) {
  std::array<double, kLegCount> learned{}, openings{}, open_strides{}, mismatched{}, fitting{},
      strides{}, rms{}, nrmse{};
  for (std::size_t i = 0; i < kLegCount; ++i) {
    const control::NoveltyGateState& g = c.state().gates[i];
    learned[i] = c.telemetry().legs[i].learning ? 1.0 : 0.0;
    openings[i] = static_cast<double>(g.openings);
    open_strides[i] = g.open ? g.open_strides : 0.0;
    mismatched[i] = g.mismatched_run;
    fitting[i] = g.fitting_run;
    strides[i] = g.count;
    const auto last = static_cast<std::size_t>((g.head + control::kMaxGateStrides - 1) %
                                               control::kMaxGateStrides);
    rms[i] = g.count > 0 ? g.history[last].rms : std::nan("");
    nrmse[i] = g.count > 0 ? g.history[last].nrmse : std::nan("");
  }
  const auto put = [&d](const char* key, const std::array<double, kLegCount>& v) {
    d[key] = to_array(v.data(), v.size());
  };
  d["gate_enabled"] = c.params().gate.enabled;
  put("learned", learned);
  put("gate_openings", openings);
  put("gate_open_strides", open_strides);
  put("gate_mismatched_strides", mismatched);
  put("gate_fitting_strides", fitting);
  put("gate_strides_kept", strides);
  put("gate_last_stride_rms", rms);
  put("gate_last_stride_nrmse", nrmse);
}

/// Telemetry of the last step: every controller signal under its CSV name (docs/signals.md),
/// plus the older names: target (= foot), prediction (= pred), error (= error_raw),
/// filtered_error (= error_filtered), bj_command (network units) and adaptive_event.
py::dict telemetry(const control::Controller& c) {
  const auto& t = c.telemetry();
  TelemetryCollector collect;
  experiment::visit_controller_signals(t, c.params().cpg.joints.bj_range_deg, collect);
  py::dict d = collect.to_dict();
  d["target"] = d["foot"];
  d["prediction"] = d["pred"];
  d["error"] = d["error_raw"];
  d["filtered_error"] = d["error_filtered"];
  d["bj_command"] = t.bj_command;
  d["adaptive_event"] = t.adaptive_event;
  add_gate_state(c, d);
  return d;
}

void save_controller_weights(const PyController& c, const std::string& path) {
  control::save_weights(path, c.controller().network_ptrs(),
                        R"({"written_by": "neurohex python"})");
}

}  // namespace

PyController::PyController(const std::string& gait, std::uint64_t seed,
                           const std::optional<std::string>& weights, const py::handle& params,
                           std::optional<bool> adaptation, std::optional<bool> learning) {
  const auto p = load_controller_params(params, adaptation);
  const auto g = cpg::parse_gait(gait);
  if (weights) {
    controller_ = std::make_shared<control::Controller>(
        p, g, control::forward_models(p.forward_model, control::load_weights(*weights)));
  } else {
    controller_ = std::make_shared<control::Controller>(p, g, seed);
  }
  if (learning) controller_->set_learning(*learning);
}

PyController::PyController(const control::ControllerParams& params, cpg::Gait gait,
                           std::uint64_t seed)
    : controller_(std::make_shared<control::Controller>(params, gait, seed)) {}

void bind_controller(py::module_& m) {
  py::class_<PyController, std::shared_ptr<PyController>>(
      m, "Controller",
      R"(The adaptive controller (model.md §5): CPG + six reservoir forward models +
reflexes + backbone control, one step per 1/27 s.

Controller(gait="tetrapod", seed=1, weights=None, params=None, adaptation=None, learning=None)
  weights:    a weights file (`neurohex train`); without it six fresh reservoirs are drawn
              from `seed` and learn online.
  params:     nested dict of control::ControllerParams keys (cpg, forward_model, reflexes, gap,
              climb, behaviours, ablation).
  adaptation: False = the pure CPG (params.ablation.adaptation).
  learning:   overrides the default (on when fresh, off with weights).)")
      .def(py::init<const std::string&, std::uint64_t, const std::optional<std::string>&,
                    const py::handle&, std::optional<bool>, std::optional<bool>>(),
           py::arg("gait") = "tetrapod", py::arg("seed") = 1, py::arg("weights") = py::none(),
           py::arg("params") = py::none(), py::arg("adaptation") = py::none(),
           py::arg("learning") = py::none())
      .def(
          "step",
          [](PyController& c, const py::handle& sensors) {
            return command_to_array(c.step(to_frame(sensors, "Controller.step: sensors")));
          },
          py::arg("sensors"),
          "One control step from an observation (shape (30,), neurohex.OBSERVATION_NAMES) or a "
          "dict of SensorFrame fields; returns the 19 joint targets (radians).")
      .def("reset", &PyController::reset,
           "New episode: CPG, filters, integrators, backbone control and fault monitor restart, "
           "the reservoirs return to the state the controller started from; learned weights "
           "and the learning switch are kept.")
      .def(
          "set_gait", [](PyController& c, const std::string& g) { c.set_gait(cpg::parse_gait(g)); },
          py::arg("gait"))
      .def_property_readonly(
          "gait", [](const PyController& c) { return std::string(cpg::gait_name(c.gait())); })
      .def_property("learning", &PyController::learning, &PyController::set_learning)
      .def_property_readonly(
          "telemetry", [](const PyController& c) { return telemetry(c.controller()); },
          "The controller's signals of the last step under their series.csv names (per-leg "
          "signals as arrays R1 … L3, docs/signals.md), plus the older keys target, prediction, "
          "error (the raw error), filtered_error, bj_command (network units), adaptive_event, and "
          "the novelty gate's state: gate_enabled, learned, gate_openings, gate_open_strides, "
          "gate_mismatched_strides, gate_fitting_strides, gate_strides_kept, "
          "gate_last_stride_rms, gate_last_stride_nrmse (docs/python.md).")
      .def_property_readonly(
          "params", [](const PyController& c) { return params_to_dict(c.controller().params()); })
      .def("save_weights", &save_controller_weights, py::arg("path"),
           "Writes the six forward models as a weights file (control/weights_file.hpp).");
}

}  // namespace neurohex::python
