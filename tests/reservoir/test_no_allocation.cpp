// Shows that an online step (state update + IP + RLS) allocates nothing, by counting every
// call of the global operator new while a flag is set.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include <Eigen/Eigenvalues>

#include "neurohex/reservoir/esn.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void* operator new[](std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace neurohex::reservoir {
namespace {

long allocations_in_steps(EsnParams p, int outputs, int steps) {
  Esn esn(p, 1, outputs, 3);
  esn.step(0.1);  // anything lazily initialised happens before counting
  esn.train(0, 0.0);
  g_allocations = 0;
  g_counting = true;
  for (int t = 0; t < steps; ++t) {
    esn.step(t % 60 < 10 ? 0.5 : -1.0);
    const double y = esn.predict(t % outputs);
    esn.train(t % outputs, y > 0 ? -1.0 : 0.5);
  }
  g_counting = false;
  return g_allocations;
}

TEST(NoAllocation, CounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(10);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 1);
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
  g_allocations = 0;
  g_counting = true;
  for (int t = 0; t < 5000; ++t) {
    esn.step(-1.0);
    esn.train(0, -0.9);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(esn.readout().covariance());
  EXPECT_LE(eig.eigenvalues().maxCoeff(), 2.0 * esn.readout().max_eigenvalue());
  EXPECT_GT(eig.eigenvalues().maxCoeff(), 0.5 * esn.readout().max_eigenvalue());  // it did act
}

}  // namespace
}  // namespace neurohex::reservoir
