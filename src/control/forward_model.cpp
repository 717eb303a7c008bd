#include "neurohex/control/forward_model.hpp"

#include <string>
#include <vector>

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

void TemplateParams::validate(std::string_view where) const {
  require_in(where, "lag_steps", lag_steps, 0, kMaxTemplateLag);
}

void ForwardModelParams::validate(std::string_view where) const {
  const std::string w(where);
  esn.validate(w + ".esn");
  foot.validate(w + ".foot");
  template_predictor.validate(w + ".template");
}

LegForwardModel::LegForwardModel(const ForwardModelParams& params, int outputs, std::uint64_t seed)
    : params_(params), network_(params.esn, 1, outputs, seed) {}

LegForwardModel::LegForwardModel(const ForwardModelParams& params, reservoir::Esn network)
    : params_(params), network_(std::move(network)) {}

void LegForwardModel::reset_state() {
  network_.reset_state();
  state_ = ForwardModelState{};
}

void LegForwardModel::restart(const Eigen::VectorXd& reservoir_state) {
  reset_state();
  network_.reservoir().set_state(reservoir_state);
}

void LegForwardModel::set_readout(const Eigen::MatrixXd& w_out) {
  auto& readout = network_.readout();
  std::vector<Eigen::MatrixXd> cov;
  cov.reserve(static_cast<std::size_t>(readout.covariance_count()));
  for (int k = 0; k < readout.covariance_count(); ++k) cov.push_back(readout.covariance(k));
  readout.set(w_out, cov);
}

double LegForwardModel::template_prediction(bool stance) {
  auto& s = state_;
  const auto size = static_cast<int>(s.stance_history.size());
  s.stance_history[static_cast<std::size_t>(s.history_head)] = stance;
  const int read = (s.history_head - params_.template_predictor.lag_steps + size) % size;
  s.history_head = (s.history_head + 1) % size;
  const double signal = s.stance_history[static_cast<std::size_t>(read)] ? -1.0 : 1.0;
  const double a = params_.foot.target_retention;
  s.template_state = (1.0 - a) * signal + a * s.template_state;
  return s.template_state;
}

ForwardModelStep LegForwardModel::step(double efference, bool stance, double foot_contact,
                                       int gait_output) {
  ForwardModelStep out;
  out.target = foot_target_step(params_.foot, state_.foot, foot_contact);
  if (params_.predictor == Predictor::Template) {
    out.prediction = template_prediction(stance);
  } else {
    network_.step(efference);
    out.prediction = network_.predict(gait_output);
    network_.train(gait_output, out.target);
  }
  out.filtered_error = foot_error_step(params_.foot, state_.foot, out.prediction);
  out.error = state_.foot.error;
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
