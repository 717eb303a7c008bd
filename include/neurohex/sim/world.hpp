#pragma once
/// @file world.hpp
/// The simulated half of the loop: a MuJoCo world with the AMOS-II robot on a terrain.
///
/// @code
///   sim::WorldParams p;                       // model defaults (docs/model.md): flat ground
///   p.terrain.kind = sim::TerrainKind::Gap;
///   sim::World world(p);                      // validates, builds the MJCF, compiles
///   SensorFrame s = world.reset(seed);        // draws the start, settles, first frame
///   for (int t = 0; t < 810; ++t) s = world.step(agent.step(s));  // one control step each
/// @endcode
///
/// step() reads as the pipeline: check the command → per physics substep (rate-limit each servo
/// target to max_joint_speed, mj_step, account energy, check for instability) → check the body
/// → build the SensorFrame (joint angles, foot contacts, range signals, orientation, noise).
///
/// **Servo model.** Each joint is a MuJoCo `position` actuator (gain kp, torque limited to the
/// model limit by `forcerange`). The model speed limit (10.5 rad/s) is enforced on the servo's
/// target: at each substep the target moves toward the commanded angle by at most
/// max_joint_speed·dt, so a servo never chases a target faster than a real one could move.
///
/// **Instability.** After every substep the world checks MuJoCo's warning counters (bad qacc,
/// qpos, qvel, ctrl; contact or constraint buffers full), NaN/Inf in qpos/qvel, and after every
/// control step the root speed, joint speeds and height. On any of these step() throws
/// SimulationError, the world enters a failed state (failed(), failure()) and refuses further
/// steps until the next reset(): a run ends with a clear error, never with garbage.
///
/// **Rendering.** model() and data() are what the render layer takes. reset() rewrites the
/// uneven terrain's height field: create a renderer after the first reset (or re-upload it).
#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "neurohex/core/error.hpp"
#include "neurohex/core/fields.hpp"
#include "neurohex/robot.hpp"
#include "neurohex/sim/changes.hpp"
#include "neurohex/sim/faults.hpp"
#include "neurohex/sim/model_loader.hpp"
#include "neurohex/sim/robot_params.hpp"
#include "neurohex/sim/sensors.hpp"
#include "neurohex/sim/start.hpp"
#include "neurohex/sim/terrain.hpp"

namespace neurohex::sim {

/// A simulation that became unstable (NaN, MuJoCo warning, a body exploding).
class SimulationError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

/// The posture the robot starts in and stands in while settling (degrees).
/// Defaults: the middle of model.md §2.7's walking ranges with the leg in stance.
struct StandParams {
  std::array<double, 3> tc_deg{25.0, -5.0, -35.0};  ///< front, middle, hind (model.md §2.7 mids)
  double ctr_deg = 45.0;                            ///< model.md §2.7 stance
  double fti_deg = -125.0;                          ///< model.md §2.7 middle of −130…−120
  double drop_clearance_m = 0.002;                  ///< feet this far above ground at placement

  void validate(std::string_view where) const;
  NEUROHEX_FIELDS(tc_deg, ctr_deg, fti_deg, drop_clearance_m)
};

/// Thresholds of the instability detector.
struct StabilityParams {
  double max_root_speed_m_s = 10.0;      ///< the robot walks at < 0.2 m/s
  double max_joint_speed_rad_s = 200.0;  ///< 20× the servo limit
  double max_height_m = 3.0;             ///< |root z| above this = flying off

  void validate(std::string_view where) const;
  NEUROHEX_FIELDS(max_root_speed_m_s, max_joint_speed_rad_s, max_height_m)
};

/// Everything a World is built from.
struct WorldParams {
  RobotParams robot;
  TerrainParams terrain;
  SensorParams sensors;
  StartParams start;
  StandParams stand;
  StabilityParams stability;
  FaultParams faults;  ///< injected sensor and servo faults (faults.hpp); none by default
  /// Body, sensor and ground changes (changes.hpp specs, e.g. "foot-gain:L1:0.5@40"); none by
  /// default.
  std::vector<std::string> changes;

