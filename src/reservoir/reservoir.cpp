#include "neurohex/reservoir/reservoir.hpp"

#include <fmt/format.h>

#include <random>

#include "neurohex/core/error.hpp"
#include "neurohex/reservoir/spectral.hpp"
#include "random.hpp"

namespace neurohex::reservoir {

namespace {
constexpr double kUnitScale = 1.0;  ///< W entries ~ U(−1, 1) before scaling (Table I)

/// Separate streams for W_in and W, so changing one density does not change the other matrix.
constexpr std::uint64_t kInputStream = 0x9E3779B97F4A7C15ULL;

double new_state_weight(const ReservoirParams& p) {
  return p.leak_convention == LeakConvention::PaperEq1 ? p.leak : 1.0 - p.leak;
}
}  // namespace

Reservoir::Reservoir(const ReservoirParams& params, int inputs, std::uint64_t seed)
    : params_(params) {
  params_.validate("reservoir");
  if (inputs < 1)
    throw InputError(fmt::format("reservoir: inputs = {} must be at least 1", inputs));
  std::mt19937_64 rng_w(seed);
  std::mt19937_64 rng_in(seed ^ kInputStream);
  w_ = detail::sparse_uniform(rng_w, params_.size, params_.size, params_.density, kUnitScale);
  scale_to_spectral_radius(w_, params_.spectral_radius);
  w_in_ = detail::sparse_uniform(rng_in, params_.size, inputs, params_.input_density,
                                 params_.input_scale);
  init_state();
}

Reservoir::Reservoir(const ReservoirParams& params, Eigen::MatrixXd w_in, Eigen::MatrixXd w)
    : params_(params), w_in_(std::move(w_in)), w_(std::move(w)) {
  params_.validate("reservoir");
  if (w_.rows() != params_.size || w_.cols() != params_.size || w_in_.rows() != params_.size ||
      w_in_.cols() < 1) {
    throw InputError(fmt::format("reservoir: weight shapes W {}x{}, W_in {}x{} do not fit size {}",
                                 w_.rows(), w_.cols(), w_in_.rows(), w_in_.cols(), params_.size));
  }
  init_state();
}

void Reservoir::init_state() {
  new_weight_ = new_state_weight(params_);
  const Eigen::Index n = params_.size;
  x_ = Eigen::VectorXd::Zero(n);
  z_ = Eigen::VectorXd::Zero(n);
  y_ = Eigen::VectorXd::Zero(n);
  a_ = Eigen::VectorXd::Ones(n);
  b_ = Eigen::VectorXd::Zero(n);
}

void Reservoir::step(std::span<const double> u) {
  const Eigen::Map<const Eigen::VectorXd> input(u.data(), static_cast<Eigen::Index>(u.size()));
  z_.noalias() = w_ * x_;
  z_.noalias() += w_in_ * input;
  z_.array() += params_.state_bias;
  y_.array() = (a_.array() * z_.array() + b_.array()).tanh();
  x_ = (1.0 - new_weight_) * x_ + new_weight_ * y_;
}

void Reservoir::reset_state() {
  x_.setZero();
  z_.setZero();
  y_.setZero();
}

void Reservoir::set_state(const Eigen::VectorXd& x) {
  if (x.size() != x_.size()) {
    throw InputError(
        fmt::format("reservoir: state has {} values, expected {}", x.size(), x_.size()));
  }
  x_ = x;
}

}  // namespace neurohex::reservoir
