#pragma once
/// @file controller.hpp
/// The adaptive locomotion controller: a pure signal processor from one SensorFrame to one
/// MotorCommand per control step (1/27 s). It composes, stage by stage:
///
///     SensorFrame ─► CPG (cpg/) ─► efference copy, stance flag ─► 6 forward models
///                     ▲                                            │  ē per leg
///                     │ offsets, BJ (next step)                    ▼
///                  reflexes + backbone  ◄──  error integrators (A, A_prev, E)
///
/// The controller reads only its sensors, never the step count or the terrain. What it does
/// for a gait comes from that gait's behaviour in ControllerParams (model.md §5: caterpillar → gap
/// backbone control, wave → climbing backbone control, tetrapod → reflexes only). The offsets a
/// step computes act from the next step (one control step of latency, 37 ms).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "neurohex/control/backbone_climb.hpp"
#include "neurohex/control/backbone_gap.hpp"
#include "neurohex/control/climb_extension.hpp"
#include "neurohex/control/error_integrator.hpp"
#include "neurohex/control/fault_monitor.hpp"
#include "neurohex/control/forward_model.hpp"
#include "neurohex/control/novelty_gate.hpp"
#include "neurohex/control/reflexes.hpp"
#include "neurohex/core/fields.hpp"
#include "neurohex/cpg/cpg.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::control {

/// Which backbone control a gait uses.
enum class BackboneMode { None, Gap, Climb };
std::span<const std::pair<BackboneMode, std::string_view>> enum_names(BackboneMode);

/// What the adaptive mechanisms do while one gait runs.
struct GaitBehaviour {
  BackboneMode backbone = BackboneMode::None;
  bool searching = true;  ///< searching reflex (stance, lost ground)
  bool elevation = true;  ///< elevation reflex (swing, hit something)

  NEUROHEX_FIELDS(backbone, searching, elevation)
};

/// Behaviour per gait preset (model.md §2.2, §5). The gap mode switches searching off as the [ref]
/// did (a leg searching down into a 30 cm gap only loses more ground), but keeps elevation on
/// [retuned from the [ref]'s off: front feet that swing into the far platform's face lift over
/// it instead of pushing against it; 15 cm gap seeds 1–30 crossed 29/30 against 2 failures in
/// 12 with it off, docs/control.md].
struct GaitBehaviours {
  GaitBehaviour wave{BackboneMode::Climb, true, true};
  GaitBehaviour tetrapod{BackboneMode::None, true, true};
  GaitBehaviour caterpillar{BackboneMode::Gap, false, true};
  GaitBehaviour tripod{BackboneMode::None, true, true};

  const GaitBehaviour& at(cpg::Gait gait) const;

  NEUROHEX_FIELDS(wave, tetrapod, caterpillar, tripod)
};

/// What is switched off (model.md §7 ablations). All on = the full system.
struct Ablation {
  bool adaptation = true;  ///< off = the pure CPG: every reflex and the backbone control off
  bool reflexes = true;    ///< searching, elevation and the gap reach shifts of the legs
  bool backbone = true;    ///< the BJ control (gap or climbing)

  NEUROHEX_FIELDS(adaptation, reflexes, backbone)
};

/// The CPG of the robot: model.md §2 with the two changes model.md §2.7 measured, shared by the
/// full system and every ablation [retuned, docs/control.md]:
/// - the higher stance (CTr stance 20° instead of 45°, FTi −105…−95°): belly 3.7 → 5.8 cm;
/// - the TC lines delayed by 3 steps, so a leg lifts before it swings forward (clean swing).
cpg::CpgParams robot_cpg_params();

struct ControllerParams {
  cpg::CpgParams cpg = robot_cpg_params();
  ForwardModelParams forward_model;
  ErrorIntegratorParams integrator;
  ReflexParams reflexes;
  GapBackboneParams gap;
  ClimbBackboneParams climb;
  ClimbExtensionParams
      climb_extension;  ///< hind legs stand back while climbing (climb_extension.hpp)
  GaitBehaviours behaviours;
  Ablation ablation;
  FaultMonitorParams faults;  ///< sensor and servo fault detection (fault_monitor.hpp)
  NoveltyGateParams gate;     ///< continual learning's novelty gate (novelty_gate.hpp); off

  /// Throws InputError naming `where` and the key.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(cpg, forward_model, integrator, reflexes, gap, climb, climb_extension, behaviours,
                  ablation, faults, gate)
};

