// Numerical soak: 10⁶ control steps of the full controller with learning on, fed
// recorded foot signals ($NEUROHEX_DATA_DIR), synthetic ones, long constant stretches and
// non-finite bursts, with a gait change every 10⁵ steps. Every command stays finite and inside
// docs/model.md joint limits, every prediction stays bounded, and each RLS ρ stays symmetric
// positive definite.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include "../support/spec_limits.hpp"
#include "neurohex/control/controller.hpp"
#include "neurohex/core/series_io.hpp"

namespace neurohex::control {
namespace {

constexpr long kSteps = 1'000'000;
constexpr long kSegment = 50'000;  // one kind of input per segment
constexpr long kGaitSteps = 100'000;
constexpr long kCheckEvery = 10'000;  // ρ check (an eigen-decomposition per leg)
/// |ŷ| bound: the target lives in [−1, 1]; a readout that drifts to 10× that has diverged.
constexpr double kMaxPrediction = 10.0;
/// Asymmetry of ρ tolerated, relative to its largest entry.
constexpr double kSymmetryTolerance = 1e-9;

std::vector<double> recorded_contact() {
  const char* env = std::getenv("NEUROHEX_DATA_DIR");
  const std::filesystem::path root = env != nullptr ? env : NEUROHEX_DEFAULT_DATA_DIR;
  // The recordings hold the preprocessed foot signal d ∈ [−1, 0.7] (−1 = loaded); turn it back
  // into a contact reading f ∈ [0, 1] the way the robot's touch sensor reports it.
  constexpr double kAirLevel = 0.7;
  std::vector<double> f;
  for (const char* name : {"TargetData_4000.txt", "TargetData_4900.txt"}) {
    for (double d : read_series(root / "amos2-tetrapod-ctr-footcontact" / name)) {
      f.push_back(std::clamp((kAirLevel - d) / (kAirLevel + 1.0), 0.0, 1.0));
    }
  }
  return f;
}

/// The foot reading of leg i at step t in segment kind `kind`.
class Feed {
 public:
  Feed() : recorded_(recorded_contact()), rng_(2024) {}
  double foot(int kind, long t, int leg, bool stance) {
    switch (kind) {
      case 0:  // the recordings, each leg at its own phase
        return recorded_[static_cast<std::size_t>(t + 613L * leg) % recorded_.size()];
      case 1:  // a perfect robot: loaded in stance
        return stance ? 1.0 : 0.0;
      case 2:  // long constant stretch: nothing under any foot
        return 0.0;
      case 3:  // long constant stretch: every foot loaded all the time
        return 1.0;
      case 4:  // white noise
        return uniform_(rng_);
      case 5:  // the perfect robot with non-finite bursts
        return (t % 97 < 5) ? std::numeric_limits<double>::quiet_NaN() : (stance ? 1.0 : 0.0);
      default:  // the perfect robot with the opposite phase (every prediction wrong)
        return stance ? 0.0 : 1.0;
    }
  }

 private:
  std::vector<double> recorded_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};
constexpr int kKinds = 7;

::testing::AssertionResult rho_is_spd(const LegForwardModel& m) {
  const auto& readout = m.network().readout();
  for (int i = 0; i < readout.covariance_count(); ++i) {
    const Eigen::MatrixXd rho = readout.covariance(i);
    if (!rho.allFinite()) return ::testing::AssertionFailure() << "ρ not finite";
    const double scale = rho.cwiseAbs().maxCoeff();
    if ((rho - rho.transpose()).cwiseAbs().maxCoeff() > kSymmetryTolerance * scale) {
      return ::testing::AssertionFailure() << "ρ not symmetric";
    }
    const double min_eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(rho).eigenvalues()(0);
    if (!(min_eig > 0.0)) return ::testing::AssertionFailure() << "ρ min eigenvalue " << min_eig;
  }
  return ::testing::AssertionSuccess();
}

/// Input kind of a segment: the learning kinds in turn, the non-finite bursts last (they latch
/// a foot fault, and a faulty leg stops learning).
int segment_kind(long segment) {
  constexpr std::array<int, 6> kLearningKinds = {0, 1, 2, 3, 4, 6};
  constexpr int kNonFiniteKind = 5;
  if (segment == kSteps / kSegment - 1) return kNonFiniteKind;
  return kLearningKinds[static_cast<std::size_t>(segment) % kLearningKinds.size()];
}

TEST(Soak, MillionLearningStepsStayFiniteBoundedAndPositiveDefinite) {
  Feed feed;
  ControllerParams params;
  // The 50 000-step constant stretches must soak the learning, not latch a stuck-foot fault
  // (test_fault_monitor.cpp covers that): the stuck window is set longer than a segment.
  params.faults.stuck_steps = 2 * kSegment;
  Controller c(params, kTrainedGaits[0], 5);
  SensorFrame frame;
  double max_prediction = 0.0;
  long bad_commands = 0;
  for (long t = 0; t < kSteps; ++t) {
    if (t % kGaitSteps == 0) {
      c.set_gait(kTrainedGaits[static_cast<std::size_t>(t / kGaitSteps) % kTrainedGaits.size()]);
    }
    const int kind = segment_kind(t / kSegment);
    const auto& stance = c.cpg_output().stance;
    for (std::size_t i = 0; i < kLegCount; ++i) {
      frame.foot_contact[i] = feed.foot(kind, t, static_cast<int>(i), stance[i]);
    }
    const MotorCommand cmd = c.step(frame);
    frame.joint_angle_rad = cmd.target_rad;
    if (!testing::within_spec_limits(cmd)) ++bad_commands;
    for (const auto& leg : c.telemetry().legs) {
      const double p = std::abs(leg.fm.prediction);
      max_prediction =
          std::isfinite(p) ? std::max(max_prediction, p) : std::numeric_limits<double>::infinity();
    }
    if ((t + 1) % kCheckEvery != 0) continue;
    for (std::size_t i = 0; i < kLegCount; ++i) {
      ASSERT_TRUE(rho_is_spd(c.models()[i]))
          << "leg " << i << " at step " << t + 1 << " (input kind " << kind << ")";
    }
    ASSERT_LE(max_prediction, kMaxPrediction) << "at step " << t + 1 << " (kind " << kind << ")";
  }
  EXPECT_EQ(bad_commands, 0);
  EXPECT_TRUE(c.faults().any()) << "the non-finite bursts were flagged";
  std::cout << "soak: " << kSteps << " steps, max |prediction| " << max_prediction << "\n";
}

}  // namespace
}  // namespace neurohex::control
