#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "neurohex/core/error.hpp"
#include "neurohex/cpg/cpg.hpp"

namespace neurohex::cpg {
namespace {

bool same(const CpgOutput& a, const CpgOutput& b) {
  if (a.command.target_rad != b.command.target_rad) return false;
  if (a.stance != b.stance || a.efference_copy != b.efference_copy) return false;
  return a.oscillator == b.oscillator && a.mi == b.mi;
}

TEST(Determinism, SameInputsGiveBitIdenticalOutputs) {
  Cpg a(CpgParams{}, 0.04);
  Cpg b(CpgParams{}, 0.04);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  CpgInput in;
  for (int t = 0; t < 5000; ++t) {
    in.mi = t < 2500 ? 0.04 : 0.18;
    in.yaw_rad = u(rng);
    in.offsets[2].shift(LegJoint::CTr, u(rng));
    const CpgOutput& oa = a.step(in);
    const CpgOutput& ob = b.step(in);
    ASSERT_TRUE(same(oa, ob)) << "step " << t;
  }
  // A reset replays the same run.
  a.reset(0.04);
  Cpg c(CpgParams{}, 0.04);
  CpgInput plain;
  for (int t = 0; t < 500; ++t) ASSERT_TRUE(same(a.step(plain), c.step(plain)));
}

TEST(Determinism, RejectsBadInputs) {
  Cpg cpg;
  CpgInput in;
  in.mi = 0.6;
  EXPECT_THROW(cpg.step(in), InputError);
  in.mi = 0.1;
  in.yaw_rad = std::nan("");
  EXPECT_THROW(cpg.step(in), InputError);
  in.yaw_rad = 0.0;
  in.bj_command = 1.5;
  EXPECT_THROW(cpg.step(in), InputError);
}

}  // namespace
}  // namespace neurohex::cpg
