/// MuJoCo access on neurohex._core.Env: qpos, qvel, bodies, contacts, foot forces, the
/// extra observation entries (velocities, orientation, forces), the scene as MJCF, and the
/// world's saved state (sim/world_state.hpp). Added to the class bind_env.cpp defines.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "env.hpp"
#include "neurohex/sim/mjcf.hpp"
#include "neurohex/sim/scene_export.hpp"
#include "neurohex/sim/world_state.hpp"

namespace neurohex::python {
namespace {

constexpr int kRootLinearDof = 0;   // free joint: linear velocity (world frame) at dofs 0-2
constexpr int kRootAngularDof = 3;  // angular velocity (body frame) at dofs 3-5
constexpr int kRootQuatQpos = 3;    // orientation quaternion (w x y z) at qpos 3-6
constexpr int kVec3 = 3;
constexpr int kQuat = 4;
constexpr int kContactWrench = 6;  // mj_contactForce: normal, 2 tangential, 3 torques

py::array_t<double> copy_array(const mjtNum* values, int n) {
  return to_array(values, static_cast<std::size_t>(n));
}

py::array_t<double> copy_rows(const mjtNum* values, int rows, int cols) {
  return to_array(values, static_cast<std::size_t>(rows), static_cast<std::size_t>(cols));
}

/// Velocity of each robot joint (rad/s), robot.hpp order: actuator i drives joint i
/// (sim/mjcf.hpp), so its transmission names the joint.
std::vector<double> joint_velocities(const sim::World& w) {
  const mjModel* m = w.model();
  std::vector<double> v(kJointCount);
  for (int i = 0; i < kJointCount; ++i) {
    const int j = m->actuator_trnid[2 * i];
    v[static_cast<std::size_t>(i)] = w.data()->qvel[m->jnt_dofadr[j]];
  }
  return v;
}

/// The foot force the sensor model reads (N, noise-free): the substep mean or the last value.
std::array<double, kLegCount> sensor_foot_forces(const sim::World& w) {
  return w.params().sensors.foot_force_mean ? w.foot_forces_mean_n() : w.foot_forces_n();
}

/// The Env observation (kEnvObservationSize): the sensor frame (kObservationSize), then joint
/// velocities (19), rear-segment linear velocity (3, world frame, m/s), angular velocity (3,
/// body frame, rad/s), orientation quaternion (4, w x y z), foot forces (6, N).
py::array_t<double> env_observation(const Env& env) {
  const sim::World& w = env.world();
  const mjData* d = w.data();
  std::vector<double> out(kObservationSize);
  frame_to_values(env.frame(), out.data());
  const auto v = joint_velocities(w);
  out.insert(out.end(), v.begin(), v.end());
  out.insert(out.end(), d->qvel + kRootLinearDof, d->qvel + kRootLinearDof + kVec3);
  out.insert(out.end(), d->qvel + kRootAngularDof, d->qvel + kRootAngularDof + kVec3);
  out.insert(out.end(), d->qpos + kRootQuatQpos, d->qpos + kRootQuatQpos + kQuat);
  const auto f = sensor_foot_forces(w);
  out.insert(out.end(), f.begin(), f.end());
  return to_array(out.data(), out.size());
}

std::vector<std::string> names(const mjModel* m, mjtObj type, int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) {
    const char* name = mj_id2name(m, type, i);
    out.emplace_back(name ? name : "");
  }
  return out;
}

/// The active contacts: geom ids and names, position, normal (frame row 0), distance and the
/// contact-frame wrench (mj_contactForce).
py::dict contacts(const Env& env) {
  const mjModel* m = env.world().model();
  const mjData* d = env.world().data();
  const int n = d->ncon;
  std::vector<double> pos, normal, dist, force;
  py::list g1, g2;
  for (int i = 0; i < n; ++i) {
    const mjContact& c = d->contact[i];
    pos.insert(pos.end(), c.pos, c.pos + kVec3);
    normal.insert(normal.end(), c.frame, c.frame + kVec3);
    dist.push_back(c.dist);
    mjtNum wrench[kContactWrench];
    mj_contactForce(m, d, i, wrench);
    force.insert(force.end(), wrench, wrench + kContactWrench);
    g1.append(c.geom1);
    g2.append(c.geom2);
  }
  const auto rows = static_cast<std::size_t>(n);
  py::dict out;
  out["geom1"] = g1;
  out["geom2"] = g2;
  out["pos"] = to_array(pos.data(), rows, kVec3);
  out["normal"] = to_array(normal.data(), rows, kVec3);
  out["dist"] = to_array(dist.data(), rows);
  out["force"] = to_array(force.data(), rows, kContactWrench);
  return out;
}

/// The world state wrapped for Python (opaque; copyable; to bytes for pickle).
struct PyWorldState {
  sim::WorldState state;
};

}  // namespace

