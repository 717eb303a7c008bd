#include "neurohex/control/controller.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "neurohex/core/error.hpp"
#include "neurohex/core/units.hpp"

namespace neurohex::control {

namespace {
/// Extra delay of every TC line (steps) [model.md §2.7: 2–3 steps give a clean swing; 3 measured].
constexpr int kRobotTcExtraDelay = 3;

constexpr std::array<std::pair<BackboneMode, std::string_view>, 3> kBackboneNames = {
    {{BackboneMode::None, "none"}, {BackboneMode::Gap, "gap"}, {BackboneMode::Climb, "climb"}}};

template <std::size_t... I>
std::array<LegForwardModel, kLegCount> make_models(const ForwardModelParams& p, std::uint64_t seed,
                                                   std::index_sequence<I...>) {
  return {LegForwardModel(p, static_cast<int>(kTrainedGaits.size()),
                          leg_seed(seed, static_cast<int>(I)))...};
}

double deg_per_unit(const std::array<double, 2>& range_deg, const std::array<double, 2>& net) {
  return (range_deg[1] - range_deg[0]) / (net[1] - net[0]);
}

double rad_to_bj_units(const cpg::JointMapParams& p, double rad) {
  return rad_to_deg(rad) / p.bj_range_deg;
}
}  // namespace

cpg::CpgParams robot_cpg_params() {
  cpg::CpgParams p;
  p.joints.posture = cpg::StancePosture::high();
  p.legs.tc_extra_delay = kRobotTcExtraDelay;
  return p;
}

std::span<const std::pair<BackboneMode, std::string_view>> enum_names(BackboneMode) {
  return kBackboneNames;
}

const GaitBehaviour& GaitBehaviours::at(cpg::Gait gait) const {
  switch (gait) {
    case cpg::Gait::Wave:
      return wave;
    case cpg::Gait::Tetrapod:
      return tetrapod;
    case cpg::Gait::Caterpillar:
      return caterpillar;
    case cpg::Gait::Tripod:
      break;
  }
  return tripod;
}

void ControllerParams::validate(std::string_view where) const {
  const std::string w(where);
  cpg.validate(w + ".cpg");
  forward_model.validate(w + ".forward_model");
  integrator.validate(w + ".integrator");
  reflexes.validate(w + ".reflexes");
  gap.validate(w + ".gap");
  climb.validate(w + ".climb");
  climb_extension.validate(w + ".climb_extension");
  faults.validate(w + ".faults");
  gate.validate(w + ".gate");
}

ControllerState make_controller_state(const ControllerParams& params, cpg::Gait gait) {
  ControllerState s;
  s.cpg = cpg::make_cpg_state(params.cpg, cpg::gait_mi(gait));
  s.monitor = FaultMonitor(params.faults);
  s.input.mi = cpg::gait_mi(gait);
  return s;
}

std::string trained_gait_list(std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < std::min(count, kTrainedGaits.size()); ++i) {
    out += (i ? ", " : "") + std::string(cpg::gait_name(kTrainedGaits[i]));
  }
  return out;
}

std::optional<int> gait_output(cpg::Gait gait) {
  for (std::size_t i = 0; i < kTrainedGaits.size(); ++i) {
    if (kTrainedGaits[i] == gait) return static_cast<int>(i);
  }
  return std::nullopt;
}

Controller::Controller(const ControllerParams& params, cpg::Gait gait, std::uint64_t seed)
    : Controller(params, gait,
                 make_models(params.forward_model, seed, std::make_index_sequence<kLegCount>{})) {
  set_learning(true);
}

Controller::Controller(const ControllerParams& params, cpg::Gait gait,
                       std::array<LegForwardModel, kLegCount> models)
    : params_(params), gait_(gait), models_(std::move(models)) {
  params_.cpg.validate("cpg");  // the CPG's own errors first, as cpg::Cpg reports them
  params_.validate("controller");
  for (std::size_t i = 0; i < kLegCount; ++i) {
    start_reservoir_states_[i] = models_[i].network().reservoir().state();
  }
  state_ = make_controller_state(params_, gait);
  set_gait(gait);
  set_learning(false);
}

void Controller::reset() {
  for (std::size_t i = 0; i < kLegCount; ++i) models_[i].restart(start_reservoir_states_[i]);
  state_ = make_controller_state(params_, gait_);
  set_gait(gait_);
  if (params_.gate.enabled) set_learning(learning_requested_);  // every gate restarts closed
}

std::array<reservoir::Esn, kLegCount> Controller::networks() const {
  return {models_[0].network(), models_[1].network(), models_[2].network(),
          models_[3].network(), models_[4].network(), models_[5].network()};
}

std::array<const reservoir::Esn*, kLegCount> Controller::network_ptrs() const {
  std::array<const reservoir::Esn*, kLegCount> out{};
  for (std::size_t i = 0; i < kLegCount; ++i) out[i] = &models_[i].network();
  return out;
}

