// neurohex train: learn the six forward models on flat ground (SPEC §3.4) and save them.
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <memory>

#include "command.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/run_config.hpp"
#include "neurohex/experiment/training.hpp"

namespace neurohex::cli {
namespace {

struct TrainArgs {
  std::string out;
  long steps_per_gait = 2500;
  long eval_steps = 500;
  long transition_steps = 500;
  std::string protocol = "gated";
  long long seed = 1;
  std::string config;
  bool json = false;
  bool walk_on = false;
};

experiment::TrainConfig build(const TrainArgs& a) {
  experiment::TrainConfig c;
  if (!a.config.empty()) {
    experiment::RunConfig run;  // the same config file as `neurohex run`: world and agent
    experiment::load_run_config(a.config, run);
    c.world = run.world;
    c.controller = run.agent;
  }
  if (a.protocol == "paper") {
    c.protocol = experiment::TrainProtocol::Paper;
  } else if (a.protocol != "gated") {
    throw InputError(fmt::format("--protocol {}: valid: gated, paper", a.protocol));
  }
  c.steps_per_gait = a.steps_per_gait;
  c.eval_steps = a.eval_steps;
  c.transition_steps = a.transition_steps;
  c.seed = a.seed;
  c.restart_each_gait = !a.walk_on;
  c.validate(a.config.empty() ? "train" : a.config);
  return c;
}

void print_table(const experiment::TrainResult& r) {
  fmt::print("NRMSE of predicted vs actual foot signal, learning off:\n  {:<12}", "gait");
  for (const Leg leg : kAllLegs) fmt::print("{:>7}", leg_name(leg));
  fmt::print("\n");
  for (std::size_t g = 0; g < r.nrmse.size(); ++g) {
    fmt::print("  {:<12}", cpg::gait_name(control::kTrainedGaits[g]));
    for (const double v : r.nrmse[g]) fmt::print("{:>7.3f}", v);
    fmt::print("\n");
  }
}

void train(const TrainArgs& a) {
  const auto config = build(a);
  for (const char* suffix : {"", ".log.json", ".weights.csv"}) require_writable(a.out + suffix);
  const auto result = experiment::train_forward_models(config, ::isatty(STDERR_FILENO) != 0);
  experiment::write_training_outputs(a.out, config, result);
  if (a.json) {
    fmt::print("{}\n", result.log.dump(2));
  } else {
    print_table(result);
    fmt::print("wrote {} (+ .log.json, .weights.csv) in {:.1f} s\n", a.out, result.wall_time_s);
  }
}

Registration reg{[](CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  auto* sub = app.add_subcommand(
      "train", "Learn the six forward models walking flat ground (wave, tetrapod, caterpillar)");
  sub->add_option("--out", a->out, "weights file to write (JSON; atomically)")->required();
  sub->add_option("--steps-per-gait", a->steps_per_gait, "learning steps per gait (SPEC: 2500)")
      ->check(CLI::Range(1L, 10'000'000L));
  sub->add_option("--eval-steps", a->eval_steps, "steps per gait to measure the NRMSE")
      ->check(CLI::Range(1L, 10'000'000L));
  sub->add_option("--transition-steps", a->transition_steps,
                  "steps walked after each gait change before learning or scoring")
      ->check(CLI::Range(0L, 10'000'000L));
  sub->add_option("--protocol", a->protocol, "gated (default) | paper (SPEC §3.4)");
  sub->add_option("--seed", a->seed, "seed of the reservoirs and the world")
      ->check(CLI::Range(0LL, 9'000'000'000'000'000'000LL));
  sub->add_option("--config", a->config, "YAML config (world and agent sections, as for run)");
  sub->add_flag("--walk-on", a->walk_on,
                "walk from one gait block into the next instead of starting each from rest");
  sub->add_flag("--json", a->json, "print the training log as JSON");
  sub->callback([a] { train(*a); });
}};

}  // namespace
}  // namespace neurohex::cli
