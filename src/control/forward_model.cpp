#include "neurohex/control/forward_model.hpp"

#include "neurohex/core/validate.hpp"

namespace neurohex::control {

namespace {
/// λ of Eq. 1 for the robot's forward models [retuned from 0.9, see robot_esn_params()].
constexpr double kRobotReservoirLeak = 0.3;

constexpr std::array<std::pair<Predictor, std::string_view>, 2> kPredictorNames = {
    {{Predictor::Reservoir, "reservoir"}, {Predictor::Template, "template"}}};
}  // namespace

std::span<const std::pair<Predictor, std::string_view>> enum_names(Predictor) {
  return kPredictorNames;
}

reservoir::EsnParams robot_esn_params() {
  reservoir::EsnParams p;
  p.reservoir.leak = kRobotReservoirLeak;
  return p;
}

void TemplateParams::validate(const std::string& where) const {
  require_in(where, "lag_steps", lag_steps, 0, kMaxTemplateLag);
}

void ForwardModelParams::validate(const std::string& where) const {
  esn.validate(where + ".esn");
  foot.validate(where + ".foot");
  template_predictor.validate(where + ".template");
}

LegForwardModel::LegForwardModel(const ForwardModelParams& params, int outputs, std::uint64_t seed)
    : params_(params), network_(params.esn, 1, outputs, seed) {
  stance_history_.fill(true);
}

LegForwardModel::LegForwardModel(const ForwardModelParams& params, reservoir::Esn network)
    : params_(params), network_(std::move(network)) {
  stance_history_.fill(true);
}

void LegForwardModel::reset_state() {
  network_.reset_state();
  foot_ = FootSignalState{};
  stance_history_.fill(true);
  history_head_ = 0;
  template_state_ = -1.0;
}

double LegForwardModel::template_prediction(bool stance) {
  const auto size = static_cast<int>(stance_history_.size());
  stance_history_[static_cast<std::size_t>(history_head_)] = stance;
  const int read = (history_head_ - params_.template_predictor.lag_steps + size) % size;
  history_head_ = (history_head_ + 1) % size;
  const double signal = stance_history_[static_cast<std::size_t>(read)] ? -1.0 : 1.0;
  const double a = params_.foot.target_retention;
  template_state_ = (1.0 - a) * signal + a * template_state_;
  return template_state_;
}

ForwardModelStep LegForwardModel::step(double efference, bool stance, double foot_contact,
                                       int gait_output) {
  ForwardModelStep out;
  out.target = update_target(params_.foot, foot_, foot_contact);
  if (params_.predictor == Predictor::Template) {
    out.prediction = template_prediction(stance);
  } else {
    network_.step(efference);
    out.prediction = network_.predict(gait_output);
    network_.train(gait_output, out.target);
  }
  out.filtered_error = update_error(params_.foot, foot_, out.prediction);
  out.error = foot_.error;
  return out;
}

std::uint64_t leg_seed(std::uint64_t base_seed, int leg) {
  // splitmix64 step: well-separated seeds for neighbouring legs and base seeds.
  std::uint64_t z = base_seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(leg + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace neurohex::control
