// One control step of the whole CPG layer (target: ≤ 1 µs).
#include <benchmark/benchmark.h>

#include "neurohex/cpg/cpg.hpp"

namespace {

using neurohex::cpg::Cpg;
using neurohex::cpg::CpgInput;
using neurohex::cpg::CpgParams;
using neurohex::cpg::Gait;
using neurohex::cpg::gait_mi;

void BM_CpgStep(benchmark::State& state) {
  const double mi = gait_mi(static_cast<Gait>(state.range(0)));
  Cpg cpg(CpgParams{}, mi);
  CpgInput in;
  in.mi = mi;
  double yaw = 0.0;
  for (auto _ : state) {
    yaw = yaw > 0.1 ? -0.1 : yaw + 1e-4;  // keeps the heading keeper busy
    in.yaw_rad = yaw;
    benchmark::DoNotOptimize(cpg.step(in).command.target_rad[0]);
  }
}
BENCHMARK(BM_CpgStep)->DenseRange(0, 3);

// With reflex offsets, flags and a BJ command in every step (the closed-loop case).
void BM_CpgStepWithOffsets(benchmark::State& state) {
  Cpg cpg(CpgParams{}, 0.04);
  CpgInput in;
  in.mi = 0.04;
  for (auto& o : in.offsets) {
    o.shift(neurohex::LegJoint::CTr, -5.0);
    o.max_shift_deg[0] = 3.0;
  }
  in.offsets[0].elevate = true;
  in.offsets[0].hold_tc = true;
  in.bj_command = 0.2;
  for (auto _ : state) benchmark::DoNotOptimize(cpg.step(in).command.target_rad[0]);
}
BENCHMARK(BM_CpgStepWithOffsets);

}  // namespace

BENCHMARK_MAIN();
