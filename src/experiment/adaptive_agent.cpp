#include "neurohex/experiment/adaptive_agent.hpp"

#include "neurohex/control/ablation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <utility>

#include "neurohex/core/units.hpp"
#include "neurohex/experiment/signals.hpp"

namespace neurohex::experiment {

void PredictionStats::add(double target, double prediction) {
  ++n;
  const double delta = target - mean;
  mean += delta / static_cast<double>(n);
  m2 += delta * (target - mean);
  sq_error += (prediction - target) * (prediction - target);
}

double PredictionStats::nrmse() const {
  if (n == 0 || m2 <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(sq_error / static_cast<double>(n)) / std::sqrt(m2 / static_cast<double>(n));
}

std::string ablation_name(const control::ControllerParams& p) {
  return control::ablation_label(p);
}

AdaptiveAgent::AdaptiveAgent(std::shared_ptr<control::Controller> controller, long stats_skip_steps)
    : controller_(std::move(controller)), skip_steps_(stats_skip_steps) {
  report_.has_stance = true;
}

std::string AdaptiveAgent::name() const {
  return "adaptive:" + ablation_name(controller_->params());
}

void AdaptiveAgent::reset(std::uint64_t) {
  controller_->reset();
  steps_ = 0;
  report_ = AgentReport{};
  report_.has_stance = true;
  stats_ = {};
  searching_events_ = {};
  elevation_events_ = {};
  was_searching_ = {};
  was_elevating_ = {};
  bj_max_deg_ = kNoBjMaxDeg;
  bj_min_deg_ = kNoBjMinDeg;
}

void AdaptiveAgent::copy_run_state(const AdaptiveAgent& other) {
  std::shared_ptr<control::Controller> own = controller_;
  *this = other;
  controller_ = std::move(own);
}

MotorCommand AdaptiveAgent::step(const SensorFrame& frame) {
  const MotorCommand command = controller_->step(frame);
  const auto& t = controller_->telemetry();
  const cpg::Steering& steering = controller_->cpg_output().steering;
  report_.steering = {steering.i3, steering.i4};
  for (std::size_t i = 0; i < kLegCount; ++i) {
    const auto& leg = t.legs[i];
    report_.stance[i] = leg.stance;
    if (steps_ >= skip_steps_) stats_[i].add(leg.fm.target, leg.fm.prediction);
    if (leg.reflex.searching && !was_searching_[i]) ++searching_events_[i];
    if (leg.reflex.elevate && !was_elevating_[i]) ++elevation_events_[i];
    was_searching_[i] = leg.reflex.searching;
    was_elevating_[i] = leg.reflex.elevate;
  }
  const double bj_deg = rad_to_deg(frame.joint_angle_rad[kBackboneJoint]);
  if (std::isfinite(bj_deg)) {  // a broken BJ sensor must not poison the extremes
    bj_max_deg_ = std::max(bj_max_deg_, bj_deg);
    bj_min_deg_ = std::min(bj_min_deg_, bj_deg);
  }
  ++steps_;
  return command;
}

void AdaptiveAgent::signals(SignalVisitor& v) const {
  visit_controller_signals(controller_->telemetry(), controller_->params().cpg.joints.bj_range_deg,
                           v);
}

void AdaptiveAgent::add_summary(nlohmann::json& summary) const {
  nlohmann::json nrmse = nlohmann::json::object();
  nlohmann::json searching = nlohmann::json::object();
  nlohmann::json elevation = nlohmann::json::object();
  for (const Leg leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(leg_index(leg));
    const std::string n(leg_name(leg));
    const double e = stats_[i].nrmse();
    nrmse[n] = std::isfinite(e) ? nlohmann::json(e) : nlohmann::json(nullptr);
    searching[n] = searching_events_[i];
    elevation[n] = elevation_events_[i];
  }
  summary["fm_nrmse"] = nrmse;
  summary["searching_events"] = searching;
  summary["elevation_events"] = elevation;
  summary["bj_max_deg"] = steps_ > 0 ? bj_max_deg_ : 0.0;
  summary["bj_min_deg"] = steps_ > 0 ? bj_min_deg_ : 0.0;
  summary["faults"] = faults_json();
}

nlohmann::json AdaptiveAgent::faults_json() const {
  const control::FaultMonitor& m = controller_->faults();
  nlohmann::json legs = nlohmann::json::object();
  for (const Leg leg : kAllLegs) {
    const int i = leg_index(leg);
    if (m.leg_faults(i) == 0) continue;
    legs[std::string(leg_name(leg))] = {{"faults", control::leg_fault_names(m.leg_faults(i))},
                                        {"first_step", m.leg_fault_step(i)}};
  }
  nlohmann::json range = nlohmann::json::object();
  for (int s = 0; s < kRangeSensorCount; ++s) {
    if (m.range_faults(s) != 0) {
      range[s == 0 ? "left" : "right"] = control::range_fault_names(m.range_faults(s));
    }
  }
  return {{"any", m.any()}, {"legs", legs}, {"range", range}};
}

}  // namespace neurohex::experiment
