#include "neurohex/reservoir/esn.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "neurohex/core/error.hpp"
#include "neurohex/reservoir/intrinsic_plasticity.hpp"

namespace neurohex::reservoir {

namespace {
constexpr Eigen::Index kFilterTaps = 3;  ///< samples of the median3 input filter

double median_of_three(double a, double b, double c) {
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

EsnParams validated(const EsnParams& params) {
  params.validate("esn");
  return params;
}
}  // namespace

Esn::Esn(const EsnParams& params, int inputs, int outputs, std::uint64_t seed)
    : params_(validated(params)),
      reservoir_(params_.reservoir, inputs, seed),
      readout_(params_.rls, params_.reservoir.size, outputs,
               /*shared_covariance=*/params_.readout.mode == ReadoutMode::PaperSum),
      seed_(seed) {
  init_work();
}

Esn::Esn(const EsnParams& params, Reservoir reservoir, RlsReadout readout, std::uint64_t seed)
    : params_(validated(params)),
      reservoir_(std::move(reservoir)),
      readout_(std::move(readout)),
      seed_(seed) {
  if (readout_.features() != reservoir_.size()) {
    throw InputError("esn: readout features do not match the reservoir size");
  }
  init_work();
}

void Esn::init_work() {
  history_ = Eigen::MatrixXd::Zero(reservoir_.inputs(), kFilterTaps);
  filtered_ = Eigen::VectorXd::Zero(reservoir_.inputs());
  targets_ = Eigen::VectorXd::Zero(readout_.outputs());
}

std::span<const double> Esn::filter_input(std::span<const double> u) {
  if (params_.reservoir.input_filter == InputFilter::None) return u;
  const Eigen::Index slot = filtered_samples_ % kFilterTaps;
  for (Eigen::Index i = 0; i < filtered_.size(); ++i) {
    history_(i, slot) = u[i];
    // Until three samples exist, the missing ones repeat the newest (no start-up transient).
    if (filtered_samples_ == 0) history_.row(i).setConstant(u[i]);
    filtered_[i] = median_of_three(history_(i, 0), history_(i, 1), history_(i, 2));
  }
  ++filtered_samples_;
  return {filtered_.data(), static_cast<std::size_t>(filtered_.size())};
}

bool Esn::ip_active() const {
  if (!learning_ || params_.ip.rule == IpRule::Off) return false;
  return params_.ip.schedule == IpSchedule::Always || learning_steps_ < params_.ip.warmup_steps;
}

void Esn::step(std::span<const double> u) {
  if (static_cast<int>(u.size()) != inputs()) {
    throw InputError(fmt::format("esn: step got {} inputs, expected {}", u.size(), inputs()));
  }
  reservoir_.step(filter_input(u));
  if (ip_active()) adapt_intrinsic(params_.ip, reservoir_);
  if (learning_) ++learning_steps_;
}

void Esn::check_output(int active) const {
  if (active < 0 || active >= outputs()) {
    throw InputError(
        fmt::format("esn: output {} does not exist; valid: 0..{}", active, outputs() - 1));
  }
}

double Esn::predict(int active) const {
  check_output(active);
  if (params_.readout.mode == ReadoutMode::Gated) return output(active);
  double sum = 0.0;
  for (int j = 0; j < outputs(); ++j) sum += output(j);
  return sum;
}

bool Esn::readout_waits() const {
  return params_.ip.rule != IpRule::Off && params_.ip.schedule == IpSchedule::WarmupFirst &&
         learning_steps_ <= params_.ip.warmup_steps;
}

void Esn::train(int active, double target) {
  check_output(active);
  if (!learning_ || readout_waits()) return;
  if (params_.readout.mode == ReadoutMode::Gated) {
    readout_.train_one(reservoir_.state(), active, target);
    return;
  }
  targets_.setZero();
  targets_[active] = target;
  readout_.train_all(reservoir_.state(), std::span<const double>(targets_.data(), targets_.size()));
}

void Esn::reset_state() {
  reservoir_.reset_state();
  history_.setZero();
  filtered_samples_ = 0;
}

}  // namespace neurohex::reservoir