std::array<Eigen::MatrixXd, kLegCount> Controller::readouts() const {
  std::array<Eigen::MatrixXd, kLegCount> out;
  for (std::size_t i = 0; i < kLegCount; ++i) out[i] = models_[i].readout();
  return out;
}

void Controller::set_readouts(const std::array<Eigen::MatrixXd, kLegCount>& w_out) {
  for (std::size_t i = 0; i < kLegCount; ++i) models_[i].set_readout(w_out[i]);
}

void Controller::set_gait(cpg::Gait gait) {
  auto out = gait_output(gait);
  const int outputs = models_[0].network().outputs();
  if (out && *out >= outputs) out.reset();
  const bool needs_output = params_.forward_model.predictor == Predictor::Reservoir;
  if (!out && needs_output && params_.ablation.adaptation) {
    throw InputError(fmt::format(
        "gait '{}' has no trained forward-model output (the networks have outputs for: {}); "
        "make weights for every gait with 'neurohex train --out FILE', or use --no-adaptation or "
        "--forward-model template",
        cpg::gait_name(gait), trained_gait_list(static_cast<std::size_t>(outputs))));
  }
  gait_ = gait;
  output_ = out.value_or(0);
  state_.input.mi = cpg::gait_mi(gait);
}

void Controller::set_learning(bool on) {
  learning_requested_ = on;
  for (int i = 0; i < kLegCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool gated_off = params_.gate.enabled && !state_.gates[k].open;
    models_[k].set_learning(on && !gated_off && !foot_faulty(state_.monitor.leg_faults(i)));
  }
}

void Controller::gate_learning(std::size_t i, int open_before) {
  auto& leg = state_.telemetry.legs[i];
  const int others_open = open_before - (state_.gates[i].open ? 1 : 0);
  const auto g = novelty_gate_step(params_.gate, state_.gates[i],
                                   {leg.stance, leg.fm.error, leg.fm.target, others_open});
  leg.gate_open = g.open;
  auto& model = models_[i];
  if (g.opened && learning_requested_ && params_.gate.covariance_reset > 0.0) {  // 0: keep ρ
    auto& readout = model.network().readout();
    readout.reset_covariance(readout.shared_covariance() ? 0 : output_,
                             params_.gate.covariance_reset);
  }
  model.set_learning(learning_requested_ && g.open &&
                     !foot_faulty(state_.monitor.leg_faults(static_cast<int>(i))));
}

void Controller::isolate_faulty_legs() {
  for (int i = 0; i < kLegCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::uint8_t bits = state_.monitor.leg_faults(i);
    state_.telemetry.legs[k].fault = bits;
    if (!foot_faulty(bits)) continue;
    // The foot signal is not to be trusted: no learning from it, and no reflex or backbone
    // drive out of its error.
    if (models_[k].learning()) models_[k].set_learning(false);
    auto& d = state_.drives[k];
    d.drive = d.drive_prev = d.integral = d.elevation = 0.0;
    state_.telemetry.legs[k].drive = state_.telemetry.legs[k].drive_prev =
        state_.telemetry.legs[k].elevation = 0.0;
  }
  for (int s = 0; s < kRangeSensorCount; ++s) {
    state_.telemetry.range_faults[static_cast<std::size_t>(s)] = state_.monitor.range_faults(s);
  }
}

void Controller::run_forward_models(const SensorFrame& frame, const cpg::CpgOutput& out) {
  // The gates open at the start of this step (recruitment reads the others', in any leg order).
  const auto open_before = static_cast<int>(std::count_if(state_.gates.begin(), state_.gates.end(),
                                                          [](const auto& g) { return g.open; }));
  for (std::size_t i = 0; i < kLegCount; ++i) {
    auto& leg = state_.telemetry.legs[i];
    leg.stance = out.stance[i];
    leg.efference = out.efference_copy[i];
    leg.learning = models_[i].learning();
    leg.fm = models_[i].step(leg.efference, leg.stance, frame.foot_contact[i], output_);
    if (params_.gate.enabled) gate_learning(i, open_before);
    error_integrator_step(params_.integrator, state_.drives[i],
                          {leg.stance, leg.fm.filtered_error, out.mi, leg.fm.target});
    leg.drive = state_.drives[i].drive;
    leg.drive_prev = state_.drives[i].drive_prev;
    leg.elevation = state_.drives[i].elevation;
  }
}

void Controller::plan_reflexes() {
  const auto& b = behaviour();
  ReflexParams rp = params_.reflexes;
  rp.searching = rp.searching && b.searching;
  rp.elevation = rp.elevation && b.elevation;
  const bool active = params_.ablation.adaptation && params_.ablation.reflexes;
  for (const Leg leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(leg_index(leg));
    auto& offsets = state_.input.offsets[i];
    offsets = cpg::LegOffsets{};
    auto& t = state_.telemetry.legs[i];
    t.reflex = active ? leg_reflex(rp, leg, state_.drives[i]) : LegReflex{};
    offsets.shift(LegJoint::CTr, t.reflex.ctr_offset_deg);
    offsets.shift(LegJoint::FTi, t.reflex.fti_offset_deg);
    offsets.elevate = offsets.hold_tc = t.reflex.elevate;
    state_.telemetry.adaptive_event |= t.reflex.searching || t.reflex.elevate;
  }
}

