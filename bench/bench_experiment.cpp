// The whole closed loop as `neurohex run --ablation pure_cpg` does it (World + CPG agent +
// metrics + success judge + contact agreement + CSV row), 270 control steps (10 s simulated)
// per iteration, per terrain. Counter "rtf" = simulated seconds per CPU second.
#include <benchmark/benchmark.h>

#include "neurohex/experiment/runner.hpp"

namespace {

using namespace neurohex;

constexpr long long kSteps = 270;

void BM_RunScenario(benchmark::State& state) {
  experiment::RunConfig c;
  c.scenario = static_cast<sim::TerrainKind>(state.range(0));
  c.steps = kSteps;
  c.agent.ablation.adaptation = false;  // the pure CPG agent: needs no trained weights
  for (auto _ : state) {
    const experiment::RunResult r = experiment::run_scenario(c);
    benchmark::DoNotOptimize(r.metrics.distance_m);
  }
  state.counters["rtf"] = benchmark::Counter(
      static_cast<double>(kSteps) * kControlStepS * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

// Terrain kinds 0..4 = flat, gap, obstacle, stairs, uneven.
BENCHMARK(BM_RunScenario)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
