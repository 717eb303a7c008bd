#include "neurohex/reservoir/rls_readout.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "neurohex/core/error.hpp"

namespace neurohex::reservoir {

namespace {
/// Below this xᵀ·ρ·x a sample carries no usable direction (x ≈ 0); directional forgetting
/// then leaves ρ as it is.
constexpr double kMinExcitation = 1e-300;
/// The guard decomposes ρ when its largest eigenvalue may have grown past kGuardSlack·ρ_max,
/// i.e. every ln(2)/ln(1/λ) ≈ 69 updates at λ = 0.99 while ρ winds up, never otherwise.
constexpr double kGuardSlack = 2.0;
}  // namespace

RlsReadout::RlsReadout(const RlsParams& params, int features, int outputs, bool shared_covariance)
    : params_(params) {
  params_.validate("rls");
  if (features < 1 || outputs < 1) {
    throw InputError(
        fmt::format("rls: features = {} and outputs = {} must be at least 1", features, outputs));
  }
  const double initial = 1.0 / params_.beta;
  max_eigenvalue_ = eigenvalue_cap(params_);
  // Sizes the guard's solver once (so the guard never allocates). Not through Eigen's
  // size constructor: it leaves the solver's info field uninitialised.
  eigen_.compute(Eigen::MatrixXd::Identity(features, features), Eigen::ComputeEigenvectors);
  work_ = Eigen::MatrixXd::Zero(features, features);
  clipped_ = Eigen::VectorXd::Zero(features);
  w_out_ = Eigen::MatrixXd::Zero(outputs, features);
  rho_.assign(shared_covariance ? 1 : static_cast<std::size_t>(outputs),
              initial * Eigen::MatrixXd::Identity(features, features));
  bounds_.assign(rho_.size(), initial);
  rho_x_ = Eigen::VectorXd::Zero(features);
  gain_ = Eigen::VectorXd::Zero(features);
}

double RlsReadout::eigenvalue_cap(const RlsParams& p) {
  return p.max_covariance_ratio * (1.0 / p.beta);
}

void RlsReadout::update_gain(const Eigen::Ref<const Eigen::VectorXd>& x, std::size_t i) {
  Eigen::MatrixXd& rho = rho_[i];
  const double lambda = params_.forgetting;
  rho_x_.noalias() = rho.selfadjointView<Eigen::Lower>() * x;
  const double r = x.dot(rho_x_);
  gain_ = rho_x_ / (lambda + r);
  if (params_.forgetting_mode == ForgettingMode::Directional) {
    // Forget only along the direction x excites: ρ⁻¹ ← ρ⁻¹ + c·x·xᵀ, c = 1 − (1 − λ)/r.
    if (r > kMinExcitation) {
      rho.selfadjointView<Eigen::Lower>().rankUpdate(rho_x_,
                                                     -(r - (1.0 - lambda)) / (r * (lambda + r)));
    }
  } else {
    const double keep = 1.0 / lambda;
    rho.triangularView<Eigen::Lower>() *= keep;
    rho.selfadjointView<Eigen::Lower>().rankUpdate(rho_x_, -keep / (lambda + r));
    // Each update multiplies the largest eigenvalue by at most 1/λ (the downdate only shrinks).
    bounds_[i] *= keep;
    if (bounds_[i] > kGuardSlack * max_eigenvalue_) bounds_[i] = clip_eigenvalues(rho);
  }
  if (params_.regularization > 0.0) add_information(i, next_coordinate_);
  next_coordinate_ = (next_coordinate_ + 1) % rho.rows();
}

double RlsReadout::clip_eigenvalues(Eigen::MatrixXd& rho) {
  eigen_.compute(rho, Eigen::ComputeEigenvectors);  // reads the lower triangle only
  if (eigen_.info() != Eigen::Success) {
    throw NumericalError("rls: eigen-decomposition of the covariance failed");
  }
  const double largest = eigen_.eigenvalues().maxCoeff();
  if (largest <= max_eigenvalue_) return largest;
  clipped_ = eigen_.eigenvalues().cwiseMin(max_eigenvalue_);
  work_.noalias() = eigen_.eigenvectors() * clipped_.asDiagonal();
  rho.noalias() = work_ * eigen_.eigenvectors().transpose();
  return max_eigenvalue_;
}

void RlsReadout::add_information(std::size_t i, Eigen::Index c) {
  // ρ ← (ρ⁻¹ + r·e_c·e_cᵀ)⁻¹ by Sherman–Morrison; over N steps every coordinate gets r once.
  Eigen::MatrixXd& rho = rho_[i];
  const Eigen::Index n = rho.rows();
  const double r =
      params_.regularization * params_.beta * (1.0 - params_.forgetting) * static_cast<double>(n);
  if (r <= 0.0) return;
  for (Eigen::Index j = 0; j < n; ++j) rho_x_[j] = j >= c ? rho(j, c) : rho(c, j);
  rho.selfadjointView<Eigen::Lower>().rankUpdate(rho_x_, -r / (1.0 + r * rho(c, c)));
}

void RlsReadout::train_one(const Eigen::Ref<const Eigen::VectorXd>& x, int output, double target) {
  const double error = target - predict(output, x);
  update_gain(x, shared_covariance() ? 0 : static_cast<std::size_t>(output));
  w_out_.row(output).noalias() += error * gain_.transpose();
}

void RlsReadout::train_all(const Eigen::Ref<const Eigen::VectorXd>& x,
                           std::span<const double> targets) {
  if (!shared_covariance()) {
    for (int j = 0; j < outputs(); ++j) train_one(x, j, targets[j]);
    return;
  }
  update_gain(x, 0);
  for (Eigen::Index j = 0; j < w_out_.rows(); ++j) {
    // The a-priori error uses W_out before this step's correction (rows are independent).
    const double error = targets[j] - w_out_.row(j).dot(x);
    w_out_.row(j).noalias() += error * gain_.transpose();
  }
}

Eigen::MatrixXd RlsReadout::covariance(int i) const {
  Eigen::MatrixXd full = rho_.at(static_cast<std::size_t>(i)).selfadjointView<Eigen::Lower>();
  return full;
}

void RlsReadout::reset_covariance(int i, double value) {
  const auto k = static_cast<std::size_t>(i);
  rho_.at(k).setIdentity();
  rho_[k] *= value;
  bounds_[k] = value;
}

void RlsReadout::set(const Eigen::MatrixXd& w_out,
                     const std::vector<Eigen::MatrixXd>& covariances) {
  if (w_out.rows() != w_out_.rows() || w_out.cols() != w_out_.cols() ||
      covariances.size() != rho_.size()) {
    throw InputError("rls: readout shape or covariance count does not fit the model");
  }
  for (const auto& c : covariances) {
    if (c.rows() != w_out_.cols() || c.cols() != w_out_.cols()) {
      throw InputError("rls: covariance shape does not fit the model");
    }
  }
  w_out_ = w_out;
  rho_ = covariances;
  // The trace bounds the largest eigenvalue of a positive semi-definite matrix.
  bounds_.assign(rho_.size(), 0.0);
  for (std::size_t i = 0; i < rho_.size(); ++i) bounds_[i] = rho_[i].diagonal().sum();
}

}  // namespace neurohex::reservoir