double Controller::trusted_foot_target(Leg leg) const {
  const auto& t = state_.telemetry.legs[static_cast<std::size_t>(leg_index(leg))];
  // A faulty foot sensor is replaced by what its forward model expects it to read.
  return foot_faulty(t.fault) ? t.fm.prediction : t.fm.target;
}

void Controller::plan_backbone(const SensorFrame& frame) {
  const auto& b = behaviour();
  const bool adapt = params_.ablation.adaptation;
  const auto& jp = params_.cpg.joints;
  state_.input.bj_command.reset();
  state_.telemetry.gap_phase = GapPhase::Idle;
  state_.telemetry.obstacle = 0.0;
  if (adapt && b.backbone == BackboneMode::Gap) {
    const auto gap = gap_backbone_step(params_.gap, state_.gap, state_.drives);
    state_.telemetry.gap_phase = gap.phase;
    if (params_.ablation.backbone) state_.input.bj_command = gap.bj_command;
    if (params_.ablation.reflexes) {
      for (const Leg leg : kAllLegs) {
        const auto i = static_cast<std::size_t>(leg_index(leg));
        const auto& r = jp.ranges.at(leg_position(leg));
        const double tc = gap.tc_max_shift[i] * deg_per_unit(r.tc_deg, jp.tc_network);
        state_.input.offsets[i].max_shift_deg[0] += tc;
        state_.input.offsets[i].max_shift_deg[2] += gap.fti_max_shift_deg[i];
        state_.input.offsets[i].shift(LegJoint::TC, gap.tc_stroke_shift_deg[i]);
        state_.telemetry.legs[i].tc_max_shift_deg = tc;
        state_.telemetry.legs[i].fti_max_shift_deg = gap.fti_max_shift_deg[i];
      }
    }
    state_.telemetry.adaptive_event |= gap.phase != GapPhase::Idle;
  } else if (adapt && b.backbone == BackboneMode::Climb && params_.ablation.backbone) {
    ClimbBackboneInput in;
    in.range = frame.range;
    in.front_foot_target = 0.5 * (trusted_foot_target(Leg::R1) + trusted_foot_target(Leg::L1));
    in.bj_angle = rad_to_bj_units(jp, frame.joint_angle_rad[kBackboneJoint]);
    const auto climb = climb_backbone_step(params_.climb, state_.climb, in);
    state_.input.bj_command = climb.bj_command;
    state_.telemetry.obstacle = climb.obstacle;
    for (const Leg leg : {Leg::R2, Leg::L2}) {
      const auto i = static_cast<std::size_t>(leg_index(leg));
      const auto& r = jp.ranges.at(1);
      state_.input.offsets[i].shift(LegJoint::CTr,
                                    -climb.middle_push * deg_per_unit(r.ctr_deg, jp.ctr_network));
      state_.input.offsets[i].shift(LegJoint::FTi,
                                    climb.middle_push * deg_per_unit(r.fti_deg, jp.fti_network));
    }
    state_.telemetry.adaptive_event |= std::abs(climb.bj_command - jp.bj_normal) > 1e-9;
  }
  state_.telemetry.bj_command = state_.input.bj_command.value_or(jp.bj_normal);
}

void Controller::plan_climb_extension(const SensorFrame& frame) {
  const bool active = params_.ablation.adaptation && params_.ablation.reflexes &&
                      behaviour().backbone == BackboneMode::Climb;
  const double s =
      active ? climb_extension_level(params_.climb_extension, rad_to_deg(frame.pitch_rad)) : 0.0;
  state_.telemetry.climb_extension = s;
  for (const Leg leg : kAllLegs) {
    auto& offsets = state_.input.offsets[static_cast<std::size_t>(leg_index(leg))];
    state_.telemetry.adaptive_event |=
        apply_climb_extension(params_.climb_extension, s, leg, offsets);
  }
}

MotorCommand Controller::step(const SensorFrame& raw) {
  const SensorFrame& frame =
      state_.monitor.observe(raw, state_.last_command, state_.has_last_command);
  state_.input.yaw_rad = std::isfinite(frame.yaw_rad) ? frame.yaw_rad : 0.0;
  state_.cpg_output = cpg::cpg_step(params_.cpg, state_.cpg, state_.input);
  const cpg::CpgOutput& out = state_.cpg_output;
  run_forward_models(frame, out);
  isolate_faulty_legs();
  state_.telemetry.adaptive_event = false;
  plan_reflexes();
  plan_backbone(frame);
  plan_climb_extension(frame);
  for (const double q : out.command.target_rad) {
    if (!std::isfinite(q)) throw NumericalError("controller: non-finite joint target");
  }
  state_.last_command = out.command;
  state_.has_last_command = true;
  return out.command;
}

}  // namespace neurohex::control
