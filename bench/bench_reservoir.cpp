// One online step of the forward model (state update + IP + RLS), 1 input, 3 outputs.
//   build-res/bench/bench_reservoir --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "neurohex/reservoir/esn.hpp"

namespace {

using namespace neurohex::reservoir;

/// A CTr-like input: a 10-step rise, then −1 for the rest of a 60-step period.
double ctr_like(long t) {
  const long phase = t % 60;
  return phase < 10 ? -1.0 + 0.2 * static_cast<double>(phase) : -1.0;
}

EsnParams bench_params(int n, ReadoutMode mode) {
  EsnParams p;
  p.reservoir.size = n;
  p.ip.rule = IpRule::Weibull;  // IP in every step, the most expensive setting
  p.ip.schedule = IpSchedule::Always;
  p.readout.mode = mode;
  return p;
}

void run_online(benchmark::State& state, ReadoutMode mode) {
  const int n = static_cast<int>(state.range(0));
  Esn esn(bench_params(n, mode), 1, 3, 1);
  long t = 0;
  for (auto _ : state) {
    esn.step(ctr_like(t));
    const double y = esn.predict(1);
    esn.train(1, y > 0.0 ? 0.5 : -0.9);
    benchmark::DoNotOptimize(y);
    ++t;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_OnlineStepGated(benchmark::State& state) {
  run_online(state, ReadoutMode::Gated);
}
void BM_OnlineStepPaperSum(benchmark::State& state) {
  run_online(state, ReadoutMode::PaperSum);
}

void BM_FrozenStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Esn esn(bench_params(n, ReadoutMode::Gated), 1, 3, 1);
  esn.set_learning(false);
  long t = 0;
  for (auto _ : state) {
    esn.step(ctr_like(t++));
    benchmark::DoNotOptimize(esn.predict(1));
  }
}

BENCHMARK(BM_OnlineStepGated)->Arg(30)->Arg(100)->Arg(300)->Arg(1000);
BENCHMARK(BM_OnlineStepPaperSum)->Arg(30);
BENCHMARK(BM_FrozenStep)->Arg(30)->Arg(100)->Arg(300)->Arg(1000);

}  // namespace

BENCHMARK_MAIN();
