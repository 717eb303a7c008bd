// One control step (1/27 s = 20 physics substeps) of the MuJoCo world: physics alone (replaying
// recorded CPG commands) and closed loop with the CPG, per terrain. Real-time factor =
// (1/27 s) / (time per iteration); the counter "rtf" reports it.
#include <benchmark/benchmark.h>

#include <vector>

#include "neurohex/cpg/cpg.hpp"
#include "neurohex/experiment/run_config.hpp"
#include "neurohex/sim/world.hpp"

namespace {

using namespace neurohex;

constexpr int kRecordedSteps = 810;  // 30 s of walking, replayed in a loop

sim::WorldParams world_params(int terrain) {
  sim::WorldParams p;
  p.terrain.kind = static_cast<sim::TerrainKind>(terrain);
  return p;
}

void set_rtf(benchmark::State& state) {
  state.counters["rtf"] = benchmark::Counter(
      kControlStepS * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PhysicsStep(benchmark::State& state) {
  const auto p = world_params(static_cast<int>(state.range(0)));
  sim::World world(p);
  SensorFrame frame = world.reset(1);
  cpg::Cpg cpg({}, cpg::gait_mi(experiment::default_gait(p.terrain.kind)));
  cpg::CpgInput in;
  in.mi = cpg::gait_mi(experiment::default_gait(p.terrain.kind));
  std::vector<MotorCommand> commands;
  for (int t = 0; t < kRecordedSteps; ++t) {
    in.yaw_rad = frame.yaw_rad;
    commands.push_back(cpg.step(in).command);
    frame = world.step(commands.back());
  }
  world.reset(1);
  std::size_t t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.step(commands[t]));
    if (++t == commands.size()) {
      state.PauseTiming();
      world.reset(1);
      t = 0;
      state.ResumeTiming();
    }
  }
  set_rtf(state);
}

void BM_ClosedLoopCpgStep(benchmark::State& state) {
  const auto p = world_params(static_cast<int>(state.range(0)));
  sim::World world(p);
  const double mi = cpg::gait_mi(experiment::default_gait(p.terrain.kind));
  cpg::Cpg cpg({}, mi);
  cpg::CpgInput in;
  in.mi = mi;
  SensorFrame frame = world.reset(1);
  long t = 0;
  for (auto _ : state) {
    in.yaw_rad = frame.yaw_rad;
    frame = world.step(cpg.step(in).command);
    if (++t == kRecordedSteps) {
      state.PauseTiming();
      frame = world.reset(1);
      cpg.reset(mi);
      t = 0;
      state.ResumeTiming();
    }
  }
  set_rtf(state);
}

void BM_WorldBuild(benchmark::State& state) {
  const auto p = world_params(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    sim::World world(p);
    benchmark::DoNotOptimize(world.reset(1));
  }
}

// Terrain kinds 0..4 = flat, gap, obstacle, stairs, uneven.
BENCHMARK(BM_PhysicsStep)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ClosedLoopCpgStep)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldBuild)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
