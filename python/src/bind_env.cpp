/// neurohex.Env: the simulated AMOS-II in Gymnasium's convention (no Gymnasium dependency).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "env.hpp"
#include "neurohex/control/gait_selector.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"
#include "neurohex/cpg/gait.hpp"
#include "neurohex/experiment/run_config.hpp"
#include "neurohex/experiment/summary.hpp"
#include "neurohex/sim/changes.hpp"

namespace neurohex::python {
namespace {

/// Sets the Env's built-in controller: none, the CLI's pure CPG ("cpg"), a fresh learning
/// adaptive controller ("adaptive") or the user's neurohex.Controller.
void set_controller(const py::handle& controller, std::uint64_t seed, EnvConfig& c) {
  if (controller.is_none()) return;
  if (py::isinstance<PyController>(controller)) {
    c.controller = controller.cast<std::shared_ptr<PyController>>();
    return;
  }
  if (py::isinstance<py::str>(controller)) {
    const auto name = controller.cast<std::string>();
    if (name == "cpg") {
      c.pure_cpg = true;
      return;
    }
    if (name == "adaptive") {
      c.controller = std::make_shared<PyController>(control::ControllerParams{}, c.gait, seed);
      return;
    }
    throw InputError(
        fmt::format("Env: controller = \"{}\" is unknown (valid: None, \"cpg\", \"adaptive\", or a "
                    "neurohex.Controller)",
                    name));
  }
  throw InputError("Env: controller must be None, \"cpg\", \"adaptive\" or a neurohex.Controller");
}

/// Env(changes=[...]): body, sensor and ground changes in the CLI's --change syntax, checked by
/// the CLI's parser (sim/changes.hpp) alone first, so a message names the keyword; then added
/// after those of world["changes"], as `neurohex run --change` adds to the config's.
void add_changes(const py::handle& changes, EnvConfig& c) {
  if (changes.is_none()) return;
  if (py::isinstance<py::str>(changes) || !py::isinstance<py::sequence>(changes)) {
    throw InputError(
        "Env: changes must be a list of change specs (the --change syntax, e.g. "
        "[\"foot-gain:L1:0.5@40\"]), not a single string or another type");
  }
  std::vector<std::string> specs;
  for (const auto& item : changes) {
    if (!py::isinstance<py::str>(item)) {
      throw InputError(
          fmt::format("Env: changes[{}] must be a string (a --change spec), got {}", specs.size(),
                      py::str(py::type::of(item).attr("__name__")).cast<std::string>()));
    }
    specs.push_back(item.cast<std::string>());
  }
  sim::parse_changes(specs, c.world.robot, c.world.terrain.kind, "Env: changes");
  c.world.changes.insert(c.world.changes.end(), specs.begin(), specs.end());
}

EnvConfig make_config(const std::string& scenario, const std::optional<std::string>& gait,
                      std::uint64_t seed, const py::handle& controller, const py::handle& world,
                      int width, int height, const py::handle& camera, const py::handle& changes,
                      const py::kwargs& terrain) {
  EnvConfig c;
  load_from_dict(world, "Env.world", c.world);
  c.world.terrain.kind = sim::parse_terrain(scenario);
  if (terrain.contains("kind")) {
    throw InputError("Env: give the terrain kind as scenario=..., not kind=...");
  }
  load_params(to_yaml(terrain, "Env"), "Env (terrain keywords)", c.world.terrain);
  add_changes(changes, c);
  c.world.validate("Env");
  if (gait && *gait == experiment::kAutoGait) {
    c.auto_gait = true;
    c.gait = control::GaitSelectorParams{}.cruise_gait;
  } else {
    c.gait = gait ? cpg::parse_gait(*gait) : experiment::default_gait(c.world.terrain.kind);
  }
  c.seed = seed;
  require_in("Env", "render_width", width, 1, render::kMaxImageSide);
  require_in("Env", "render_height", height, 1, render::kMaxImageSide);
  c.render_width = width;
  c.render_height = height;
  load_from_dict(camera, "Env.camera", c.camera);
  set_controller(controller, seed, c);
  if (c.auto_gait) {
    if (!c.controller) {
      throw InputError(
          "Env: gait=\"auto\" needs the adaptive controller (the behaviour selector switches its "
          "gait): pass controller=neurohex.Controller(weights=...) or controller=\"adaptive\"");
    }
    c.controller->set_gait(c.gait);  // throws when its forward models lack the cruise gait
  }
  return c;
}

/// Writes summary.json's outcome fields (experiment/summary.hpp) into a dict: None for an
/// empty optional.
struct InfoWriter {
  py::dict& out;
  template <class T>
  void operator()(const char* name, const T& value) {
    out[name] = value;
  }
  template <class T>
  void operator()(const char* name, const std::optional<T>& value) {
    out[name] = value ? py::cast(*value) : py::none();
  }
};

/// The run summary so far: summary.json's outcome fields (one list, summary.hpp), then what an
/// Env adds: unstable and failure (summary.json's status and error), and the older names
/// time_s (= sim_time_s) and reached_at_s (= success_time_s).
py::dict info(const Env& env) {
  const auto& m = env.metrics();
  experiment::RunOutcome o;
  o.steps = m.steps;
  o.sim_time_s = m.time_s;
  o.metrics.distance_m = m.distance_m;
  o.metrics.lateral_drift_m = m.lateral_drift_m;
  o.metrics.heading_change_deg = m.heading_change_deg;
  o.metrics.max_roll_deg = m.max_roll_deg;
  o.metrics.max_pitch_deg = m.max_pitch_deg;
  o.metrics.energy_j = m.energy_j;
  o.metrics.cost_of_transport = m.cost_of_transport;
  o.flipped = m.flipped;
  o.success = m.success;
  o.success_time_s = m.reached_at_s;
  py::dict d;
  InfoWriter writer{d};
  experiment::visit_outcome_fields(o, writer);
  d["unstable"] = m.unstable;
  d["failure"] = m.failure;
  d["time_s"] = m.time_s;
  d["reached_at_s"] = d["success_time_s"];
  return d;
}

py::tuple step(Env& env, const py::handle& action) {
  EnvStep r;
  if (action.is_none()) {
    py::gil_scoped_release release;
    r = env.step(nullptr);
  } else {
    const auto command = to_command(action, "Env.step: action");
    py::gil_scoped_release release;
    r = env.step(&command);
  }
  return py::make_tuple(frame_to_array(r.frame), r.reward, r.terminated, r.truncated, info(env));
}

py::array_t<std::uint8_t> render_image(Env& env) {
  const auto& img = env.render();
  py::array_t<std::uint8_t> out({img.height, img.width, render::kRgbChannels});
  std::copy(img.pixels.begin(), img.pixels.end(), out.mutable_data());
  return out;
}

const char* kEnvDoc = R"(The simulated AMOS-II on a model.md §6 terrain, Gymnasium style.

Env(scenario="flat", gait=None, seed=0, controller=None, world=None, render_width=320,
    render_height=240, camera=None, changes=None, **terrain)
  scenario:   flat, gap, obstacle, stairs, uneven, course (with course=PRESET_OR_FILE)
  gait:       wave, tetrapod, caterpillar, tripod (default: the scenario's, model.md §6); used by
              the built-in controller; "auto": the behaviour selector of `neurohex run --gait
              auto` switches the adaptive controller's gait while it walks
  controller: None (Python acts), "cpg" (pure CPG), "adaptive" (fresh adaptive controller,
              learning online) or a neurohex.Controller; step() without action lets it act
  world:      nested dict of sim::WorldParams keys (robot, sensors, start, stand, stability)
  camera:     dict of render::CameraParams keys
  changes:    list of body, sensor and ground changes in the --change syntax of `neurohex run`,
              e.g. ["foot-gain:L1:0.5@40", "payload:1.5"] (docs/adaptation.md)
  **terrain:  sim::TerrainParams keys, e.g. gap_width_m=0.2, obstacle_height_m=0.1

reset(seed=None) -> observation; step(action=None) -> (observation, reward, terminated,
truncated, info). Observation: shape (30,), names in neurohex.OBSERVATION_NAMES. Action:
19 joint targets (radians), neurohex.JOINT_NAMES order.)";

}  // namespace

/// Collects the names of summary.json's outcome fields, in order (summary.hpp).
struct OutcomeNames {
  std::vector<std::string> out;
  template <class T>
  void operator()(const char* name, const T&) {
    out.emplace_back(name);
  }
};

std::vector<std::string> outcome_field_names() {
  OutcomeNames names;
  experiment::visit_outcome_fields(experiment::RunOutcome{}, names);
  return std::move(names.out);
}

void bind_env(py::module_& m) {
  m.attr("SUMMARY_FIELDS") = outcome_field_names();
  m.def(
      "_require_change_onsets_before",
      [](const Env& env, double end_s, const std::string& where) {
        std::vector<std::string> specs;
        for (const auto& ch : env.world().changes().changes()) specs.push_back(ch.spec);
        sim::require_onsets_before(specs, end_s, where);
      },
      py::arg("env"), py::arg("end_s"), py::arg("where"),
      "ValueError when a change of the Env begins after end_s (the CLI's check).");
  py::class_<Env>(m, "Env", kEnvDoc)
      .def(py::init([](const std::string& scenario, const std::optional<std::string>& gait,
                       std::uint64_t seed, const py::handle& controller, const py::handle& world,
                       int width, int height, const py::handle& camera, const py::handle& changes,
                       const py::kwargs& terrain) {
             return std::make_unique<Env>(make_config(scenario, gait, seed, controller, world,
                                                      width, height, camera, changes, terrain));
           }),
           py::arg("scenario") = "flat", py::arg("gait") = py::none(), py::arg("seed") = 0,
           py::arg("controller") = py::none(), py::arg("world") = py::none(),
           py::arg("render_width") = 320, py::arg("render_height") = 240,
           py::arg("camera") = py::none(), py::arg("changes") = py::none())
      .def(
          "reset",
          [](Env& env, std::optional<std::uint64_t> seed) {
            const SensorFrame* f = nullptr;
            {
              py::gil_scoped_release release;
              f = &env.reset(seed);
            }
            return frame_to_array(*f);
          },
          py::arg("seed") = py::none(),
          "Starts an episode (terrain and start drawn from the seed; None = previous + 1) and "
          "returns the first observation.")
      .def("step", &step, py::arg("action") = py::none(),
           "One control step (1/27 s). action: 19 joint targets (radians); None = the built-in "
           "controller acts. Returns (observation, reward, terminated, truncated, info).")
      .def("render", &render_image, "The scene now as an RGB array of shape (height, width, 3).")
      .def_property_readonly(
          "info", [](const Env& env) { return info(env); }, "The run summary so far.")
      .def_property_readonly(
          "last_action", [](const Env& env) { return command_to_array(env.last_action()); },
          "The 19 targets of the last step (the controller's, when it acted).")
      .def(
          "stand_action",
          [](const Env& env) { return command_to_array(env.world().stand_command()); },
          "The stand posture as an action.")
      .def_property_readonly(
          "scenario",
          [](const Env& env) {
            return std::string(sim::terrain_name(env.config().world.terrain.kind));
          })
      .def_property_readonly(
          "gait",
          [](const Env& env) {
            return env.config().auto_gait ? std::string(experiment::kAutoGait)
                                          : std::string(cpg::gait_name(env.config().gait));
          },
          "The gait given (\"auto\" for the behaviour selector; the controller's current gait "
          "is controller.gait).")
      .def_property_readonly("_world_step_seconds", &Env::world_step_seconds,
                             "Wall time spent inside World::step so far (s).")
      .def_property_readonly("seed", &Env::episode_seed, "Seed of the current episode.")
      .def_property_readonly("time_limit_s",
                             [](const Env& env) { return env.world().layout().time_limit_s; })
      .def_property_readonly(
          "dt", [](const Env&) { return kControlStepS; }, "Seconds per step (1/27).")
      .def_property_readonly("controller",
                             [](const Env& env) -> py::object {
                               if (!env.config().controller) return py::none();
                               return py::cast(env.config().controller);
                             })
      .def_property_readonly(
          "changes",
          [](const Env& env) {
            py::list out;
            for (const auto& ch : env.world().changes().changes()) {
              py::dict d;
              d["spec"] = ch.spec;
              d["onset_s"] = ch.onset_s;
              d["what"] = sim::describe(ch);
              out.append(d);
            }
            return out;
          },
          "The body, sensor and ground changes of this Env (spec, onset_s, what), as "
          "summary.json lists them.")
      .def_property_readonly("world_params",
                             [](const Env& env) { return params_to_dict(env.world().params()); });
}

}  // namespace neurohex::python
