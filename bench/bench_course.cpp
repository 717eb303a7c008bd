// One control step (1/27 s = 20 physics substeps) of a course, closed loop with the CPG in the
// tetrapod gait (the selector's cruise gait), with and without the terrain contact filter
// (sim/course_contact_filter.hpp), and the flat scenario for comparison. Each iteration walks
// on from the last; every 100 s (about 1.5 m: the lead-in, the first flat and the uneven
// section) the world restarts. Real-time factor = (1/27 s) / (time per step): counter "rtf".
//
//   build/bench/bench_course --benchmark_filter=Course
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <string>

#include "neurohex/cpg/cpg.hpp"
#include "neurohex/experiment/run_config.hpp"
#include "neurohex/sim/course_contact_filter.hpp"
#include "neurohex/sim/world.hpp"

namespace {

using namespace neurohex;

constexpr int kWindowSteps = 2700;  // 100 s of walking, then the world restarts

// range(0): 0 = flat scenario, 1 = course mixed, 2 = course hills; range(1): 1 = filter on.
sim::WorldParams world_params(int which) {
  sim::WorldParams p;
  if (which == 0) return p;
  p.terrain.kind = sim::TerrainKind::Course;
  p.terrain.course = which == 1 ? "mixed" : "hills";
  return p;
}

void BM_CourseCpgStep(benchmark::State& state) {
  sim::World world(world_params(static_cast<int>(state.range(0))));
  // The World installs the filter for courses; this benchmark switches it as asked.
  mjcb_contactfilter = state.range(1) != 0 ? sim::terrain_contact_filter : nullptr;
  const double mi = cpg::gait_mi(cpg::Gait::Tetrapod);
  cpg::Cpg cpg({}, mi);
  cpg::CpgInput in;
  in.mi = mi;
  SensorFrame frame = world.reset(1);
  long t = 0;
  for (auto _ : state) {
    in.yaw_rad = frame.yaw_rad;
    frame = world.step(cpg.step(in).command);
    if (++t == kWindowSteps) {
      state.PauseTiming();
      frame = world.reset(1);
      cpg.reset(mi);
      t = 0;
      state.ResumeTiming();
    }
  }
  mjcb_contactfilter = sim::terrain_contact_filter;
  state.counters["rtf"] = benchmark::Counter(
      kControlStepS * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_CourseCpgStep)
    ->ArgNames({"terrain", "filter"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
