// neurohex train: learn the six forward models on flat ground (model.md §3.4) and save them.
#include <fmt/format.h>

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
  experiment::TrainConfig config;  ///< the options bind to its fields: the library's defaults
  std::string protocol = std::string(enum_text(experiment::TrainConfig{}.protocol));
  std::string config_file;
  bool json = false;
  bool walk_on = !experiment::TrainConfig{}.restart_each_gait;
};

experiment::TrainConfig build(const TrainArgs& a) {
  experiment::TrainConfig c = a.config;
  if (!a.config_file.empty()) {
    experiment::RunConfig run;  // the same config file as `neurohex run`: world and agent
    experiment::load_run_config(a.config_file, run);
    c.world = run.world;
    c.controller = run.agent;
  }
  c.protocol = parse_enum_option<experiment::TrainProtocol>("--protocol", a.protocol);
  c.restart_each_gait = !a.walk_on;
  c.validate(a.config_file.empty() ? "train" : a.config_file);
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
  const auto result = experiment::train_forward_models(config, true);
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
      "train",
      "Learn the six forward models walking flat ground (wave, tetrapod, caterpillar, tripod)");
  sub->add_option("--out", a->out, "weights file to write (JSON; atomically)")->required();
  sub->add_option("--steps-per-gait", a->config.steps_per_gait,
                  "learning steps per gait (the paper's protocol: 2500)")
      ->check(CLI::Range(1L, 10'000'000L))
      ->capture_default_str();
  sub->add_option("--eval-steps", a->config.eval_steps, "steps per gait to measure the NRMSE")
      ->check(CLI::Range(1L, 10'000'000L))
      ->capture_default_str();
  sub->add_option("--transition-steps", a->config.transition_steps,
                  "steps walked after each gait change before learning or scoring")
      ->check(CLI::Range(0L, 10'000'000L))
      ->capture_default_str();
  sub->add_option("--protocol", a->protocol,
                  "gated | paper (the paper's summed outputs, docs/model.md §3.4)")
      ->capture_default_str();
  sub->add_option("--seed", a->config.seed, "seed of the reservoirs and the world")
      ->check(CLI::Range(0LL, 9'000'000'000'000'000'000LL))
      ->capture_default_str();
  sub->add_option("--config", a->config_file,
                  "run config (YAML, as for run): its world and agent sections");
  sub->add_flag("--walk-on", a->walk_on,
                "walk from one gait block into the next instead of starting each from rest");
  sub->add_flag("--json", a->json, "print the training log as JSON");
  sub->callback([a] { train(*a); });
}};

}  // namespace
}  // namespace neurohex::cli
