#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "../support/spec_limits.hpp"
#include "neurohex/cpg/cpg.hpp"

namespace neurohex::cpg {
namespace {

using testing::kDeg;
using testing::spec_limit;
constexpr long long kSteps = 100000;  // 10^5 steps per preset

void expect_within_limits(const CpgOutput& out, long long t) {
  for (int j = 0; j < kJointCount; ++j) {
    const auto [lo, hi] = spec_limit(j);
    const double v = out.command.target_rad[static_cast<std::size_t>(j)];
    ASSERT_TRUE(v >= lo - 1e-12 && v <= hi + 1e-12)
        << joint_name(j) << " = " << v / kDeg << "° at step " << t;
  }
  for (const double e : out.efference_copy) {
    ASSERT_TRUE(e >= -1.0 && e <= 1.0) << e;
  }
}

class Limits : public ::testing::TestWithParam<Gait> {};

TEST_P(Limits, PureCpgStaysInsideTheJointLimits) {
  const double mi = gait_mi(GetParam());
  Cpg cpg(CpgParams{}, mi);
  CpgInput in;
  in.mi = mi;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> yaw(0.0, 0.3);
  for (long long t = 0; t < kSteps; ++t) {
    in.yaw_rad = yaw(rng);  // the heading keeper steers at full range now and then
    expect_within_limits(cpg.step(in), t);
    if (HasFatalFailure()) return;
  }
}

// Reflex offsets at their extremes (model.md §4: searching up to 500·5·0.5°; §5.1 gap shifts),
// random flags and BJ commands, with the high stance posture: still inside the limits.
TEST_P(Limits, ExtremeOffsetsStayInsideTheJointLimits) {
  const double mi = gait_mi(GetParam());
  CpgParams params;
  params.joints.posture = StancePosture::high();
  params.legs.tc_extra_delay = 3;
  Cpg cpg(params, mi);
  CpgInput in;
  in.mi = mi;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> shift(-1250.0, 1250.0);
  std::uniform_real_distribution<double> bj(-1.0, 1.0);
  std::bernoulli_distribution flag(0.3);
  for (long long t = 0; t < kSteps; ++t) {
    for (auto& o : in.offsets) {
      for (std::size_t j = 0; j < 3; ++j) {
        o.min_shift_deg[j] = shift(rng);
        o.max_shift_deg[j] = shift(rng);
      }
      o.elevate = flag(rng);
      o.hold_tc = flag(rng);
    }
    in.bj_command = flag(rng) ? std::optional<double>(bj(rng)) : std::nullopt;
    expect_within_limits(cpg.step(in), t);
    if (HasFatalFailure()) return;
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, Limits,
                         ::testing::Values(Gait::Wave, Gait::Tetrapod, Gait::Caterpillar,
                                           Gait::Tripod));

}  // namespace
}  // namespace neurohex::cpg
