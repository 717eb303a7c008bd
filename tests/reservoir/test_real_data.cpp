// Real AMOS-II recordings (shared/data/amos2-tetrapod-ctr-footcontact): issue 2, section 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include "neurohex/core/series_io.hpp"
#include "neurohex/reservoir/evaluate.hpp"

namespace neurohex::reservoir {
namespace {

std::filesystem::path data_dir() {
  const char* env = std::getenv("NEUROHEX_DATA_DIR");
  const std::filesystem::path root = env != nullptr ? env : NEUROHEX_DEFAULT_DATA_DIR;
  return root / "amos2-tetrapod-ctr-footcontact";
}

struct Scores {
  double median, p90, worst;
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// 20 seeds from first_seed with the default parameters; 80 % train, 20 % held out.
Scores evaluate(const std::string& input, const std::string& target, std::uint64_t first_seed,
                const EsnParams& params = EsnParams{}) {
  const auto in = read_series(data_dir() / input);
  const auto tg = read_series(data_dir() / target);
  std::vector<double> scores;
  for (std::uint64_t s = first_seed; s < first_seed + 20; ++s) {
    scores.push_back(evaluate_split(params, s, in, tg, 0.8).nrmse);
  }
  const Scores r{quantile(scores, 0.5), quantile(scores, 0.9),
                 *std::max_element(scores.begin(), scores.end())};
  std::cout << input << " -> " << target << ", seeds " << first_seed << ".." << first_seed + 19
            << ": median " << r.median << ", p90 " << r.p90 << ", worst " << r.worst << "\n";
  return r;
}

class RealData : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(data_dir())) {
      GTEST_SKIP() << "SKIPPED: no real data at " << data_dir().string()
                   << " (set NEUROHEX_DATA_DIR)";
    }
  }
};

TEST_F(RealData, Clean4000MeetsTheIssueTargetsFromTwoSeedRanges) {
  for (const std::uint64_t first : {1ULL, 1000ULL}) {
    const auto r = evaluate("InputData_4000.txt", "TargetData_4000.txt", first);
    EXPECT_LE(r.median, 0.11);
    EXPECT_LE(r.p90, 0.15);
    EXPECT_LE(r.worst, 0.20);
  }
}

TEST_F(RealData, Clean4900WorstSeedWithinTarget) {
  EXPECT_LE(evaluate("InputData_4900.txt", "TargetData_4900.txt", 1).worst, 0.06);
}

TEST_F(RealData, NoisyInputsMediansWithinTargets) {
  EXPECT_LE(evaluate("InputData_4000_noise.txt", "TargetData_4000.txt", 1).median, 0.25);
  EXPECT_LE(evaluate("InputData_4900_noise.txt", "TargetData_4900.txt", 1).median, 0.35);
}

TEST_F(RealData, BothLeakConventionsAndPaperSumReadoutRun) {
  // Not a target, a record: the numbers of docs/reservoir.md come from this and the CLI.
  EsnParams reference;
  reference.reservoir.leak_convention = LeakConvention::ReferenceCode;
  const auto r = evaluate("InputData_4000.txt", "TargetData_4000.txt", 1, reference);
  EXPECT_LT(r.worst, 1.0);
  EsnParams paper_sum;
  paper_sum.readout.mode = ReadoutMode::PaperSum;
  const auto single_output = evaluate("InputData_4000.txt", "TargetData_4000.txt", 1, paper_sum);
  const auto gated = evaluate("InputData_4000.txt", "TargetData_4000.txt", 1);
  // With one output the two protocols are the same computation.
  EXPECT_DOUBLE_EQ(single_output.median, gated.median);
}

/// Median held-out NRMSE over seeds 1..5 at one spectral radius.
double median_at_radius(EsnParams params, double radius) {
  const auto in = read_series(data_dir() / "InputData_4000.txt");
  const auto tg = read_series(data_dir() / "TargetData_4000.txt");
  params.reservoir.spectral_radius = radius;
  std::vector<double> scores;
  for (std::uint64_t s = 1; s <= 5; ++s)
    scores.push_back(evaluate_split(params, s, in, tg, 0.8).nrmse);
  return quantile(scores, 0.5);
}

/// The IP setting of docs/reservoir.md under which the error no longer depends on the spectral
/// radius: a narrow Gaussian target (σ = 0.05), IP alone for the first 1600 training steps.
EsnParams homeostatic_ip() {
  EsnParams p;
  p.ip.rule = IpRule::Gaussian;
  p.ip.gaussian_std = 0.05;
  p.ip.eta = 2e-3;
  p.ip.schedule = IpSchedule::WarmupFirst;
  p.ip.warmup_steps = 1600;
  return p;
}

TEST_F(RealData, NarrowGaussianIpMakesTheErrorIndependentOfTheSpectralRadius) {
  std::vector<double> with_ip;
  for (const double r : {0.95, 1.2, 1.5}) with_ip.push_back(median_at_radius(homeostatic_ip(), r));
  const auto [lo, hi] = std::minmax_element(with_ip.begin(), with_ip.end());
  std::cout << "narrow Gaussian IP, SR 0.95/1.2/1.5: " << with_ip[0] << " " << with_ip[1] << " "
            << with_ip[2] << "\n";
  EXPECT_LE(*hi - *lo, 0.03);  // flat (the paper's Fig. 3a)
  EXPECT_LE(*hi, 0.13);        // and as good as IP off at the paper's 0.95 (≈ 0.11)
  // Without IP the same radii are far apart: the test could fail.
  EXPECT_GT(median_at_radius(EsnParams{}, 1.5), 0.5);
}

TEST_F(RealData, WideWeibullIpConvergesToAChaoticNetwork) {
  // The Weibull target k = 2, λ_W = 0.3 asks for an output spread the weak input cannot drive;
  // adapted to convergence, IP raises the gains past the edge of chaos at every radius.
  EsnParams p;
  p.ip.rule = IpRule::Weibull;
  p.ip.eta = 2e-3;
  p.ip.schedule = IpSchedule::WarmupFirst;
  p.ip.warmup_steps = 1600;
  EXPECT_GT(median_at_radius(p, 0.95), 1.5 * median_at_radius(homeostatic_ip(), 0.95));
}

}  // namespace
}  // namespace neurohex::reservoir