void bind_mujoco(py::module_& m) {
  py::class_<PyWorldState>(m, "_WorldState", "A saved sim::World (sim/world_state.hpp).");
  auto env = py::reinterpret_borrow<py::class_<Env>>(m.attr("Env"));
  env.def_property_readonly(
         "qpos",
         [](const Env& e) { return copy_array(e.world().data()->qpos, e.world().model()->nq); },
         "MuJoCo qpos (nq,): the rear segment's free joint (x y z, quaternion w x y z), then the "
         "hinge joints in model order (Env.joint_qpos_index maps robot joints).")
      .def_property_readonly(
          "qvel",
          [](const Env& e) { return copy_array(e.world().data()->qvel, e.world().model()->nv); },
          "MuJoCo qvel (nv,): free joint (linear world frame, angular body frame), then hinges.")
      .def_property_readonly("body_names",
                             [](const Env& e) {
                               return names(e.world().model(), mjOBJ_BODY,
                                            e.world().model()->nbody);
                             })
      .def_property_readonly("geom_names",
                             [](const Env& e) {
                               return names(e.world().model(), mjOBJ_GEOM,
                                            e.world().model()->ngeom);
                             })
      .def_property_readonly(
          "body_pos",
          [](const Env& e) {
            return copy_rows(e.world().data()->xpos, e.world().model()->nbody, kVec3);
          },
          "World position of every body frame (nbody, 3), m.")
      .def_property_readonly(
          "body_quat",
          [](const Env& e) {
            return copy_rows(e.world().data()->xquat, e.world().model()->nbody, kQuat);
          },
          "World orientation of every body (nbody, 4), quaternion w x y z.")
      .def_property_readonly("contacts", &contacts,
                             "The active contacts: dict of geom1, geom2 (ids), pos (n, 3), normal "
                             "(n, 3), dist (n,), force (n, 6) in the contact frame.")
      .def_property_readonly(
          "foot_forces",
          [](const Env& e) {
            const auto f = sensor_foot_forces(e.world());
            return to_array(f.data(), f.size());
          },
          "Normal force on each foot (6,) in N, R1 … L3, noise-free: what the contact sensor reads "
          "(the mean over the last step's substeps by default).")
      .def_property_readonly(
          "ctrl_range",
          [](const Env& e) {
            return copy_rows(e.world().model()->actuator_ctrlrange, kJointCount, 2);
          },
          "The joint range each of the 19 actions is limited to (19, 2): low, high (rad).")
      .def_property_readonly(
          "mass_kg", [](const Env& e) { return e.world().mass_kg(); },
          "Total mass of the robot model (kg).")
      .def("_observation", &env_observation)
      .def(
          "mjcf", [](const Env& e) { return sim::export_scene(e.world(), "scene.hfield.bin").xml; },
          "The scene as an MJCF document with a keyframe 'start' = the current state.")
      .def(
          "write_mjcf",
          [](const Env& e, const std::string& path) { return sim::write_scene(e.world(), path); },
          py::arg("path"),
          "Writes the scene as MJCF (and, on uneven ground, the height field beside it); returns "
          "the paths written.")
      .def("_save_world", [](const Env& e) { return PyWorldState{e.world().save_state()}; })
      .def("_restore_world",
           [](Env& e, const PyWorldState& s) { e.world().restore_state(s.state); })
      .def("_world_to_bytes",
           [](const Env& e, const PyWorldState& s) {
             return py::bytes(sim::world_state_to_bytes(e.world(), s.state));
           })
      .def("_world_from_bytes", [](const Env& e, const py::bytes& b) {
        return PyWorldState{sim::world_state_from_bytes(e.world(), std::string(b))};
      });
}

}  // namespace neurohex::python
