/// Timing helpers for docs/python.md's overhead measurement (not part of the public API).
///   _bench_world_steps(n, scenario, seed): mean wall time of World::step in a C++ loop;
///   _bench_env_steps(n, scenario, seed):   the same through the C++ Env::step (metrics, judge),
/// both with the stand posture as the fixed command, as Env.step(env.stand_action()) from
/// Python does.
#include <chrono>
#include <string>

#include "bindings.hpp"
#include "env.hpp"
#include "neurohex/core/validate.hpp"

namespace neurohex::python {
namespace {

constexpr int kMaxBenchSteps = 10000000;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

sim::WorldParams bench_world(const std::string& scenario) {
  sim::WorldParams p;
  p.terrain.kind = sim::parse_terrain(scenario);
  return p;
}

double bench_world_steps(int n, const std::string& scenario, std::uint64_t seed) {
  require_in("_bench_world_steps", "n", n, 1, kMaxBenchSteps);
  py::gil_scoped_release release;
  sim::World world(bench_world(scenario));
  world.reset(seed);
  const auto command = world.stand_command();
  const auto start = Clock::now();
  for (int i = 0; i < n; ++i) world.step(command);
  return seconds_since(start) / static_cast<double>(n);
}

double bench_env_steps(int n, const std::string& scenario, std::uint64_t seed) {
  require_in("_bench_env_steps", "n", n, 1, kMaxBenchSteps);
  py::gil_scoped_release release;
  EnvConfig c;
  c.world = bench_world(scenario);
  Env env(c);
  env.reset(seed);
  const auto command = env.world().stand_command();
  const auto start = Clock::now();
  for (int i = 0; i < n; ++i) {
    if (env.done()) env.reset(seed);
    env.step(&command);
  }
  return seconds_since(start) / static_cast<double>(n);
}

}  // namespace

void bind_bench(py::module_& m) {
  m.def("_bench_world_steps", &bench_world_steps, py::arg("n"), py::arg("scenario") = "flat",
        py::arg("seed") = 0,
        "Seconds per World::step in a C++ loop (fixed stand command), after reset(seed).");
  m.def("_bench_env_steps", &bench_env_steps, py::arg("n"), py::arg("scenario") = "flat",
        py::arg("seed") = 0, "Seconds per C++ Env::step (fixed stand command).");
}

}  // namespace neurohex::python
