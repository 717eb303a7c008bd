// Shows that an online step (state update + IP + RLS) allocates nothing, by counting every
// call of the global operator new during the measured steps.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "neurohex/reservoir/esn.hpp"

namespace neurohex::reservoir {
namespace {

long long allocations_in_steps(EsnParams p, int outputs, int steps) {
  Esn esn(p, 1, outputs, 3);
  esn.step(0.1);  // anything lazily initialised happens before counting
  esn.train(0, 0.0);
  return test::allocations_during([&] {
    for (int t = 0; t < steps; ++t) {
      esn.step(t % 60 < 10 ? 0.5 : -1.0);
      const double y = esn.predict(t % outputs);
      esn.train(t % outputs, y > 0 ? -1.0 : 0.5);
    }
  });
}

TEST(NoAllocation, CounterSeesAllocations) {
  std::vector<double>* v = nullptr;
  EXPECT_GE(test::allocations_during([&] { v = new std::vector<double>(10); }), 1);
  delete v;
}

TEST(NoAllocation, OnlineStepAtDefaultSizeAllocatesNothing) {
  EsnParams p;
  p.ip.rule = IpRule::Weibull;
  p.ip.schedule = IpSchedule::Always;
  EXPECT_EQ(allocations_in_steps(p, 3, 1000), 0);
  p.readout.mode = ReadoutMode::PaperSum;
  p.ip.rule = IpRule::Gaussian;
  EXPECT_EQ(allocations_in_steps(p, 3, 1000), 0);
  EXPECT_EQ(allocations_in_steps(EsnParams{}, 1, 1000), 0);
}

TEST(NoAllocation, AntiWindupGuardAllocatesNothing) {
  // A constant input winds ρ up until the eigenvalue guard clips it (≈ 1400 steps).
  Esn esn(EsnParams{}, 1, 1, 5);
  esn.step(0.3);
  esn.train(0, 0.1);
  const auto steps = [&] {
    for (int t = 0; t < 5000; ++t) {
      esn.step(-1.0);
      esn.train(0, -0.9);
    }
  };
  EXPECT_EQ(test::allocations_during(steps), 0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(esn.readout().covariance());
  EXPECT_LE(eig.eigenvalues().maxCoeff(), 2.0 * esn.readout().max_eigenvalue());
  EXPECT_GT(eig.eigenvalues().maxCoeff(), 0.5 * esn.readout().max_eigenvalue());  // it did act
}

}  // namespace
}  // namespace neurohex::reservoir
