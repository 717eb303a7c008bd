#pragma once
/// @file bindings.hpp
/// One function per part of the Python module; module.cpp calls them in order.
#include <pybind11/pybind11.h>

namespace neurohex::python {

namespace py = pybind11;

/// neurohex.Reservoir, neurohex.nrmse, neurohex.train_length (bind_reservoir.cpp).
void bind_reservoir(py::module_& m);
/// neurohex.Cpg, neurohex.gait_mi, neurohex.GAITS (bind_cpg.cpp).
void bind_cpg(py::module_& m);
/// neurohex.Controller (bind_controller.cpp).
void bind_controller(py::module_& m);
/// neurohex.Env (bind_env.cpp).
void bind_env(py::module_& m);
/// MuJoCo access on neurohex._core.Env (bind_mujoco.cpp); after bind_env.
void bind_mujoco(py::module_& m);
/// neurohex.EnvState, Env state methods, Controller copies (bind_state.cpp); after both.
void bind_state(py::module_& m);
/// neurohex._bench_world_steps, neurohex._bench_env_steps (bench.cpp).
void bind_bench(py::module_& m);

}  // namespace neurohex::python
