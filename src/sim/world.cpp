#include "neurohex/sim/world.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "neurohex/core/validate.hpp"
#include "neurohex/sim/course.hpp"
#include "neurohex/sim/course_contact_filter.hpp"
#include "neurohex/sim/mjcf.hpp"

namespace neurohex::sim {

namespace {

constexpr int kRootQposPos = 0;   // free joint: x y z
constexpr int kRootQposQuat = 3;  // free joint: qw qx qy qz
constexpr int kRootDofs = 6;
constexpr std::uint64_t kHeightFieldStream = 2;
constexpr std::uint64_t kNoiseStream = 3;
constexpr double kMaxStandDeg = 180.0;

int require_id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(fmt::format("MuJoCo model: no object named '{}'", name));
  return id;
}

// mjData for m; a fatal MuJoCo error on the way (it cannot allocate the arena) is bad input.
DataPtr make_data(const mjModel* m) {
  try {
    return DataPtr(mj_makeData(m));
  } catch (const NumericalError& e) {
    throw InputError(fmt::format("MuJoCo cannot allocate this model's data: {}", e.what()));
  }
}

// Warnings that mean the physics can no longer be trusted (all but the visual-geom buffer).
bool is_fatal_warning(int w) {
  return w != mjWARN_VGEOMFULL;
}

constexpr std::array<const char*, mjNWARNING> kWarningNames = {"near-singular inertia",
                                                               "contact buffer full",
                                                               "constraint buffer full",
                                                               "visual geom buffer full",
                                                               "bad qpos",
                                                               "bad qvel",
                                                               "bad qacc",
                                                               "bad ctrl"};

}  // namespace

void StandParams::validate(std::string_view where) const {
  for (double a : tc_deg) require_in(where, "tc_deg", a, -kMaxStandDeg, kMaxStandDeg);
  require_in(where, "ctr_deg", ctr_deg, -kMaxStandDeg, kMaxStandDeg);
  require_in(where, "fti_deg", fti_deg, -kMaxStandDeg, kMaxStandDeg);
  require_in(where, "drop_clearance_m", drop_clearance_m, 0.0, 0.1);
}

void StabilityParams::validate(std::string_view where) const {
  require_positive(where, "max_root_speed_m_s", max_root_speed_m_s);
  require_positive(where, "max_joint_speed_rad_s", max_joint_speed_rad_s);
  require_positive(where, "max_height_m", max_height_m);
}

void WorldParams::validate(std::string_view where) const {
  const std::string w(where);
  robot.validate(w + ".robot");
  terrain.validate(w + ".terrain");
  sensors.validate(w + ".sensors");
  start.validate(w + ".start");
  stand.validate(w + ".stand");
  stability.validate(w + ".stability");
  faults.validate(w + ".faults");
  parse_changes(changes, robot, terrain.kind, w + ".changes (--change)");
}

World::World(const WorldParams& params) : params_(params) {
  params_.validate("world");
  faults_ = FaultInjector(params_.faults);
  install_mujoco_handlers();
  if (params_.terrain.kind == TerrainKind::Course) install_terrain_contact_filter();
  layout_ = terrain_layout(params_.terrain);
  model_ = load_model_from_string(scene_mjcf(params_.robot, params_.sensors, params_.terrain));
  data_ = make_data(model_.get());
  const mjModel* m = model_.get();
  rear_body_ = require_id(m, mjOBJ_BODY, "rear");
  for (int i = 0; i < kJointCount; ++i) {
    const int j = require_id(m, mjOBJ_JOINT, mj_joint_name(i));
    qpos_adr_[i] = m->jnt_qposadr[j];
    dof_adr_[i] = m->jnt_dofadr[j];
    if (require_id(m, mjOBJ_ACTUATOR, mj_joint_name(i)) != i) {
      throw InputError("MuJoCo model: actuator order differs from the joint order");
    }
  }
  for (const Leg leg : kAllLegs) {
    const std::string name(leg_name(leg));
    touch_adr_[leg_index(leg)] = m->sensor_adr[require_id(m, mjOBJ_SENSOR, name + "_touch")];
    foot_geom_[leg_index(leg)] = require_id(m, mjOBJ_GEOM, name + "_foot");
  }
  range_adr_[0] = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "range_left")];
  range_adr_[1] = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "range_right")];
  for (int b = 0; b < m->nbody; ++b) mass_kg_ += m->body_mass[b];
  const double g =
      std::sqrt(m->opt.gravity[0] * m->opt.gravity[0] + m->opt.gravity[1] * m->opt.gravity[1] +
                m->opt.gravity[2] * m->opt.gravity[2]);
  reference_force_n_ = mass_kg_ * g / kLegCount;
  changes_ = ChangeSet(
      parse_changes(params_.changes, params_.robot, params_.terrain.kind, "world.changes"), m,
      params_.robot);
}