/// Gaits with a trained forward-model output, in output order. The paper trains three
/// (model.md §3.1: M = 3); tripod, flat ground's default gait, is trained too so that the
/// adaptive controller runs on every scenario with its default gait [extension]. Tripod comes
/// last: the gated readout trains each output with its own covariance from a start at rest,
/// so the first three outputs learn exactly what they learned without it.
inline constexpr std::array<cpg::Gait, 4> kTrainedGaits = {
    cpg::Gait::Wave, cpg::Gait::Tetrapod, cpg::Gait::Caterpillar, cpg::Gait::Tripod};
/// "wave, tetrapod, caterpillar, tripod": the first `count` trained gaits, for messages.
std::string trained_gait_list(std::size_t count = kTrainedGaits.size());
/// Output index of a gait, or nothing when the gait has no trained output.
std::optional<int> gait_output(cpg::Gait gait);

/// Everything one leg did in one step (for CSV logs and tests).
struct LegTelemetry {
  ForwardModelStep fm;
  bool stance = true;
  double efference = 0.0;
  double drive = 0.0;       ///< A
  double drive_prev = 0.0;  ///< A_prev
  double elevation = 0.0;   ///< E
  LegReflex reflex;
  double tc_max_shift_deg = 0.0;   ///< gap reach shift
  double fti_max_shift_deg = 0.0;  ///< gap extension shift
  std::uint8_t fault = 0;          ///< fault_monitor.hpp LegFaultBit bits (latched)
  bool gate_open = false;          ///< the novelty gate lets this leg learn (novelty_gate.hpp)
  bool learning = false;           ///< the forward model learned in this step
};

struct ControllerTelemetry {
  std::array<LegTelemetry, kLegCount> legs{};
  double bj_command = 0.0;  ///< BJ command of this step, network units (× 45°)
  GapPhase gap_phase = GapPhase::Idle;
  double obstacle = 0.0;         ///< climbing N0
  double climb_extension = 0.0;  ///< s of the climbing leg extension, −1…1
  bool adaptive_event = false;   ///< a reflex or the backbone acts from the next step
  std::array<std::uint8_t, kRangeSensorCount> range_faults{};  ///< fault_monitor.hpp bits
};

/// Everything of the controller that changes while it runs, apart from the forward models
/// (their filters are ForwardModelState, their reservoir state lives in the networks).
/// make_controller_state gives the state at t = 0; Controller::reset() goes back to it.
struct ControllerState {
  cpg::CpgState cpg;
  cpg::CpgOutput cpg_output;
  cpg::CpgInput input;  ///< what the CPG reads next step: gait MI, offsets, BJ command
  std::array<ErrorIntegratorState, kLegCount> drives{};
  GapBackboneState gap;
  ClimbBackboneState climb;
  FaultMonitor monitor;
  ControllerTelemetry telemetry;
  MotorCommand last_command;  ///< the previous step's command (for the fault monitor)
  bool has_last_command = false;
  std::array<NoveltyGateState, kLegCount> gates{};  ///< novelty_gate.hpp, per leg
};

/// The state at t = 0 of a controller walking `gait` (validated params).
ControllerState make_controller_state(const ControllerParams& params, cpg::Gait gait);

/// Everything of a Controller that its next steps depend on (plain data, for checkpoints):
/// Controller::checkpoint() takes it, Controller::restore() puts it back and
/// Controller::from_checkpoint() builds a controller from it. The active output index follows
/// from the gait and is recomputed.
///
/// @code
///   const ControllerCheckpoint saved = controller.checkpoint();
///   // ... walk on; a fall, a bad trial ...
///   controller.restore(saved);  // the next steps are bit for bit those after the save
/// @endcode
struct ControllerCheckpoint {
  ControllerParams params;
  cpg::Gait gait = cpg::Gait::Tripod;
  std::array<ForwardModelCheckpoint, kLegCount> models;           ///< the six forward models
  std::array<Eigen::VectorXd, kLegCount> start_reservoir_states;  ///< x that reset() goes back to
  ControllerState state;            ///< CPG, integrators, backbone, fault monitor, gates, telemetry
  bool learning_requested = false;  ///< set_learning's switch (the gate opens learning under it)
};

