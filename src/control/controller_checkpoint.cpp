// Checkpoints of the forward models and the controller: take the complete state, check a
// checkpoint against an object's shape, put it back, or build an object of the saved shape.
// Every restore checks first and then only assigns values of the checked shapes, so a refused
// checkpoint changes nothing.
#include <fmt/format.h>

#include <array>
#include <optional>
#include <utility>

#include "neurohex/control/controller.hpp"
#include "neurohex/control/forward_model.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::control {

namespace {

constexpr const char* kForwardModelWhere = "forward model checkpoint";
constexpr const char* kControllerWhere = "controller checkpoint";

/// Throws InputError unless 0 ≤ value < count.
void require_index(const char* what, long value, long count) {
  if (value < 0 || value >= count) {
    throw InputError(
        fmt::format("{}: {} = {} is outside 0..{}", kControllerWhere, what, value, count - 1));
  }
}

/// The checks that need no controller: params, gait and the positions in the run state's
/// ring buffers (the positions a step indexes with).
void check_values(const ControllerCheckpoint& c) {
  c.params.validate(kControllerWhere);
  require_index("gait", static_cast<long>(c.gait),
                static_cast<long>(cpg::enum_names(cpg::Gait{}).size()));
  for (const auto& g : c.state.gates) {
    require_index("novelty gate head", g.head, kMaxGateStrides);
    require_index("novelty gate stride count", g.count, kMaxGateStrides + 1);
  }
  require_index("climbing delay head", c.state.climb.delay_head, kMaxRangeDelaySteps);
}

/// The output index of `gait` for networks with `outputs` outputs (as Controller::set_gait).
std::optional<int> usable_output(cpg::Gait gait, int outputs) {
  auto out = gait_output(gait);
  if (out && *out >= outputs) out.reset();
  return out;
}

template <std::size_t... I>
std::array<LegForwardModel, kLegCount> models_from(
    const std::array<ForwardModelCheckpoint, kLegCount>& c, std::index_sequence<I...>) {
  return {LegForwardModel::from_checkpoint(c[I])...};
}

}  // namespace

// --- LegForwardModel ---------------------------------------------------------------------------

ForwardModelCheckpoint LegForwardModel::checkpoint() const {
  return {params_, state_, network_.checkpoint()};
}

void LegForwardModel::check(const ForwardModelCheckpoint& c) const {
  c.params.validate(kForwardModelWhere);
  const auto size = static_cast<int>(c.state.stance_history.size());
  if (c.state.history_head < 0 || c.state.history_head >= size) {
    throw InputError(fmt::format("{}: template buffer position {} is outside 0..{}",
                                 kForwardModelWhere, c.state.history_head, size - 1));
  }
  network_.check(c.network);
}

void LegForwardModel::restore(const ForwardModelCheckpoint& c) {
  check(c);
  network_.restore(c.network);
  params_ = c.params;
  state_ = c.state;
}

LegForwardModel LegForwardModel::from_checkpoint(const ForwardModelCheckpoint& c) {
  LegForwardModel m(c.params, reservoir::Esn::from_checkpoint(c.network));
  m.restore(c);
  return m;
}

// --- Controller --------------------------------------------------------------------------------

ControllerCheckpoint Controller::checkpoint() const {
  ControllerCheckpoint c{params_, gait_, {}, start_reservoir_states_, state_, learning_requested_};
  for (std::size_t i = 0; i < kLegCount; ++i) c.models[i] = models_[i].checkpoint();
  return c;
}

void Controller::check(const ControllerCheckpoint& c) const {
  check_values(c);
  for (std::size_t i = 0; i < kLegCount; ++i) {
    const auto leg = leg_name(kAllLegs[i]);
    try {
      models_[i].check(c.models[i]);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}, leg {}: {}", kControllerWhere, leg, e.what()));
    }
    const Eigen::Index n = models_[i].network().size();
    if (c.start_reservoir_states[i].size() != n) {
      throw InputError(fmt::format("{}, leg {}: the start state has {} values, expected {}",
                                   kControllerWhere, leg, c.start_reservoir_states[i].size(), n));
    }
  }
  const bool needs_output =
      c.params.forward_model.predictor == Predictor::Reservoir && c.params.ablation.adaptation;
  const int outputs = models_[0].network().outputs();
  if (needs_output && !usable_output(c.gait, outputs)) {
    throw InputError(fmt::format(
        "{}: gait '{}' has no trained forward-model output (the networks have outputs for: {})",
        kControllerWhere, cpg::gait_name(c.gait),
        trained_gait_list(static_cast<std::size_t>(outputs))));
  }
}

void Controller::restore(const ControllerCheckpoint& c) {
  check(c);
  params_ = c.params;
  gait_ = c.gait;
  output_ = usable_output(gait_, models_[0].network().outputs()).value_or(0);
  for (std::size_t i = 0; i < kLegCount; ++i) {
    models_[i].restore(c.models[i]);
    start_reservoir_states_[i] = c.start_reservoir_states[i];
  }
  state_ = c.state;
  learning_requested_ = c.learning_requested;
}

Controller Controller::from_checkpoint(const ControllerCheckpoint& c) {
  check_values(c);  // before the constructor indexes with the gait
  Controller ctl(c.params, c.gait, models_from(c.models, std::make_index_sequence<kLegCount>{}));
  ctl.restore(c);
  return ctl;
}

}  // namespace neurohex::control
