#include "neurohex/reservoir/spectral.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "neurohex/reservoir/reservoir.hpp"

namespace neurohex::reservoir {
namespace {

double complex_solver_radius(const Eigen::MatrixXd& w) {
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(w.cast<std::complex<double>>(), false);
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

TEST(Spectral, ScaledReservoirHasTheTrueSpectralRadius) {
  for (const int n : {5, 30, 100}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      ReservoirParams p;
      p.size = n;
      const Reservoir r(p, 1, seed);
      if (r.weights().isZero()) continue;
      EXPECT_NEAR(complex_solver_radius(r.weights()), 0.95, 1e-9) << "N " << n << " seed " << seed;
    }
  }
}

TEST(Spectral, AgreesWithComplexSolverAndDiffersFromSymmetricReading) {
  ReservoirParams p;
  p.spectral_radius = 1.0;
  const Reservoir r(p, 1, 42);
  const Eigen::MatrixXd& w = r.weights();
  EXPECT_NEAR(spectral_radius(w), complex_solver_radius(w), 1e-10);
  // The [ref] defect: a symmetric solver reads only the lower triangle of W.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> sym(w);
  const double symmetric_reading = sym.eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_GT(std::abs(symmetric_reading - 1.0), 0.05);
}

TEST(Spectral, RotationHasComplexEigenvaluesOfModulusOne) {
  Eigen::MatrixXd rot(2, 2);
  rot << 0.0, -2.0, 2.0, 0.0;  // eigenvalues ±2i
  EXPECT_NEAR(spectral_radius(rot), 2.0, 1e-12);
  EXPECT_NEAR(scale_to_spectral_radius(rot, 0.5), 2.0, 1e-12);
  EXPECT_NEAR(spectral_radius(rot), 0.5, 1e-12);
}

}  // namespace
}  // namespace neurohex::reservoir
