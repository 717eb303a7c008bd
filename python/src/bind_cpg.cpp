/// neurohex.Cpg: the pure CPG of model.md §2 (cpg::Cpg), from MI (a gait) and the measured yaw to
/// 19 joint targets.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <optional>
#include <string>

#include "bindings.hpp"
#include "convert.hpp"
#include "neurohex/cpg/cpg.hpp"
#include "neurohex/cpg/gait.hpp"

namespace neurohex::python {
namespace {

/// The Python-facing CPG: validated params, the requested MI, and the state.
class PyCpg {
 public:
  PyCpg(const std::string& gait, std::optional<double> mi, const py::handle& params)
      : params_(load(params)), mi_(mi ? *mi : cpg::gait_mi(cpg::parse_gait(gait))) {
    cpg::require_valid_mi("Cpg", "mi", mi_);
    cpg_.emplace(params_, mi_);
    input_.mi = mi_;
  }

  py::array_t<double> step(const py::handle& sensors, std::optional<double> mi) {
    if (mi) {
      cpg::require_valid_mi("Cpg.step", "mi", *mi);
      input_.mi = *mi;
    }
    if (!sensors.is_none()) input_.yaw_rad = to_frame(sensors, "Cpg.step: sensors").yaw_rad;
    return command_to_array(cpg_->step(input_).command);
  }

  void reset(std::optional<double> mi) {
    if (mi) {
      cpg::require_valid_mi("Cpg.reset", "mi", *mi);
      mi_ = *mi;
    }
    input_ = cpg::CpgInput{};
    input_.mi = mi_;
    cpg_->reset(mi_);
  }

  void set_gait(const std::string& gait) { input_.mi = cpg::gait_mi(cpg::parse_gait(gait)); }

  const cpg::CpgOutput& output() const { return cpg_->output(); }
  double requested_mi() const { return input_.mi; }
  py::dict params() const { return params_to_dict(params_); }

 private:
  static cpg::CpgParams load(const py::handle& params) {
    cpg::CpgParams p;
    load_from_dict(params, "Cpg.params", p);
    p.validate("Cpg.params");
    return p;
  }

  cpg::CpgParams params_;
  double mi_;
  std::optional<cpg::Cpg> cpg_;
  cpg::CpgInput input_;
};

}  // namespace

void bind_cpg(py::module_& m) {
  py::list gaits;
  for (const auto& [g, name] : cpg::enum_names(cpg::Gait{}))
    gaits.append(py::str(std::string(name)));
  m.attr("GAITS") = gaits;
  m.def(
      "gait_mi", [](const std::string& gait) { return cpg::gait_mi(cpg::parse_gait(gait)); },
      py::arg("gait"), "MI of a gait preset (model.md §2.2).");

  py::class_<PyCpg>(m, "Cpg", R"(The CPG of model.md §2: MI → 19 joint targets (radians).

Cpg(gait="wave", mi=None, params=None): mi overrides the gait's preset; params is a nested
dict of cpg::CpgParams keys (the `cpg:` section of a config file).)")
      .def(py::init<const std::string&, std::optional<double>, const py::handle&>(),
           py::arg("gait") = "wave", py::arg("mi") = py::none(), py::arg("params") = py::none())
      .def("step", &PyCpg::step, py::arg("sensors") = py::none(), py::arg("mi") = py::none(),
           "One control step. `sensors` (an observation array or dict, optional) feeds the "
           "measured yaw to the heading keeper; `mi` changes the requested MI (slewed). "
           "Returns the 19 joint targets, shape (19,).")
      .def("reset", &PyCpg::reset, py::arg("mi") = py::none(),
           "Back to t = 0 (all legs in stance), at the start MI (or `mi`).")
      .def("set_gait", &PyCpg::set_gait, py::arg("gait"),
           "Requests a gait's MI; the effective MI follows smoothly.")
      .def_property_readonly(
          "stance",
          [](const PyCpg& c) {
            const auto& s = c.output().stance;
            return std::vector<bool>(s.begin(), s.end());
          },
          "Stance flags of the last step, legs R1 R2 R3 L1 L2 L3.")
      .def_property_readonly(
          "efference_copy",
          [](const PyCpg& c) {
            const auto& e = c.output().efference_copy;
            return to_array(e.data(), e.size());
          },
          "Clamped CTr signals of the last step (network units), shape (6,).")
      .def_property_readonly(
          "mi", [](const PyCpg& c) { return c.output().mi; }, "Effective MI of the last step.")
      .def_property_readonly("requested_mi", &PyCpg::requested_mi)
      .def_property_readonly("params", &PyCpg::params, "The params as a nested dict.");
}

}  // namespace neurohex::python