/// The adaptive controller. A value type: copying it copies the weights and the state, so a
/// copy walks on exactly as the original would.
class Controller {
 public:
  /// Fresh, untrained forward models (six reservoirs from leg_seed(seed, i)), learning on.
  Controller(const ControllerParams& params, cpg::Gait gait, std::uint64_t seed);
  /// Trained forward models (from a weights file), learning off.
  Controller(const ControllerParams& params, cpg::Gait gait,
             std::array<LegForwardModel, kLegCount> models);

  /// One control step. Allocates nothing. Non-finite or stuck sensor readings are caught by
  /// the fault monitor (fault_monitor.hpp; telemetry().leg_faults) and never reach the forward
  /// models. Throws NumericalError if a non-finite command would leave the controller.
  MotorCommand step(const SensorFrame& frame);

  /// Back to t = 0 in the current gait: the CPG, the forward models' filters, the error
  /// integrators, the backbone control and the fault monitor restart, and every reservoir goes
  /// back to the state it had when the controller was built (the state stored in a weights
  /// file; zero for fresh networks). Every weight learned so far and the learning switch are
  /// kept. A run of a reset controller is the run of a newly built one with the same weights.
  void reset();

  /// Changes gait while walking (the CPG moves MI smoothly). Throws InputError when the
  /// reservoir predictor has no trained output for it and adaptation is on: a gait outside
  /// kTrainedGaits, or one whose output index the forward models' networks do not have
  /// (networks built with fewer outputs).
  void set_gait(cpg::Gait gait);
  cpg::Gait gait() const { return gait_; }
  void set_learning(bool on);
  /// True when the forward models learn (leg R1's switch; a faulty foot stops its own leg).
  bool learning() const { return models_[0].learning(); }

  const ControllerParams& params() const { return params_; }
  const ControllerState& state() const { return state_; }
  const ControllerTelemetry& telemetry() const { return state_.telemetry; }
  const cpg::CpgOutput& cpg_output() const { return state_.cpg_output; }
  const std::array<LegForwardModel, kLegCount>& models() const { return models_; }
  const FaultMonitor& faults() const { return state_.monitor; }

  /// Copies of the six networks (weights and reservoir state), for saving or a new controller.
  std::array<reservoir::Esn, kLegCount> networks() const;
  /// The six networks as the weights file writes them.
  std::array<const reservoir::Esn*, kLegCount> network_ptrs() const;
  /// The readout weights W_out of the six legs.
  std::array<Eigen::MatrixXd, kLegCount> readouts() const;
  /// Replaces the six readouts (same shapes), keeping their covariances and everything else.
  void set_readouts(const std::array<Eigen::MatrixXd, kLegCount>& w_out);

  /// A copy of the complete state: params, gait, the six forward models (weights, covariances,
  /// reservoir and filter states, learning switches and counters), the reservoirs' start
  /// states, the run state and the learning request.
  ControllerCheckpoint checkpoint() const;
  /// Puts a checkpoint back: after restore(c), the same frames give bit for bit the commands
  /// and telemetry the controller that took `c` gave. The forward models must have this
  /// controller's shapes (a controller built with the same params, or from the same weights
  /// file); from_checkpoint() takes any. Throws InputError (and changes nothing) unless
  /// check(c).
  void restore(const ControllerCheckpoint& c);
  /// Throws InputError naming the mismatch unless `c` fits this controller: valid params, a
  /// known gait with a trained output where adaptation needs one (as set_gait), every
  /// LegForwardModel::check, start states of size N, ring-buffer positions inside their buffers.
  void check(const ControllerCheckpoint& c) const;
  /// A controller whose forward models have the checkpoint's own shapes, in its state.
  static Controller from_checkpoint(const ControllerCheckpoint& c);

 private:
  void run_forward_models(const SensorFrame& frame, const cpg::CpgOutput& out);
  void plan_reflexes();
  void plan_backbone(const SensorFrame& frame);
  void plan_climb_extension(const SensorFrame& frame);
  void isolate_faulty_legs();
  void gate_learning(std::size_t leg, int open_before);
  double trusted_foot_target(Leg leg) const;
  const GaitBehaviour& behaviour() const { return params_.behaviours.at(gait_); }

  ControllerParams params_;
  cpg::Gait gait_;
  int output_ = 0;
  std::array<LegForwardModel, kLegCount> models_;
  std::array<Eigen::VectorXd, kLegCount> start_reservoir_states_;  ///< x at construction
  ControllerState state_;
  bool learning_requested_ = false;  ///< set_learning (with the gate: learning while it is open)
};

}  // namespace neurohex::control
