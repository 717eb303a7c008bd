/// Save, restore and copy: neurohex._core.EnvState, Env._get_state/_set_state and their
/// bytes (env_state.hpp); copy/deepcopy of neurohex.Controller and neurohex.Reservoir (a C++
/// copy: every weight, reservoir state, CPG phase and filter) and their pickle (the same
/// complete state as bytes, state_codec.hpp). Added to the classes bind_reservoir.cpp,
/// bind_env.cpp and bind_controller.cpp define.
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "bindings.hpp"
#include "controller_py.hpp"
#include "env.hpp"
#include "env_state.hpp"
#include "state_codec.hpp"

namespace neurohex::python {

void bind_state(py::module_& m) {
  py::class_<EnvState>(m, "EnvState",
                       "A saved Env (opaque): Env.get_state() / Env.set_state(state).")
      .def_property_readonly("steps", [](const EnvState& s) { return s.metrics.steps; })
      .def_property_readonly("seed", [](const EnvState& s) { return s.episode_seed; });
  auto env = py::reinterpret_borrow<py::class_<Env>>(m.attr("Env"));
  env.def("_get_state", [](const Env& e) { return e.save_state(); })
      .def("_set_state", [](Env& e, const EnvState& s) { e.restore_state(s); })
      .def("_state_to_bytes",
           [](const Env& e, const EnvState& s) { return py::bytes(env_state_to_bytes(e, s)); })
      .def("_state_from_bytes", [](const Env& e, const py::bytes& b) {
        return env_state_from_bytes(e, std::string(b));
      });
  auto controller = py::reinterpret_borrow<py::class_<PyController, std::shared_ptr<PyController>>>(
      m.attr("Controller"));
  controller.def("__copy__", [](const PyController& c) { return c.clone(); })
      .def(
          "__deepcopy__", [](const PyController& c, const py::dict&) { return c.clone(); },
          py::arg("memo"))
      .def(py::pickle(
          [](const PyController& c) { return py::bytes(controller_to_bytes(c.controller())); },
          [](const py::bytes& b) {
            return std::make_shared<PyController>(
                std::make_shared<control::Controller>(controller_from_bytes(std::string(b))));
          }));
  auto esn = py::reinterpret_borrow<py::class_<reservoir::Esn>>(m.attr("Reservoir"));
  esn.def("__copy__", [](const reservoir::Esn& e) { return reservoir::Esn(e); })
      .def(
          "__deepcopy__",
          [](const reservoir::Esn& e, const py::dict&) { return reservoir::Esn(e); },
          py::arg("memo"))
      .def(py::pickle([](const reservoir::Esn& e) { return py::bytes(esn_to_bytes(e)); },
                      [](const py::bytes& b) { return esn_from_bytes(std::string(b)); }));
}

}  // namespace neurohex::python