MotorCommand World::stand_command() const {
  const StandParams& s = params_.stand;
  MotorCommand c;
  for (const Leg leg : kAllLegs) {
    c.target_rad[joint_index(leg, LegJoint::TC)] =
        deg_to_rad(s.tc_deg[static_cast<std::size_t>(leg_position(leg))]);
    c.target_rad[joint_index(leg, LegJoint::CTr)] = deg_to_rad(s.ctr_deg);
    c.target_rad[joint_index(leg, LegJoint::FTi)] = deg_to_rad(s.fti_deg);
  }
  c.target_rad[kBackboneJoint] = deg_to_rad(params_.robot.bj_normal_deg);
  return c;
}

void World::write_height_field(std::uint64_t seed) {
  if (params_.terrain.kind == TerrainKind::Course) {
    write_course_height_fields(model_.get(), params_.terrain, seed);
    return;
  }
  if (params_.terrain.kind != TerrainKind::Uneven) return;
  mjModel* m = model_.get();
  const int id = require_id(m, mjOBJ_HFIELD, std::string(kUnevenHfieldName));
  const HeightField field =
      make_uneven_field(params_.terrain, derive_seed(seed, kHeightFieldStream));
  // The hfield geom sits at z = −relief with elevation 2·relief: data = (h + relief)/(2·relief).
  const double elevation = m->hfield_size[4 * id + 2];
  const double offset = elevation / 2;
  float* out = m->hfield_data + m->hfield_adr[id];
  for (std::size_t k = 0; k < field.height_m.size(); ++k) {
    out[k] = static_cast<float>((field.height_m[k] + offset) / elevation);
  }
}

void World::place_robot(std::uint64_t seed) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  start_ = draw_start(params_.start, seed, params_.robot.trunk_length_m / 2);
  const MotorCommand stand = stand_command();
  for (int i = 0; i < kJointCount; ++i) {
    d->qpos[qpos_adr_[i]] = stand.target_rad[i];
    d->ctrl[i] = stand.target_rad[i];
  }
  servo_target_ = stand.target_rad;
  const double half_heading = deg_to_rad(start_.heading_deg) / 2;
  d->qpos[kRootQposPos] = start_.x_m;
  d->qpos[kRootQposPos + 1] = start_.y_m;
  d->qpos[kRootQposPos + 2] = 0.0;
  d->qpos[kRootQposQuat] = std::cos(half_heading);
  d->qpos[kRootQposQuat + 1] = 0.0;
  d->qpos[kRootQposQuat + 2] = 0.0;
  d->qpos[kRootQposQuat + 3] = std::sin(half_heading);
  mj_kinematics(m, d);
  double lowest = std::numeric_limits<double>::max();
  for (const int g : foot_geom_)
    lowest = std::min(lowest, d->geom_xpos[3 * g + 2] - m->geom_size[3 * g]);
  // The start area is flat ground at z = 0 on every terrain.
  d->qpos[kRootQposPos + 2] = -lowest + params_.stand.drop_clearance_m;
  mj_forward(m, d);
}

