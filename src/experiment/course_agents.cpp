#include "neurohex/experiment/course_agents.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <utility>

#include "neurohex/core/error.hpp"
#include "neurohex/experiment/signals.hpp"

namespace neurohex::experiment {

namespace {

int behaviour_rank(control::Behaviour b) {
  return b == control::Behaviour::Climb ? 2 : b == control::Behaviour::Gap ? 1 : 0;
}

control::Behaviour section_behaviour(const sim::CourseSection& s) {
  switch (s.kind) {
    case sim::SectionKind::Obstacle:
    case sim::SectionKind::Stairs:
      return control::Behaviour::Climb;
    case sim::SectionKind::Slope:
      return s.angle_deg > 0 ? control::Behaviour::Climb : control::Behaviour::Cruise;
    case sim::SectionKind::Gap:
      return control::Behaviour::Gap;
    case sim::SectionKind::Flat:
    case sim::SectionKind::Uneven:
      break;
  }
  return control::Behaviour::Cruise;
}

}  // namespace

std::unique_ptr<AdaptiveAgent> make_adaptive_agent(const RunConfig& config, cpg::Gait gait) {
  RunConfig c = config;
  c.gait = std::string(cpg::gait_name(gait));
  std::unique_ptr<Agent> agent = make_agent(c);
  auto* adaptive = dynamic_cast<AdaptiveAgent*>(agent.get());
  if (!adaptive) {
    throw InputError(
        "a gait-switching run needs the adaptive controller: pass --weights (from 'neurohex "
        "train --out weights.json') or --learn");
  }
  agent.release();
  return std::unique_ptr<AdaptiveAgent>(adaptive);
}

void require_selector_gaits(const std::string& path, const control::GaitSelectorParams& p) {
  std::ifstream in(path);
  nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("gaits") ||
      !doc["gaits"].is_array()) {
    return;  // not readable as weights: the weights loader names the problem
  }
  for (const auto b :
       {control::Behaviour::Cruise, control::Behaviour::Gap, control::Behaviour::Climb}) {
    const std::string gait(cpg::gait_name(control::behaviour_gait(p, b)));
    if (std::ranges::find(doc["gaits"], nlohmann::json(gait)) == doc["gaits"].end()) {
      throw InputError(fmt::format(
          "{}: gaits = {} lack {}, which --gait auto walks in its {} mode; make weights that "
          "cover every gait with 'neurohex train --out {}'",
          path, doc["gaits"].dump(), gait, control::behaviour_name(b), path));
    }
  }
}

std::unique_ptr<Agent> make_auto_agent(const RunConfig& config) {
  const control::GaitSelectorParams& params = config.gait_selector;
  params.validate("gait_selector");
  if (config.needs_weights() && !config.weights.empty()) {
    require_selector_gaits(config.weights, params);
  }
  return std::make_unique<AutoAgent>(make_adaptive_agent(config, params.cruise_gait), params);
}

SwitchingAgent::SwitchingAgent(std::unique_ptr<AdaptiveAgent> inner, std::string variant)
    : inner_(std::move(inner)),
      variant_(std::move(variant)),
      start_gait_(inner_->controller().gait()) {}

void SwitchingAgent::reset(std::uint64_t seed) {
  inner_->reset(seed);
  changes_.clear();
}

void SwitchingAgent::change_gait(cpg::Gait gait, double time_s, std::string cause) {
  control::Controller& c = inner_->controller();
  if (gait == c.gait()) return;
  changes_.push_back({time_s, c.gait(), gait, std::move(cause)});
  c.set_gait(gait);
}

namespace {
// The gait and the backbone mode as recorded signals (numbers, so that they fit the series).
constexpr Signal kGaitSignal{"gait", "",
                             "the CPG's gait: 0 wave, 1 tetrapod, 2 caterpillar, 3 tripod",
                             SignalFormat::Integer};
constexpr Signal kBackboneModeSignal{"backbone_mode", "",
                                     "the gait's backbone control: 0 none, 1 gap, 2 climbing",
                                     SignalFormat::Integer};
}  // namespace

