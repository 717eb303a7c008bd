#include "neurohex/reservoir/reservoir.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "neurohex/core/error.hpp"

namespace neurohex::reservoir {
namespace {

std::span<const double> one(const double& u) {
  return {&u, 1};
}

TEST(Reservoir, SameSeedSameWeightsDifferentSeedsDiffer) {
  const ReservoirParams p;
  const Reservoir a(p, 1, 7), b(p, 1, 7), c(p, 1, 8);
  EXPECT_EQ(a.weights(), b.weights());
  EXPECT_EQ(a.input_weights(), b.input_weights());
  EXPECT_NE(a.weights(), c.weights());
}

TEST(Reservoir, DensityAndInputScaleAsConfigured) {
  ReservoirParams p;
  p.size = 200;
  p.density = 0.2;
  p.input_density = 0.5;
  const Reservoir r(p, 3, 1);
  const double w_share =
      static_cast<double>((r.weights().array() != 0.0).count()) / (200.0 * 200.0);
  EXPECT_NEAR(w_share, 0.2, 0.01);
  const double in_share = static_cast<double>((r.input_weights().array() != 0.0).count()) / 600.0;
  EXPECT_NEAR(in_share, 0.5, 0.05);
  EXPECT_LE(r.input_weights().cwiseAbs().maxCoeff(), p.input_scale);
}

TEST(Reservoir, StepFollowsEquationOne) {
  const ReservoirParams p;
  Reservoir r(p, 1, 3);
  const double u1 = 0.7, u2 = -0.4;
  r.step(one(u1));
  const Eigen::VectorXd x1 = r.state();
  r.step(one(u2));
  Eigen::VectorXd z = r.input_weights().col(0) * u2 + r.weights() * x1;
  z.array() += p.state_bias;
  const Eigen::VectorXd expected = (1.0 - p.leak) * x1 + p.leak * z.array().tanh().matrix();
  EXPECT_LT((r.state() - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Reservoir, LeakConventionsAreComplementaryByName) {
  ReservoirParams paper;
  paper.leak = 0.9;
  ReservoirParams reference = paper;
  reference.leak_convention = LeakConvention::ReferenceCode;
  reference.leak = 0.1;  // the same dynamics, written the other way
  Reservoir a(paper, 1, 5), b(reference, 1, 5);
  ReservoirParams reference_same_number = reference;
  reference_same_number.leak = 0.9;  // the same number, the other meaning
  Reservoir c(reference_same_number, 1, 5);
  for (int t = 0; t < 50; ++t) {
    const double u = std::sin(0.3 * t);
    a.step(one(u));
    b.step(one(u));
    c.step(one(u));
  }
  EXPECT_LT((a.state() - b.state()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((a.state() - c.state()).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Reservoir, RejectsBadShapesAndParams) {
  ReservoirParams p;
  EXPECT_THROW(Reservoir(p, 0, 1), InputError);
  p.size = 0;
  EXPECT_THROW(Reservoir(p, 1, 1), InputError);
  ReservoirParams q;
  EXPECT_THROW(Reservoir(q, Eigen::MatrixXd::Zero(30, 1), Eigen::MatrixXd::Zero(29, 29)),
               InputError);
}

}  // namespace
}  // namespace neurohex::reservoir