SensorFrame World::reset(std::uint64_t seed) {
  changes_.reset(model_.get());
  changes_.apply_due(model_.get(), 0.0);  // changes from the start act before settling
  changes_time_s_ = 0.0;
  mj_resetData(model_.get(), data_.get());
  failure_.clear();
  take_last_warning();
  write_height_field(seed);
  noise_rng_.seed(derive_seed(seed, kNoiseStream));
  noise_.reset();
  place_robot(seed);
  warnings_seen_.fill(0);
  const long settle = std::lround(params_.start.settle_s / model_->opt.timestep);
  const MotorCommand stand = stand_command();
  for (long k = 0; k < settle; ++k) physics_substep(stand);
  check_body();
  energy_j_ = 0.0;
  steps_ = 0;
  foot_force_count_ = 0;  // the first frame reads the instantaneous force
  time_origin_s_ = data_->time;
  faults_.reset();
  return sense();
}

SensorFrame World::step(const MotorCommand& command) {
  if (failed())
    throw SimulationError("world: step() after a failure (" + failure_ + "); reset first");
  for (int i = 0; i < kJointCount; ++i) {
    if (!std::isfinite(command.target_rad[i])) {
      fail(fmt::format("command for joint {} is not finite", joint_name(i)));
    }
  }
  MotorCommand applied = command;
  if (changes_.any()) {
    const double now = data_->time - time_origin_s_;
    changes_.apply_due(model_.get(), now);
    changes_time_s_ = now;
    changes_.hold(applied, now);
  }
  if (faults_.active()) {
    std::array<double, kJointCount> measured{};
    for (int i = 0; i < kJointCount; ++i) measured[i] = data_->qpos[qpos_adr_[i]];
    faults_.hold(applied, measured, data_->time - time_origin_s_);
  }
  foot_force_sum_.fill(0.0);
  foot_force_count_ = 0;
  for (int k = 0; k < params_.robot.substeps; ++k) physics_substep(applied);
  check_body();
  ++steps_;
  return sense();
}

void World::physics_substep(const MotorCommand& command) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const double max_move = params_.robot.max_joint_speed_rad_s * m->opt.timestep;
  for (int i = 0; i < kJointCount; ++i) {
    const double lo = m->actuator_ctrlrange[2 * i], hi = m->actuator_ctrlrange[2 * i + 1];
    const double goal = std::clamp(command.target_rad[i], lo, hi);
    servo_target_[i] += std::clamp(goal - servo_target_[i], -max_move, max_move);
    d->ctrl[i] = servo_target_[i];
  }
  mj_step(m, d);
  for (int i = 0; i < kJointCount; ++i) {
    energy_j_ += std::abs(d->actuator_force[i] * d->qvel[dof_adr_[i]]) * m->opt.timestep;
  }
  for (int i = 0; i < kLegCount; ++i) foot_force_sum_[i] += d->sensordata[touch_adr_[i]];
  ++foot_force_count_;
  check_substep();
}

void World::check_substep() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d->warning[w].number > warnings_seen_[w] && is_fatal_warning(w)) {
      const std::string text = take_last_warning();
      fail(fmt::format("MuJoCo warning '{}'{}{}", kWarningNames[static_cast<std::size_t>(w)],
                       text.empty() ? "" : ": ", text));
    }
    warnings_seen_[w] = d->warning[w].number;
  }
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) fail(fmt::format("qpos[{}] is not finite", i));
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) fail(fmt::format("qvel[{}] is not finite", i));
  }
}

void World::check_body() {
  const mjData* d = data_.get();
  const StabilityParams& s = params_.stability;
  const double speed =
      std::sqrt(d->qvel[0] * d->qvel[0] + d->qvel[1] * d->qvel[1] + d->qvel[2] * d->qvel[2]);
  if (speed > s.max_root_speed_m_s) {
    fail(fmt::format("the body moves at {:.3g} m/s (limit {:g})", speed, s.max_root_speed_m_s));
  }
  for (int i = kRootDofs; i < model_->nv; ++i) {
    if (std::abs(d->qvel[i]) > s.max_joint_speed_rad_s) {
      fail(fmt::format("a joint turns at {:.3g} rad/s (limit {:g})", d->qvel[i],
                       s.max_joint_speed_rad_s));
    }
  }
  if (std::abs(d->qpos[kRootQposPos + 2]) > s.max_height_m) {
    fail(fmt::format("the body is at z = {:.3g} m (limit ±{:g})", d->qpos[2], s.max_height_m));
  }
}