void SwitchingAgent::signals(SignalVisitor& v) const {
  inner_->signals(v);
  const control::Controller& c = inner_->controller();
  v(kGaitSignal, {}, static_cast<double>(c.gait()));
  v(kBackboneModeSignal, {}, static_cast<double>(c.params().behaviours.at(c.gait()).backbone));
}

void SwitchingAgent::add_summary(nlohmann::json& summary) const {
  inner_->add_summary(summary);
  summary["gait"] = variant_;
  summary["start_gait"] = std::string(cpg::gait_name(start_gait_));
  nlohmann::json list = nlohmann::json::array();
  for (const auto& g : changes_) {
    list.push_back({{"time_s", g.time_s},
                    {"from", std::string(cpg::gait_name(g.from))},
                    {"to", std::string(cpg::gait_name(g.to))},
                    {"cause", g.cause}});
  }
  summary["gait_changes"] = list;
}

AutoAgent::AutoAgent(std::unique_ptr<AdaptiveAgent> inner, const control::GaitSelectorParams& p)
    : SwitchingAgent(std::move(inner), "auto"), params_(p) {
  params_.validate("selector");
  const control::Controller& c = inner_->controller();
  const bool reservoir = c.params().forward_model.predictor == control::Predictor::Reservoir;
  for (const auto b :
       {control::Behaviour::Cruise, control::Behaviour::Gap, control::Behaviour::Climb}) {
    const cpg::Gait g = control::behaviour_gait(params_, b);
    if (reservoir && c.params().ablation.adaptation && !control::gait_output(g)) {
      throw InputError(fmt::format(
          "--gait auto walks {} ({}) but the forward models have no output for it; make weights "
          "that cover every gait with 'neurohex train --out weights.json'",
          cpg::gait_name(g), control::behaviour_name(b)));
    }
  }
}

void AutoAgent::reset(std::uint64_t seed) {
  SwitchingAgent::reset(seed);
  state_ = {};
  decision_ = {};
}

MotorCommand AutoAgent::step(const SensorFrame& frame) {
  const MotorCommand command = inner_->step(frame);
  const auto in = control::selector_input(frame, inner_->controller().telemetry());
  decision_ = control::gait_selector_step(params_, state_, in);
  if (decision_.changed) {
    change_gait(decision_.gait, frame.time_s, std::string(control::cause_name(decision_.cause)));
  }
  return command;
}

OracleAgent::OracleAgent(std::unique_ptr<AdaptiveAgent> inner, sim::Course course,
                         const control::GaitSelectorParams& gaits, OracleParams params)
    : SwitchingAgent(std::move(inner), "oracle"),
      course_(std::move(course)),
      extents_(sim::course_extents(course_)),
      gaits_(gaits),
      params_(params) {}

void OracleAgent::reset(std::uint64_t seed) {
  SwitchingAgent::reset(seed);
  rear_x_m_ = -1.0;
  behaviour_ = control::Behaviour::Cruise;
}

void OracleAgent::on_step(sim::World& world, long) {
  rear_x_m_ = world.body_pose().com_m[0];
}

control::Behaviour OracleAgent::wanted() const {
  control::Behaviour best = control::Behaviour::Cruise;
  const double lo = rear_x_m_ - params_.behind_m, hi = rear_x_m_ + params_.ahead_m;
  for (std::size_t i = 0; i < extents_.size(); ++i) {
    if (extents_[i].end_x_m < lo || extents_[i].start_x_m > hi) continue;
    const control::Behaviour b = section_behaviour(course_.sections[i]);
    if (behaviour_rank(b) > behaviour_rank(best)) best = b;
  }
  return best;
}

MotorCommand OracleAgent::step(const SensorFrame& frame) {
  const MotorCommand command = inner_->step(frame);
  const control::Behaviour b = wanted();
  if (b != behaviour_) {
    behaviour_ = b;
    change_gait(control::behaviour_gait(gaits_, b), frame.time_s,
                "terrain:" + std::string(control::behaviour_name(b)));
  }
  return command;
}

}  // namespace neurohex::experiment
