// One step of the whole Controller: CPG + six reservoir forward models (learning off, as in
// run mode, and on, as in training) + error integrators + reflexes + backbone.
#include <benchmark/benchmark.h>

#include "neurohex/control/controller.hpp"

namespace {

using neurohex::SensorFrame;
using neurohex::control::Controller;
using neurohex::control::ControllerParams;

void run_controller(benchmark::State& state, bool learning, neurohex::cpg::Gait gait,
                    bool gated = false) {
  ControllerParams params;
  params.gate.enabled = gated;
  Controller controller(params, gait, 1);
  controller.set_learning(learning);
  SensorFrame frame;
  long long t = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < frame.foot_contact.size(); ++i) {
      frame.foot_contact[i] = controller.cpg_output().stance[i] ? 1.0 : 0.0;
    }
    frame.range[0] = frame.range[1] = (t++ % 300) < 100 ? 0.5 : 0.0;
    benchmark::DoNotOptimize(controller.step(frame));
  }
}

void BM_ControllerStepFrozen(benchmark::State& state) {
  run_controller(state, false, neurohex::cpg::Gait::Wave);
}
void BM_ControllerStepLearning(benchmark::State& state) {
  run_controller(state, true, neurohex::cpg::Gait::Wave);
}
// Continual learning through the novelty gate (control/novelty_gate.hpp): the gate runs on
// every leg; this synthetic foot signal keeps it closed, so BM_ControllerStepLearning (all six
// legs learning) is the cost of an open gate on every leg.
void BM_ControllerStepGated(benchmark::State& state) {
  run_controller(state, true, neurohex::cpg::Gait::Wave, true);
}
void BM_ControllerStepGapMode(benchmark::State& state) {
  run_controller(state, false, neurohex::cpg::Gait::Caterpillar);
}

BENCHMARK(BM_ControllerStepFrozen);
BENCHMARK(BM_ControllerStepLearning);
BENCHMARK(BM_ControllerStepGated);
BENCHMARK(BM_ControllerStepGapMode);

}  // namespace

BENCHMARK_MAIN();
