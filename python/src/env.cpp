#include "env.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "neurohex/core/error.hpp"
#include "neurohex/cpg/heading_keeper.hpp"

namespace neurohex::python {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
/// Slack of the time-limit comparison: steps·(1/27) accumulates rounding, the limit is exact.
constexpr double kTimeLimitSlackS = 1e-9;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Env::Env(EnvConfig config)
    : config_(std::move(config)),
      world_(config_.world),
      judge_(config_.world.terrain.kind, world_.layout()),
      episode_seed_(config_.seed) {
  config_.camera.validate("Env.camera", world_.model()->nbody);
  gravity_ = std::abs(world_.model()->opt.gravity[2]);
}

const SensorFrame& Env::reset(std::optional<std::uint64_t> seed) {
  if (seed) {
    episode_seed_ = *seed;
  } else if (started_) {
    ++episode_seed_;
  }
  frame_ = world_.reset(episode_seed_);
  if (renderer_) renderer_stale_ = true;
  if (config_.controller) config_.controller->reset();
  judge_ = sim::SuccessJudge(config_.world.terrain.kind, world_.layout());
  metrics_ = EpisodeMetrics{};
  start_pose_ = world_.body_pose();
  last_x_m_ = start_pose_.com_m[0];
  last_action_ = world_.stand_command();
  started_ = true;
  done_ = false;
  return frame_;
}

EnvStep Env::step(const MotorCommand* action) {
  if (!started_) throw std::runtime_error("Env.step: call reset() first");
  if (done_) throw std::runtime_error("Env.step: the episode is over; call reset()");
  if (action == nullptr) {
    if (!config_.controller) {
      throw InputError(
          "Env.step: no action given and the Env has no controller (pass an array of 19 joint "
          "targets, or build Env(controller=\"cpg\") to let the built-in controller act)");
    }
    last_action_ = config_.controller->step(frame_);
  } else {
    for (int i = 0; i < kJointCount; ++i) {
      if (!std::isfinite(action->target_rad[static_cast<std::size_t>(i)])) {
        throw InputError(fmt::format("Env.step: action[{}] ({}) is not finite", i, joint_name(i)));
      }
    }
    last_action_ = *action;
  }
  EnvStep out;
  const auto start = std::chrono::steady_clock::now();
  try {
    frame_ = world_.step(last_action_);
    world_step_s_ += seconds_since(start);
  } catch (const sim::SimulationError& e) {
    world_step_s_ += seconds_since(start);
    metrics_.unstable = true;
    metrics_.failure = e.what();
    done_ = true;
    out.frame = frame_;
    out.terminated = true;
    return out;
  }
  const auto pose = world_.body_pose();
  out.reward = pose.com_m[0] - last_x_m_;
  last_x_m_ = pose.com_m[0];
  observe(pose);
  out.frame = frame_;
  out.terminated = metrics_.flipped || metrics_.success.value_or(false);
  out.truncated =
      !out.terminated && metrics_.time_s >= world_.layout().time_limit_s - kTimeLimitSlackS;
  done_ = out.terminated || out.truncated;
  return out;
}

void Env::observe(const sim::BodyPose& pose) {
  metrics_.time_s = static_cast<double>(world_.steps()) * kControlStepS;
  metrics_.steps = world_.steps();
  judge_.observe(pose, metrics_.time_s);
  metrics_.distance_m = pose.com_m[0] - start_pose_.com_m[0];
  metrics_.lateral_drift_m = pose.com_m[1] - start_pose_.com_m[1];
  metrics_.heading_change_deg = cpg::wrap_angle(pose.yaw_rad - start_pose_.yaw_rad) * kDegPerRad;
  metrics_.max_roll_deg = std::max(metrics_.max_roll_deg, std::abs(pose.roll_rad) * kDegPerRad);
  metrics_.max_pitch_deg = std::max(metrics_.max_pitch_deg, std::abs(pose.pitch_rad) * kDegPerRad);
  metrics_.energy_j = world_.energy_j();
  metrics_.cost_of_transport.reset();
  if (metrics_.distance_m > 0.0) {
    metrics_.cost_of_transport =
        metrics_.energy_j / (world_.mass_kg() * gravity_ * metrics_.distance_m);
  }
  metrics_.flipped = judge_.flipped();
  metrics_.success = judge_.success();
  metrics_.reached_at_s = judge_.reached_at_s();
}

const render::RgbImage& Env::render() {
  if (!started_) throw std::runtime_error("Env.render: call reset() first");
  if (!renderer_) {
    renderer_.emplace(world_.model(), config_.render_width, config_.render_height);
  } else if (renderer_stale_) {
    renderer_->upload_height_fields(world_.model());
  }
  renderer_stale_ = false;
  renderer_->render_into(world_.model(), world_.data(), config_.camera, image_);
  return image_;
}

}  // namespace neurohex::python
