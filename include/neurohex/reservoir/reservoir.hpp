#pragma once
/// @file reservoir.hpp
/// The reservoir of an echo state network: N leaky tanh neurons with sparse random recurrent
/// weights, updated once per step by Eq. 1 of the paper (model.md §3.1):
///
///     z(t+1) = W_in·u(t+1) + W·x(t) + b_o              (net input)
///     y(t+1) = tanh(a ⊙ z(t+1) + b)                     (activation; a, b adapted by IP)
///     x(t+1) = (1 − λ)·x(t) + λ·y(t+1)                  (LeakConvention::PaperEq1)
///     x(t+1) = λ·x(t) + (1 − λ)·y(t+1)                  (LeakConvention::ReferenceCode)
///
/// W is drawn U(−1, 1) with the given density and scaled to its TRUE spectral radius; W_in is
/// drawn U(−input_scale, input_scale) with input_density. All draws come from one explicit seed
/// (same seed → bit-identical weights on every platform). step() allocates nothing.
///
/// @code
///   neurohex::reservoir::ReservoirParams p;           // N = 30, SR 0.95, λ = 0.9 (Eq. 1)
///   neurohex::reservoir::Reservoir r(p, /*inputs=*/1, /*seed=*/7);
///   const double u = 0.5;
///   r.step(std::span<const double>(&u, 1));
///   double x0 = r.state()[0];
/// @endcode
#include <Eigen/Core>

#include <cstdint>
#include <span>

#include "neurohex/reservoir/params.hpp"

namespace neurohex::reservoir {

/// Everything of a Reservoir that its next steps depend on (plain data, for checkpoints):
/// Reservoir::checkpoint() takes it, Reservoir::restore() puts it back. N = params.size neurons,
/// K inputs. The leak weight derived from params is recomputed on restore, not stored.
struct ReservoirCheckpoint {
  ReservoirParams params;
  Eigen::MatrixXd input_weights;  ///< W_in, N×K
  Eigen::MatrixXd weights;        ///< W, N×N (scaled)
  Eigen::VectorXd state;          ///< x(t), N
  Eigen::VectorXd net_input;      ///< z(t) of the last step, N
  Eigen::VectorXd activation;     ///< y(t) of the last step, N
  Eigen::VectorXd gain;           ///< a (IP gain), N
  Eigen::VectorXd bias;           ///< b (IP bias), N
};

class Reservoir {
 public:
  /// Draws W_in and W from `seed` and scales W. Throws InputError for invalid params or
  /// inputs < 1.
  Reservoir(const ReservoirParams& params, int inputs, std::uint64_t seed);

  /// Builds a reservoir from given weights (model loading). Shapes must be N×K and N×N.
  Reservoir(const ReservoirParams& params, Eigen::MatrixXd w_in, Eigen::MatrixXd w);

  /// One update of Eq. 1 with input u (u.size() == inputs()). No heap allocation.
  void step(std::span<const double> u);

  /// Sets x to 0 (weights, gain and bias are kept).
  void reset_state();

  int size() const { return static_cast<int>(w_.rows()); }
  int inputs() const { return static_cast<int>(w_in_.cols()); }
  const ReservoirParams& params() const { return params_; }

  const Eigen::VectorXd& state() const { return x_; }       ///< x(t)
  const Eigen::VectorXd& net_input() const { return z_; }   ///< z(t) of the last step
  const Eigen::VectorXd& activation() const { return y_; }  ///< y(t) of the last step
  const Eigen::VectorXd& gain() const { return a_; }        ///< a (IP gain), initially 1
  const Eigen::VectorXd& bias() const { return b_; }        ///< b (IP bias), initially 0
  Eigen::VectorXd& gain() { return a_; }
  Eigen::VectorXd& bias() { return b_; }
  const Eigen::MatrixXd& input_weights() const { return w_in_; }  ///< W_in, N×K
  const Eigen::MatrixXd& weights() const { return w_; }           ///< W, N×N (scaled)

  /// Restores x (model loading); size must be N.
  void set_state(const Eigen::VectorXd& x);

  /// A copy of the complete state (params, weights, x, z, y, IP gain and bias).
  ReservoirCheckpoint checkpoint() const;
  /// Puts a checkpoint back: after restore(c), the same inputs give bit for bit the outputs
  /// the reservoir that took `c` gave. Throws InputError (and changes nothing) unless check(c).
  void restore(const ReservoirCheckpoint& c);
  /// Throws InputError naming the mismatch unless `c` fits this reservoir: valid params of the
  /// same size N, W_in N×K with this reservoir's K inputs, W N×N, every vector of size N.
  void check(const ReservoirCheckpoint& c) const;

 private:
  void init_state();

  ReservoirParams params_;
  double new_weight_ = 0.0;  ///< weight of y in the leaky update, from leak and its convention
  Eigen::MatrixXd w_in_;
  Eigen::MatrixXd w_;
  Eigen::VectorXd x_, z_, y_, a_, b_;
};

}  // namespace neurohex::reservoir
