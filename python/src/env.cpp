#include "env.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "neurohex/core/error.hpp"
#include "neurohex/experiment/adaptive_agent.hpp"
#include "neurohex/experiment/course_agents.hpp"
#include "neurohex/experiment/cpg_agent.hpp"
#include "neurohex/experiment/run_config.hpp"

namespace neurohex::python {
namespace {

/// Slack of the time-limit comparison: steps·(1/27) accumulates rounding, the limit is exact.
constexpr double kTimeLimitSlackS = 1e-9;

/// The agent behind the Env's built-in controller (what the CLI would build for it).
std::unique_ptr<experiment::Agent> make_agent(const EnvConfig& c) {
  if (c.pure_cpg) {
    experiment::CpgAgentParams p;
    p.gait = c.gait;
    p.cpg = control::ControllerParams{}.cpg;
    return std::make_unique<experiment::CpgAgent>(p);
  }
  if (!c.controller) return nullptr;
  auto adaptive = std::make_unique<experiment::AdaptiveAgent>(
      c.controller->shared(), c.controller->controller().params().integrator.warmup_steps);
  if (!c.auto_gait) return adaptive;
  return std::make_unique<experiment::AutoAgent>(std::move(adaptive),
                                                 control::GaitSelectorParams{});
}

}  // namespace

const double Env::kContactThreshold = experiment::RunConfig{}.contact_threshold;

Env::Env(EnvConfig config)
    : config_(std::move(config)),
      agent_(make_agent(config_)),
      episode_(config_.world, agent_.get(), kContactThreshold),
      episode_seed_(config_.seed) {
  config_.camera.validate("Env.camera", episode_.world().model()->nbody);
}

const SensorFrame& Env::reset(std::optional<std::uint64_t> seed) {
  if (seed) {
    episode_seed_ = *seed;
  } else if (started_) {
    ++episode_seed_;
  }
  // An auto-gait episode starts in the cruise gait, as `neurohex run --gait auto` does (the
  // agent's reset restarts the controller at t = 0 in its current gait).
  if (config_.auto_gait) config_.controller->set_gait(config_.gait);
  const SensorFrame& frame = episode_.reset(episode_seed_);
  if (renderer_) renderer_stale_ = true;
  metrics_ = EpisodeMetrics{};
  last_action_ = world().stand_command();
  started_ = true;
  done_ = false;
  return frame;
}

EnvStep Env::step(const MotorCommand* action) {
  if (!started_) throw std::runtime_error("Env.step: call reset() first");
  if (done_) throw std::runtime_error("Env.step: the episode is over; call reset()");
  if (action == nullptr && !agent_) {
    throw InputError(
        "Env.step: no action given and the Env has no controller (pass an array of 19 joint "
        "targets, or build Env(controller=\"cpg\") to let the built-in controller act)");
  }
  if (action != nullptr) {
    for (int i = 0; i < kJointCount; ++i) {
      if (!std::isfinite(action->target_rad[static_cast<std::size_t>(i)])) {
        throw InputError(fmt::format("Env.step: action[{}] ({}) is not finite", i, joint_name(i)));
      }
    }
  }
  EnvStep out;
  try {
    const experiment::EpisodeStep& s = episode_.step(action);
    last_action_ = s.command;
    out.reward = s.reward;
  } catch (const sim::SimulationError& e) {
    last_action_ = episode_.last_step().command;
    metrics_.unstable = true;
    metrics_.failure = e.what();
    done_ = true;
    out.frame = frame();
    out.terminated = true;
    return out;
  }
  observe();
  out.frame = frame();
  out.terminated = metrics_.flipped || metrics_.success.value_or(false);
  out.truncated =
      !out.terminated && metrics_.time_s >= world().layout().time_limit_s - kTimeLimitSlackS;
  done_ = out.terminated || out.truncated;
  return out;
}

void Env::observe() {
  const experiment::WalkMetrics& w = episode_.metrics();
  const sim::SuccessJudge& judge = episode_.judge();
  metrics_.time_s = static_cast<double>(world().steps()) * kControlStepS;
  metrics_.steps = world().steps();
  metrics_.distance_m = w.distance_m;
  metrics_.lateral_drift_m = w.lateral_drift_m;
  metrics_.heading_change_deg = w.heading_change_deg;
  metrics_.max_roll_deg = w.max_roll_deg;
  metrics_.max_pitch_deg = w.max_pitch_deg;
  metrics_.energy_j = w.energy_j;
  metrics_.cost_of_transport = w.cost_of_transport;
  metrics_.flipped = judge.flipped();
  metrics_.success = judge.success();
  metrics_.reached_at_s = judge.reached_at_s();
}

const render::RgbImage& Env::render() {
  if (!started_) throw std::runtime_error("Env.render: call reset() first");
  if (!renderer_) {
    renderer_.emplace(world().model(), config_.render_width, config_.render_height);
  } else if (renderer_stale_) {
    renderer_->upload_height_fields(world().model());
  }
  renderer_stale_ = false;
  renderer_->render_into(world().model(), world().data(), config_.camera, image_);
  return image_;
}

}  // namespace neurohex::python
