// DESIGN.md: no heap allocation inside a control step. Counts global operator new calls.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "neurohex/cpg/cpg.hpp"

namespace {
std::atomic<long long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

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
  const long long before = g_allocations.load();
  for (int t = 0; t < 2000; ++t) {
    in.yaw_rad = 0.001 * (t % 100);
    cpg.step(in);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace neurohex::cpg
