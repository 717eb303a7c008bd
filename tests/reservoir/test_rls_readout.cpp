#include "neurohex/reservoir/rls_readout.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

namespace neurohex::reservoir {
namespace {

Eigen::VectorXd random_vector(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = normal(rng);
  return v;
}

TEST(RlsReadout, RecoversAKnownLinearReadout) {
  constexpr int kN = 10;
  std::mt19937_64 rng(3);
  const Eigen::VectorXd truth = random_vector(rng, kN);
  RlsReadout rls(RlsParams{}, kN, 1);
  for (int t = 0; t < 500; ++t) {
    const Eigen::VectorXd x = random_vector(rng, kN);
    rls.train_one(x, 0, truth.dot(x));
  }
  EXPECT_LT((rls.weights().row(0).transpose() - truth).norm(), 1e-6 * truth.norm());
}

TEST(RlsReadout, TrainsOnlyTheChosenOutputOrAll) {
  constexpr int kN = 5;
  std::mt19937_64 rng(4);
  RlsReadout rls(RlsParams{}, kN, 3);
  const Eigen::VectorXd truth = random_vector(rng, kN);
  for (int t = 0; t < 200; ++t) {
    const Eigen::VectorXd x = random_vector(rng, kN);
    rls.train_one(x, 1, truth.dot(x));
  }
  EXPECT_TRUE(rls.weights().row(0).isZero());
  EXPECT_TRUE(rls.weights().row(2).isZero());
  EXPECT_LT((rls.weights().row(1).transpose() - truth).norm(), 1e-6);
  // Rows 0 and 2 start from 0 with the information gathered so far as a prior toward 0;
  // forgetting (0.99^3000 ≈ 1e-13) removes it.
  for (int t = 0; t < 3000; ++t) {
    const Eigen::VectorXd x = random_vector(rng, kN);
    const double targets[3] = {-truth.dot(x), 0.0, 2.0 * truth.dot(x)};
    rls.train_all(x, targets);
  }
  EXPECT_LT((rls.weights().row(0).transpose() + truth).norm(), 1e-6);
  EXPECT_LT(rls.weights().row(1).norm(), 1e-6);
  EXPECT_LT((rls.weights().row(2).transpose() - 2.0 * truth).norm(), 1e-6);
}

TEST(RlsReadout, CovarianceStaysBoundedAndPositiveDefiniteWithoutExcitation) {
  constexpr int kN = 30;
  std::mt19937_64 rng(5);
  const Eigen::VectorXd truth = random_vector(rng, kN);
  RlsReadout rls(RlsParams{}, kN, 1);
  for (int t = 0; t < 2000; ++t) {
    const Eigen::VectorXd x = random_vector(rng, kN);
    rls.train_one(x, 0, truth.dot(x));
  }
  // 10^6 steps of one constant input: the classic covariance wind-up (1/0.99^1e6 = inf).
  const Eigen::VectorXd still = random_vector(rng, kN);
  for (int t = 0; t < 1000000; ++t) rls.train_one(still, 0, truth.dot(still));
  const Eigen::MatrixXd rho = rls.covariance();
  ASSERT_TRUE(rho.allFinite());
  EXPECT_EQ(rho, rho.transpose());
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(rho).info(), Eigen::Success);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(rho);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  EXPECT_LE(eig.eigenvalues().maxCoeff(), 2.0 * rls.max_eigenvalue());  // the guard's bound
  // The readout still works: it predicts unseen inputs, and it keeps learning a new readout.
  double worst = 0.0;
  for (int t = 0; t < 100; ++t) {
    const Eigen::VectorXd x = random_vector(rng, kN);
    worst = std::max(worst, std::abs(rls.predict(0, x) - truth.dot(x)));
  }
  EXPECT_LT(worst, 1e-6);
  const Eigen::VectorXd changed = random_vector(rng, kN);
  for (int t = 0; t < 3000; ++t) {
    const Eigen::VectorXd x = random_vector(rng, kN);
    rls.train_one(x, 0, changed.dot(x));
  }
  EXPECT_LT((rls.weights().row(0).transpose() - changed).norm(), 1e-6 * changed.norm());
}

}  // namespace
}  // namespace neurohex::reservoir