  /// Validates every part (InputError names "<where>.<part>" and the key).
  void validate(std::string_view where) const;
  NEUROHEX_FIELDS(robot, terrain, sensors, start, stand, stability, faults, changes)
};

/// Pose of the rear segment (the body the model's metrics use).
struct BodyPose {
  std::array<double, 3> com_m{};  ///< centre of mass of the rear segment (world)
  double roll_rad = 0.0;          ///< about the body x axis
  double pitch_rad = 0.0;         ///< + = nose up
  double yaw_rad = 0.0;           ///< heading about world z
  double up_z = 1.0;              ///< world-z component of the body's up axis (flipped < 0.5)
};

struct WorldState;

/// The MuJoCo world: robot + terrain + sensor model + stability watch.
class World {
 public:
  /// Validates the params (InputError) and compiles the model.
  explicit World(const WorldParams& params);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Restarts: terrain height field and start pose from `seed`, stand posture, settling for
  /// start.settle_s; returns the first frame (time 0). Throws SimulationError if settling fails.
  SensorFrame reset(std::uint64_t seed);
  /// Advances one control step (robot.hpp kControlStepS) toward `command` and returns the next
  /// frame. Targets are clamped to the joint ranges. Throws SimulationError on instability.
  SensorFrame step(const MotorCommand& command);

  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const WorldParams& params() const { return params_; }
  const TerrainLayout& layout() const { return layout_; }
  const StartPose& start() const { return start_; }

  /// Rear-segment pose now.
  BodyPose body_pose() const;
  /// The rear segment's attitude against gravity (what an IMU reads) when gravity is rotated
  /// by a slope change of `slope_rad`; body_pose() for 0.
  BodyPose imu_pose(double slope_rad) const;
  /// Total mass of the compiled model (kg).
  double mass_kg() const { return mass_kg_; }
  /// F_ref = m·g/6 (N), the load that reads as foot contact 1.
  double reference_force_n() const { return reference_force_n_; }
  /// Raw touch-sensor normal force of each foot (N) at the last substep, noise-free.
  std::array<double, kLegCount> foot_forces_n() const;
  /// Mean touch-sensor force of each foot (N) over the last control step's substeps (the last
  /// substep's value right after reset), noise-free.
  std::array<double, kLegCount> foot_forces_mean_n() const;
  /// Raw rangefinder distance (m) of sensor i (0 left, 1 right); −1 = nothing hit.
  double range_distance_m(int sensor) const;
  /// Σ|τ·ω|·dt over all joints and substeps since reset (J).
  double energy_j() const { return energy_j_; }
  /// Actuator torques of the last substep (N·m), robot.hpp joint order.
  std::array<double, kJointCount> joint_torques_nm() const;
  /// The rate-limited servo targets of the last substep (rad).
  const std::array<double, kJointCount>& servo_targets() const { return servo_target_; }
  /// The stand posture as joint targets (rad).
  MotorCommand stand_command() const;
  /// Control steps since reset.
  long steps() const { return steps_; }
  /// True after an instability; failure() says what happened.
  bool failed() const { return !failure_.empty(); }
  const std::string& failure() const { return failure_; }
  /// The changes of this world (changes.hpp) and which are in force.
  const ChangeSet& changes() const { return changes_; }
  /// Save and restore (world_state.hpp, world_state.cpp).
  WorldState save_state() const;
  void restore_state(const WorldState& state);

 private:
  void place_robot(std::uint64_t seed);
  void write_height_field(std::uint64_t seed);
  void physics_substep(const MotorCommand& command);
  void check_substep();
  void check_body();
  [[noreturn]] void fail(const std::string& why);
  SensorFrame sense();

  WorldParams params_;
  TerrainLayout layout_;
  ModelPtr model_;
  DataPtr data_;
  StartPose start_;
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::array<int, kJointCount> qpos_adr_{};
  std::array<int, kJointCount> dof_adr_{};
  std::array<int, kLegCount> touch_adr_{};
  std::array<int, kLegCount> foot_geom_{};
  std::array<int, kRangeSensorCount> range_adr_{};
  std::array<double, kJointCount> servo_target_{};
  std::array<double, kLegCount> foot_force_sum_{};  ///< Σ touch force over this step's substeps
  int foot_force_count_ = 0;
  std::array<int, mjNWARNING> warnings_seen_{};
  int rear_body_ = 1;
  double mass_kg_ = 0.0;
  double reference_force_n_ = 0.0;
  double energy_j_ = 0.0;
  double time_origin_s_ = 0.0;
  long steps_ = 0;
  std::string failure_;
  FaultInjector faults_;
  ChangeSet changes_;
  double changes_time_s_ = 0.0;  ///< time of the last ChangeSet::apply_due (save/restore)
};

}  // namespace neurohex::sim