void World::fail(const std::string& why) {
  failure_ =
      fmt::format("simulation unstable at t = {:.4f} s: {}", data_->time - time_origin_s_, why);
  throw SimulationError(failure_);
}

BodyPose World::body_pose() const {
  const mjData* d = data_.get();
  const double* r = d->xmat + 9 * rear_body_;  // row-major; columns = body axes in world
  BodyPose p;
  for (int k = 0; k < 3; ++k) p.com_m[static_cast<std::size_t>(k)] = d->xipos[3 * rear_body_ + k];
  p.pitch_rad = std::asin(std::clamp(r[6], -1.0, 1.0));
  p.yaw_rad = std::atan2(r[3], r[0]);
  p.roll_rad = std::atan2(r[7], r[8]);
  p.up_z = r[8];
  return p;
}

BodyPose World::imu_pose(double slope_rad) const {
  if (slope_rad == 0.0) return body_pose();
  // Gravity is rotated by the slope: the level frame's axes in world coordinates are the
  // world's turned about y. An IMU reads attitude against gravity: R_level = A·R_world with
  // A = [[c, 0, −s], [0, 1, 0], [s, 0, c]] (c, s of the slope).
  const double c = std::cos(slope_rad), sn = std::sin(slope_rad);
  const double* r = data_->xmat + 9 * rear_body_;
  std::array<double, 9> l{};
  for (int j = 0; j < 3; ++j) {
    const auto u = static_cast<std::size_t>(j);
    l[u] = c * r[j] - sn * r[6 + j];
    l[3 + u] = r[3 + j];
    l[6 + u] = sn * r[j] + c * r[6 + j];
  }
  BodyPose p = body_pose();
  p.pitch_rad = std::asin(std::clamp(l[6], -1.0, 1.0));
  p.yaw_rad = std::atan2(l[3], l[0]);
  p.roll_rad = std::atan2(l[7], l[8]);
  p.up_z = l[8];
  return p;
}

std::array<double, kLegCount> World::foot_forces_n() const {
  std::array<double, kLegCount> f{};
  for (int i = 0; i < kLegCount; ++i) f[i] = data_->sensordata[touch_adr_[i]];
  return f;
}

std::array<double, kLegCount> World::foot_forces_mean_n() const {
  if (foot_force_count_ == 0) return foot_forces_n();
  std::array<double, kLegCount> f = foot_force_sum_;
  for (double& v : f) v /= foot_force_count_;
  return f;
}

double World::range_distance_m(int sensor) const {
  return data_->sensordata[range_adr_[static_cast<std::size_t>(sensor)]];
}

std::array<double, kJointCount> World::joint_torques_nm() const {
  std::array<double, kJointCount> t{};
  for (int i = 0; i < kJointCount; ++i) t[i] = data_->actuator_force[i];
  return t;
}

SensorFrame World::sense() {
  const mjData* d = data_.get();
  const double sigma = params_.sensors.noise_sigma;
  auto noisy = [&](double v) { return std::clamp(v + sigma * noise_(noise_rng_), 0.0, 1.0); };
  SensorFrame s;
  s.time_s = d->time - time_origin_s_;
  for (int i = 0; i < kJointCount; ++i) s.joint_angle_rad[i] = d->qpos[qpos_adr_[i]];
  const auto forces = params_.sensors.foot_force_mean ? foot_forces_mean_n() : foot_forces_n();
  for (int i = 0; i < kLegCount; ++i) {
    const double gain = changes_.any() ? changes_.foot_gain(i, s.time_s) : 1.0;
    s.foot_contact[i] = noisy(foot_contact_signal(gain * forces[i], reference_force_n_));
  }
  for (int i = 0; i < kRangeSensorCount; ++i) {
    s.range[i] = noisy(range_signal(range_distance_m(i), params_.sensors.range_m));
  }
  const BodyPose pose = changes_.any() ? imu_pose(changes_.slope_rad(s.time_s)) : body_pose();
  s.roll_rad = pose.roll_rad;
  s.pitch_rad = pose.pitch_rad;
  s.yaw_rad = pose.yaw_rad;
  faults_.corrupt(s);
  return s;
}

}  // namespace neurohex::sim
