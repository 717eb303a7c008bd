#pragma once
/// @file rls_readout.hpp
/// A linear readout y = W_out·x with M outputs, trained online by recursive least squares with
/// a forgetting factor (model.md §3.3). Two ways to hold the inverse correlation matrix ρ:
/// - shared (the paper protocol: every output is trained every step, so one ρ serves all);
/// - one per output (the gait-gated readout: only the active output is trained, and its own ρ
///   with it; a frozen output keeps its ρ, so it resumes exactly where it stopped, whatever the
///   other gaits did meanwhile). With a shared ρ, a frozen output would resume with a ρ shaped
///   by the other gaits' data (harmless only while forgetting stays active: under an earlier
///   trace-cap guard that stopped forgetting, the resumed output reached RMSE 0.2 instead of
///   0.0003 on a toy task; see docs/derivations.md).
/// Per step, with the ρ of the output(s) being trained:
///
///     e_j = d_j − W_out,j·x                    (a-priori error of output j)
///     k   = ρ·x / (λ_RLS + xᵀ·ρ·x)
///     ρ   ← (ρ − k·xᵀ·ρ) / λ_eff
///     W_out,j ← W_out,j + e_j·kᵀ               (only for the outputs being trained)
///
/// Numerics: ρ is stored as its lower triangle and updated by a symmetric rank-1 downdate, so it
/// is symmetric by construction. Anti-wind-up (exponential forgetting): directions of ρ that x
/// does not excite grow by 1/λ_RLS per step (to +inf after ≈ 7·10⁴ steps). The readout tracks an
/// upper bound of ρ's largest eigenvalue (× 1/λ per update); when it passes 2·ρ_max
/// (ρ_max = max_covariance_ratio/β), ρ is eigen-decomposed and eigenvalues above ρ_max are
/// clipped to ρ_max. So every eigenvalue stays ≤ 2·ρ_max, forgetting stays fully active in the
/// excited directions, and the O(N³) decomposition runs at most every ≈ 69 updates, only while
/// ρ is winding up. Neither predict() nor train*() allocates.
///
/// @code
///   neurohex::reservoir::RlsReadout readout(neurohex::reservoir::RlsParams{}, /*features=*/30,
///                                           /*outputs=*/3);
///   readout.train_one(x, /*output=*/1, /*target=*/d);   // x: Eigen::VectorXd of size 30
///   double y1 = readout.predict(1, x);
/// @endcode
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <span>
#include <vector>

#include "neurohex/reservoir/params.hpp"

namespace neurohex::reservoir {

/// Everything of an RlsReadout that its next steps depend on (plain data, for checkpoints):
/// RlsReadout::checkpoint() takes it, RlsReadout::restore() puts it back. M outputs, N features.
/// The eigenvalue bound ρ_max is recomputed from params on restore; the guard's solver and the
/// work vectors are not state (every step overwrites them).
struct RlsCheckpoint {
  RlsParams params;
  Eigen::MatrixXd weights;                   ///< W_out, M×N
  std::vector<Eigen::MatrixXd> covariances;  ///< every ρ (1 shared, or M), N×N, symmetric
  Eigen::Index next_coordinate = 0;          ///< coordinate of the next regularising update
  std::vector<double> eigenvalue_bounds;     ///< upper bound of each ρ's largest eigenvalue
};

class RlsReadout {
 public:
  /// W_out = 0, ρ = I/β (one shared ρ, or one per output). Throws InputError for invalid
  /// params, features or outputs < 1.
  RlsReadout(const RlsParams& params, int features, int outputs, bool shared_covariance = true);

  int features() const { return static_cast<int>(w_out_.cols()); }
  int outputs() const { return static_cast<int>(w_out_.rows()); }
  const RlsParams& params() const { return params_; }

  /// Output j for features x.
  double predict(int output, const Eigen::Ref<const Eigen::VectorXd>& x) const {
    return w_out_.row(output).dot(x);
  }

  /// One RLS step that trains only output j toward target; the other outputs stay frozen
  /// (and, with per-output covariances, so do their ρ).
  void train_one(const Eigen::Ref<const Eigen::VectorXd>& x, int output, double target);

  /// One RLS step that trains every output j toward targets[j] (targets.size() == outputs()).
  void train_all(const Eigen::Ref<const Eigen::VectorXd>& x, std::span<const double> targets);

  const Eigen::MatrixXd& weights() const { return w_out_; }  ///< W_out, M×N
  /// True when all outputs share one ρ.
  bool shared_covariance() const { return rho_.size() == 1; }
  /// Number of ρ matrices (1 when shared, else outputs()).
  int covariance_count() const { return static_cast<int>(rho_.size()); }
  /// ρ number i as a full symmetric matrix (a copy; for inspection and saving).
  Eigen::MatrixXd covariance(int i = 0) const;
  /// ρ_max, the eigenvalue bound of the anti-wind-up guard.
  double max_eigenvalue() const { return max_eigenvalue_; }

  /// Sets ρ number i to value·I (weights kept): the readout re-learns as fast as a fresh one,
  /// from where it is (hook of the novelty gate, control/novelty_gate.hpp).
  void reset_covariance(int i, double value);

  /// Restores a trained readout (model loading). Shapes and the count of ρ must match.
  void set(const Eigen::MatrixXd& w_out, const std::vector<Eigen::MatrixXd>& covariances);

  /// A copy of the complete state (params, W_out, every ρ, the regularisation coordinate, the
  /// eigenvalue bounds of the anti-wind-up guard).
  RlsCheckpoint checkpoint() const;
  /// Puts a checkpoint back: after restore(c), the same training and prediction calls give bit
  /// for bit what the readout that took `c` gave. Only the lower triangle of each ρ is read.
  /// Throws InputError (and changes nothing) unless check(c).
  void restore(const RlsCheckpoint& c);
  /// Throws InputError naming the mismatch unless `c` fits this readout: valid params, W_out
  /// M×N, as many ρ as this readout has (covariance_count()), each N×N, as many bounds, and a
  /// coordinate in 0..N−1.
  void check(const RlsCheckpoint& c) const;

 private:
  /// ρ_max for params p (max_covariance_ratio/β).
  static double eigenvalue_cap(const RlsParams& p);
  /// Computes the gain k from x and updates ρ number i.
  void update_gain(const Eigen::Ref<const Eigen::VectorXd>& x, std::size_t i);
  /// Clips the eigenvalues of rho to max_eigenvalue_ (no allocation: preallocated solver);
  /// returns the largest eigenvalue afterwards.
  double clip_eigenvalues(Eigen::MatrixXd& rho);
  /// Adds regularising information on coordinate c of ρ number i (one Sherman–Morrison step).
  void add_information(std::size_t i, Eigen::Index c);

  RlsParams params_;
  double max_eigenvalue_ = 0.0;
  Eigen::MatrixXd w_out_;             ///< M×N
  std::vector<Eigen::MatrixXd> rho_;  ///< N×N each; only the lower triangle is meaningful
  Eigen::VectorXd rho_x_;             ///< ρ·x, work vector
  Eigen::VectorXd gain_;              ///< k, work vector
  Eigen::Index next_coordinate_ = 0;  ///< coordinate of the next regularising update
  std::vector<double> bounds_;        ///< upper bound of each ρ's largest eigenvalue
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen_;  ///< preallocated for the guard
  Eigen::MatrixXd work_;                                  ///< guard work matrix
  Eigen::VectorXd clipped_;                               ///< guard work vector
};

}  // namespace neurohex::reservoir
