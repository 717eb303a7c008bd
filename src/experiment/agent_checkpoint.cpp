// Checkpoints of the built-in agents: the pure CPG agent's complete state and the adaptive
// agent's run state (its controller has its own, control::Controller::checkpoint()).
#include <fmt/format.h>

#include <string>

#include "neurohex/core/error.hpp"
#include "neurohex/experiment/adaptive_agent.hpp"
#include "neurohex/experiment/cpg_agent.hpp"

namespace neurohex::experiment {

namespace {
constexpr const char* kCpgAgentWhere = "cpg agent checkpoint";
constexpr const char* kAdaptiveAgentWhere = "adaptive agent checkpoint";
}  // namespace

// --- CpgAgent ----------------------------------------------------------------------------------

CpgAgentCheckpoint CpgAgent::checkpoint() const {
  return {params_, cpg_, input_, report_};
}

void CpgAgent::check(const CpgAgentCheckpoint& c) const {
  const auto gait = static_cast<std::size_t>(c.params.gait);
  if (gait >= cpg::enum_names(cpg::Gait{}).size()) {
    throw InputError(fmt::format("{}: gait {} does not exist; valid: {}", kCpgAgentWhere,
                                 static_cast<int>(c.params.gait), cpg::gait_name_list()));
  }
  c.params.validate(kCpgAgentWhere);
  c.cpg.params().validate(std::string(kCpgAgentWhere) + ".cpg (the running CPG)");
}

void CpgAgent::restore(const CpgAgentCheckpoint& c) {
  check(c);
  params_ = c.params;
  cpg_ = c.cpg;
  input_ = c.input;
  report_ = c.report;
}

// --- AdaptiveAgent -----------------------------------------------------------------------------

AdaptiveAgentCheckpoint AdaptiveAgent::checkpoint() const {
  return {skip_steps_,       steps_,         report_,        stats_,      searching_events_,
          elevation_events_, was_searching_, was_elevating_, bj_max_deg_, bj_min_deg_};
}

void AdaptiveAgent::check(const AdaptiveAgentCheckpoint& c) const {
  if (c.stats_skip_steps < 0 || c.steps < 0) {
    throw InputError(fmt::format("{}: stats_skip_steps = {} and steps = {} must be >= 0",
                                 kAdaptiveAgentWhere, c.stats_skip_steps, c.steps));
  }
}

void AdaptiveAgent::restore(const AdaptiveAgentCheckpoint& c) {
  check(c);
  skip_steps_ = c.stats_skip_steps;
  steps_ = c.steps;
  report_ = c.report;
  stats_ = c.stats;
  searching_events_ = c.searching_events;
  elevation_events_ = c.elevation_events;
  was_searching_ = c.was_searching;
  was_elevating_ = c.was_elevating;
  bj_max_deg_ = c.bj_max_deg;
  bj_min_deg_ = c.bj_min_deg;
}

}  // namespace neurohex::experiment
