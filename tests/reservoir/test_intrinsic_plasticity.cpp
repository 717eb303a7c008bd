#include "neurohex/reservoir/intrinsic_plasticity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace neurohex::reservoir {
namespace {

/// Per-sample KL loss of a tanh neuron y = tanh(a·z + b) against a target density q on y,
/// up to constants: −log(a·(1 − y²)) − log q(y).
double kl_loss(const IpParams& ip, double a, double z, double b) {
  const double y = std::tanh(a * z + b);
  return -std::log(a * (1.0 - y * y)) - std::log(ip_target_density(ip, y));
}

TEST(IntrinsicPlasticity, WeibullRuleIsTheGradientOfTheKlLoss) {
  IpParams ip;
  ip.rule = IpRule::Weibull;
  ip.eta = 1.0;
  for (const double k : {1.0, 1.5, 2.0, 3.0}) {
    ip.weibull_shape = k;
    for (const double z : {-0.8, -0.1, 0.3, 1.2}) {
      const double a = 1.3, b = -0.2, h = 1e-6;
      const double dl_db = (kl_loss(ip, a, z, b + h) - kl_loss(ip, a, z, b - h)) / (2 * h);
      const double y = std::tanh(a * z + b);
      EXPECT_NEAR(ip_bias_step(ip, y), -dl_db, 1e-6) << "k " << k << " z " << z;
      const double dl_da = (kl_loss(ip, a + h, z, b) - kl_loss(ip, a - h, z, b)) / (2 * h);
      EXPECT_NEAR(ip.eta / a + ip_bias_step(ip, y) * z, -dl_da, 1e-6);
    }
  }
}

TEST(IntrinsicPlasticity, GaussianRuleIsTheGradientOfTheKlLoss) {
  IpParams ip;
  ip.rule = IpRule::Gaussian;
  ip.eta = 1.0;
  ip.gaussian_mean = 0.1;
  ip.gaussian_std = 0.3;
  for (const double z : {-0.8, -0.1, 0.3, 1.2}) {
    const double a = 0.9, b = 0.1, h = 1e-6;
    const double dl_db = (kl_loss(ip, a, z, b + h) - kl_loss(ip, a, z, b - h)) / (2 * h);
    EXPECT_NEAR(ip_bias_step(ip, std::tanh(a * z + b)), -dl_db, 1e-6);
  }
}

TEST(IntrinsicPlasticity, WeibullShapeOneIsTrieschsExponentialRule) {
  // y' = (1 + y)/2 = logistic(2(a·z + b)): the tanh neuron's bias step is twice Triesch's
  // step for the logistic neuron with gain 2a and bias 2b, at the target mean μ = λ_W.
  for (const double scale : {0.1, 0.2, 0.5}) {
    for (double y = -0.95; y < 0.96; y += 0.1) {
      const double y01 = 0.5 * (1.0 + y);
      EXPECT_NEAR(weibull_bias_step(0.01, y, 1.0, scale), 2.0 * triesch_bias_step(0.01, y01, scale),
                  1e-15);
    }
  }
}

/// Mean over neurons of the KL divergence between each neuron's output histogram and the
/// target's mass in the same bins.
double mean_kl(const std::vector<std::vector<double>>& outputs, const IpParams& ip) {
  constexpr int kBins = 20;
  constexpr int kSub = 50;
  std::vector<double> q(kBins, 0.0);
  for (int i = 0; i < kBins; ++i) {
    for (int s = 0; s < kSub; ++s) {
      const double y = -1.0 + (i + (s + 0.5) / kSub) * (2.0 / kBins);
      q[i] += ip_target_density(ip, y) * (2.0 / kBins) / kSub;
    }
  }
  double total = 0.0;
  for (const auto& ys : outputs) {
    std::vector<double> p(kBins, 0.0);
    for (const double y : ys) {
      const int bin = std::min(kBins - 1, static_cast<int>((y + 1.0) / 2.0 * kBins));
      p[bin] += 1.0 / static_cast<double>(ys.size());
    }
    for (int i = 0; i < kBins; ++i) {
      if (p[i] > 0.0) total += p[i] * std::log(p[i] / std::max(q[i], 1e-12));
    }
  }
  return total / static_cast<double>(outputs.size());
}

/// Drives a reservoir with seeded uniform input; records the last `record` outputs of each
/// neuron. IP runs when `adapt`.
std::vector<std::vector<double>> drive(const IpParams& ip, bool adapt, int steps, int record,
                                       Reservoir& r) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<std::vector<double>> outputs(r.size());
  for (int t = 0; t < steps; ++t) {
    const double u = uniform(rng);
    r.step(std::span<const double>(&u, 1));
    if (adapt) adapt_intrinsic(ip, r);
    if (t >= steps - record) {
      for (int i = 0; i < r.size(); ++i) outputs[i].push_back(r.activation()[i]);
    }
  }
  return outputs;
}

void expect_kl_halves(const IpParams& ip) {
  ReservoirParams rp;
  rp.input_scale = 1.0;
  constexpr int kSteps = 100000;
  constexpr int kRecord = 10000;
  Reservoir plain(rp, 1, 21), adapted(rp, 1, 21);
  const double before = mean_kl(drive(ip, false, kRecord, kRecord, plain), ip);
  const double after = mean_kl(drive(ip, true, kSteps, kRecord, adapted), ip);
  EXPECT_LE(after, 0.5 * before) << "KL before " << before << " after " << after;
  EXPECT_TRUE(adapted.gain().allFinite());
  EXPECT_TRUE(adapted.bias().allFinite());
  EXPECT_GT(adapted.gain().minCoeff(), 0.0);
  std::cout << "KL divergence to the target: before IP " << before << ", after 1e5 steps " << after
            << "\n";
}

TEST(IntrinsicPlasticity, WeibullRuleHalvesTheKlDivergenceIn1e5Steps) {
  IpParams ip;
  ip.rule = IpRule::Weibull;
  ip.eta = 1e-3;
  expect_kl_halves(ip);
}

TEST(IntrinsicPlasticity, GaussianRuleHalvesTheKlDivergenceIn1e5Steps) {
  IpParams ip;
  ip.rule = IpRule::Gaussian;
  ip.eta = 1e-3;
  expect_kl_halves(ip);
}

TEST(IntrinsicPlasticity, OffChangesNothing) {
  IpParams ip;
  ip.rule = IpRule::Off;
  Reservoir r(ReservoirParams{}, 1, 1);
  drive(ip, true, 100, 1, r);
  EXPECT_TRUE(r.gain().isOnes());
  EXPECT_TRUE(r.bias().isZero());
}

}  // namespace
}  // namespace neurohex::reservoir
