#include "neurohex/experiment/episode.hpp"

#include <chrono>

#include "neurohex/core/error.hpp"

namespace neurohex::experiment {

namespace {
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

Episode::Episode(const sim::WorldParams& world, Agent* agent, double contact_threshold,
                 long reserve_steps)
    : world_(world),
      agent_(agent),
      contact_threshold_(contact_threshold),
      reserve_steps_(reserve_steps),
      judge_(world.terrain.kind, world_.layout()),
      agreement_(contact_threshold, reserve_steps) {}

const SensorFrame& Episode::reset(std::uint64_t seed) {
  judge_ = sim::SuccessJudge(world_.params().terrain.kind, world_.layout());
  agreement_ = ContactAgreementMeter(contact_threshold_, reserve_steps_);
  meter_.reset();
  steps_ = 0;
  last_ = EpisodeStep{};
  frame_ = world_.reset(seed);
  if (agent_ != nullptr) agent_->reset(seed);
  meter_.emplace(world_);
  last_.pose = world_.body_pose();
  return frame_;
}

const EpisodeStep& Episode::step(const MotorCommand* action) {
  if (!meter_) throw InputError("Episode::step: call reset() first");
  if (action == nullptr) {
    if (agent_ == nullptr) throw InputError("Episode::step: no action and no agent");
    last_.command = agent_->step(frame_);
    last_.report = agent_->report();
  } else {
    last_.command = *action;
    last_.report = AgentReport{};
  }
  const double x_before = last_.pose.com_m[0];
  const auto start = std::chrono::steady_clock::now();
  try {
    frame_ = world_.step(last_.command);
  } catch (const sim::SimulationError&) {
    world_step_s_ += seconds_since(start);
    throw;
  }
  world_step_s_ += seconds_since(start);
  ++steps_;
  last_.pose = world_.body_pose();
  last_.reward = last_.pose.com_m[0] - x_before;
  meter_->observe(world_);
  judge_.observe(last_.pose, frame_.time_s);
  if (last_.report.has_stance) agreement_.add(last_.report.stance, frame_.foot_contact);
  return last_;
}

EpisodeState Episode::save_state() const {
  return EpisodeState{world_.save_state(), judge_, agreement_, meter_, frame_, last_, steps_};
}

void Episode::restore_state(const EpisodeState& state) {
  world_.restore_state(state.world);
  judge_ = state.judge;
  agreement_ = state.agreement;
  meter_ = state.meter;
  frame_ = state.frame;
  last_ = state.last;
  steps_ = state.steps;
}

ContactAgreement Episode::agreement(int max_lag, long skip) const {
  return agreement_.result(max_lag, skip);
}

}  // namespace neurohex::experiment
