/// The extension module neurohex._core (re-exported by python/neurohex/__init__.py).
///
/// Errors: neurohex::InputError → ValueError (same message); sim::SimulationError →
/// neurohex.SimulationError; other NumericalError → neurohex.NumericalError (both
/// RuntimeError); render::RenderError → neurohex.RenderError (RuntimeError).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/render/renderer.hpp"
#include "neurohex/sim/world.hpp"

#ifndef NEUROHEX_VERSION
#error "python/CMakeLists.txt defines NEUROHEX_VERSION (the project version)"
#endif

namespace neurohex::python {
namespace {

void register_errors(py::module_& m) {
  static py::exception<NumericalError> numerical(m, "NumericalError", PyExc_RuntimeError);
  static py::exception<sim::SimulationError> simulation(m, "SimulationError", numerical.ptr());
  static py::exception<render::RenderError> rendering(m, "RenderError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const sim::SimulationError& e) {
      simulation(e.what());
    } catch (const NumericalError& e) {
      numerical(e.what());
    } catch (const render::RenderError& e) {
      rendering(e.what());
    }
  });
}

}  // namespace
}  // namespace neurohex::python

PYBIND11_MODULE(_core, m) {
  namespace nhp = neurohex::python;
  m.doc() = "neurohex C++ core: reservoir, CPG, controller and the simulated AMOS-II";
  nhp::register_errors(m);
  m.attr("JOINT_NAMES") = nhp::joint_names();
  m.attr("OBSERVATION_NAMES") = nhp::observation_names();
  m.attr("CONTROL_STEP_S") = neurohex::kControlStepS;
  m.attr("__version__") = NEUROHEX_VERSION;
  m.attr("MUJOCO_VERSION") = mj_versionString();
  nhp::bind_reservoir(m);
  nhp::bind_cpg(m);
  nhp::bind_controller(m);
  nhp::bind_env(m);
  nhp::bind_mujoco(m);
  nhp::bind_state(m);
  nhp::bind_bench(m);
}
