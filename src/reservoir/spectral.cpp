#include "neurohex/reservoir/spectral.hpp"

#include <Eigen/Eigenvalues>

#include "neurohex/core/error.hpp"

namespace neurohex::reservoir {

double spectral_radius(const Eigen::MatrixXd& w) {
  if (w.size() == 0) return 0.0;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(w, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) {
    throw NumericalError("spectral_radius: the eigen-solver did not converge");
  }
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

double scale_to_spectral_radius(Eigen::MatrixXd& w, double target) {
  const double radius = spectral_radius(w);
  if (radius > 0.0) w *= target / radius;
  return radius;
}

}  // namespace neurohex::reservoir
