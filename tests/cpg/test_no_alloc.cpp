// DESIGN.md: no heap allocation inside a control step. Counts global operator new calls.
#include <gtest/gtest.h>

#include "../support/allocation_counter.hpp"
#include "neurohex/cpg/cpg.hpp"

namespace neurohex::cpg {
namespace {

TEST(NoAlloc, ControlStepDoesNotAllocate) {
  Cpg cpg(CpgParams{}, 0.04);
  CpgInput in;
  in.mi = 0.18;
  in.offsets[1].shift(LegJoint::FTi, 4.0);
  in.offsets[2].elevate = true;
  in.offsets[2].hold_tc = true;
  in.bj_command = -0.3;
  const auto steps = [&] {
    for (int t = 0; t < 2000; ++t) {
      in.yaw_rad = 0.001 * (t % 100);
      cpg.step(in);
    }
  };
  EXPECT_EQ(test::allocations_during(steps), 0);
}

}  // namespace
}  // namespace neurohex::cpg
