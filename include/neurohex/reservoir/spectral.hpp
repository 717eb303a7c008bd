#pragma once
/// @file spectral.hpp
/// The spectral radius of a square, generally non-symmetric matrix: the largest modulus of its
/// (complex) eigenvalues. The [ref] code used a symmetric eigen-solver, which on a random
/// non-symmetric W returns the eigenvalues of a different matrix (it got ≈ 0.56 instead of 0.95).
#include <Eigen/Core>

namespace neurohex::reservoir {

/// max |λ_i(W)| over the complex eigenvalues of W (real Schur form, Eigen::EigenSolver).
/// Throws NumericalError when the eigen-solver does not converge.
double spectral_radius(const Eigen::MatrixXd& w);

/// Scales W in place so that spectral_radius(W) == target. Returns the radius before scaling.
/// A W whose radius is 0 (e.g. a nilpotent or all-zero draw) is left unchanged.
double scale_to_spectral_radius(Eigen::MatrixXd& w, double target);

}  // namespace neurohex::reservoir
