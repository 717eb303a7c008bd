#pragma once
/// @file changes.hpp
/// Changes of the robot's body, its senses and the ground, applied to the running simulation at
/// a chosen moment (docs/adaptation.md). Unlike a fault (faults.hpp) a change is the robot's new
/// normal: a sensor that reads a different scale, a heavier body, a shorter or lost leg, a
/// sloped or soft ground. Config key `world.changes` (a list of specs), or `neurohex run
/// --change SPEC` (repeatable):
///
///     foot-gain:LEG:G[@T]    LEG's foot-force sensor reads G × the true force, G in (0, 2]
///     payload:KG[:X][@T]     KG (0, 3] fixed to the rear segment, X m ahead of its centre
///     leg-short:LEG:S[@T]    LEG's tibia shortened to S × its length, S in [0.4, 1)
///     leg-lifted:LEG[@T]     LEG held lifted out of the support (TC 0, CTr +0.7, FTi −0.7 in
///                            controller units, the protocol of the original authors)
///     slope:DEG[@T]          the ground tilts up (+) or down (−) along +x, DEG in [−15, 15]
///     soft-ground:K[@T]      the ground's contact stiffness × K, K in [0.02, 1)
///
/// T is the onset in seconds since reset (default 0: from the start, before settling).
///
/// How each is made in MuJoCo (mjModel fields changed at run time; reset() restores them):
/// - foot-gain: the force is scaled before it becomes the contact signal (the physics is
///   untouched, the sensor's calibration F_ref stays the healthy robot's);
/// - payload: the rear body's mass, centre of mass and inertia (a point mass, parallel axes);
///   the foot sensors keep their calibration, so the feet read the extra load;
/// - leg-short: the tibia capsule, the foot sphere and its touch site are moved toward the knee;
///   the tibia's mass and inertia are kept, its centre of mass scaled with the length;
/// - leg-lifted: the leg's three servos get the lifted pose whatever the controller commands;
/// - slope: gravity is rotated about the lateral axis (the whole course tilts about the robot,
///   which is what a slope is for a robot on it). The body-attitude reading (roll, pitch, yaw of
///   the SensorFrame) is taken against gravity, as a real IMU reads it; metrics (distance,
///   pitch in the summary) stay in the ground's frame;
/// - soft-ground: every ground geom's solref time constant is divided by √K (stiffness ∝
///   1/timeconst², the damping ratio kept) and its solmix raised so a contact takes the
///   ground's parameters rather than the mean with the robot's.
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "neurohex/robot.hpp"
#include "neurohex/sim/robot_params.hpp"
#include "neurohex/sim/terrain.hpp"

namespace neurohex::sim {

enum class ChangeKind { FootGain, Payload, LegShort, LegLifted, Slope, SoftGround };
std::span<const std::pair<ChangeKind, std::string_view>> enum_names(ChangeKind);

/// One parsed change.
struct Change {
  ChangeKind kind = ChangeKind::FootGain;
  std::optional<Leg> leg;  ///< foot-gain, leg-short, leg-lifted
  double value = 0.0;      ///< G, KG, S, DEG or K
  double offset_m = 0.0;   ///< payload X
  double onset_s = 0.0;    ///< T
  std::string spec;        ///< as written
};

/// Ranges of the change values (the ranges; see the file comment).
struct ChangeLimits {
  static constexpr double kMaxGain = 2.0;
  static constexpr double kMaxPayloadKg = 3.0;  ///< the rear segment's mass + a third
  static constexpr double kMinShort = 0.4;      ///< shorter leaves the foot sphere inside the knee
  static constexpr double kMaxSlopeDeg = 15.0;
  static constexpr double kMinSoft = 0.02;  ///< timeconst 0.14 s: feet sink ≈ a foot radius
  static constexpr double kMaxOnsetS = 1.0e6;
};

/// The pose of a lifted leg (degrees): the controller's mapping of TC 0, CTr +0.7, FTi −0.7 with
/// the robot's walking ranges and its high stance (control/controller.hpp robot_cpg_params;
/// a test in tests/control checks these against the mapping).
struct LiftedPose {
  std::array<double, 3> tc_deg{25.0, -5.0, -35.0};  ///< front, middle, hind: TC 0 = mid-range
  double ctr_deg = 67.704081632653;                 ///< 20 + (0.7 + 1)/1.96 · 55
  double fti_deg = -103.5;                          ///< −105 + (−0.7 + 1)/2 · 10
};

/// Parses one spec. Throws InputError naming `where`, the spec, the part and the allowed range.
Change parse_change(std::string_view spec, std::string_view where);
/// Parses all specs and checks them together and against the robot and the scenario:
/// duplicates (same kind on the same leg), the payload offset within the rear segment, slope
/// only on flat ground. Throws InputError.
std::vector<Change> parse_changes(const std::vector<std::string>& specs, const RobotParams& robot,
                                  TerrainKind terrain, std::string_view where);
/// Throws InputError when a change begins after `end_s` (the run's end).
void require_onsets_before(const std::vector<std::string>& specs, double end_s,
                           std::string_view where);
/// "foot-gain L1 ×0.5 from 40 s" and so on.
std::string describe(const Change& change);

/// The changes of one world, applied to its model and data as their onsets pass.
class ChangeSet {
 public:
  ChangeSet() = default;
  /// Parses and keeps a pristine copy of `model` to restore at reset (only if any change).
  ChangeSet(const std::vector<Change>& changes, const mjModel* model, const RobotParams& robot);

  bool any() const { return !changes_.empty(); }
  const std::vector<Change>& changes() const { return changes_; }
  /// Restores the model's changed fields and forgets what was applied.
  void reset(mjModel* model);
  /// Applies every change whose onset ≤ time_s that is not applied yet. Returns true if any.
  bool apply_due(mjModel* model, double time_s);
  /// The foot-force gain of leg i at time_s (1 without a change).
  double foot_gain(int leg, double time_s) const;
  /// Overrides the targets of lifted legs (from their onsets).
  void hold(MotorCommand& command, double time_s) const;
  /// The slope in force at time_s (rad, + = uphill along +x).
  double slope_rad(double time_s) const;

 private:
  void apply(mjModel* model, const Change& c);
  void apply_payload(mjModel* model, const Change& c);
  void apply_leg_short(mjModel* model, const Change& c);
  void apply_soft_ground(mjModel* model, const Change& c);

  std::vector<Change> changes_;
  std::vector<bool> applied_;
  struct ModelCopy {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  std::unique_ptr<mjModel, ModelCopy> pristine_;
  RobotParams robot_;
  LiftedPose lifted_;
};

}  // namespace neurohex::sim
