/// @file cmd_adapt.cpp
/// neurohex adapt --change SPEC... [--scenario S] [--course C] [--gait G] [--steps N] [--seeds K]
///                [--seed S] [--weights FILE] [--series DIR] [--jobs N] [--config FILE] [--json]
/// One change run with six variants (gated, frozen, template, always, pure_cpg, unchanged);
/// prints the prediction error before and after, the re-adaptation time, the reflex events and
/// the walk (docs/adaptation.md).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/adapt.hpp"

namespace neurohex::cli {
namespace {

/// The gait when --gait is not given: tetrapod on flat (the yardstick walk), the
/// behaviour selector on a course, else "" (the scenario's own gait).
std::string default_gait(sim::TerrainKind scenario) {
  if (scenario == sim::TerrainKind::Flat) return "tetrapod";
  if (scenario == sim::TerrainKind::Course) return std::string(experiment::kAutoGait);
  return "";
}

struct AdaptCli {
  std::vector<std::string> changes;
  std::string scenario = "flat";
  std::string course;
  std::string gait;
  std::optional<long long> steps;
  int seeds = 1;
  long long seed = 1;
  std::string weights;
  std::string config;
  std::string series;
  int jobs = 0;
  bool json = false;
};

experiment::AdaptRequest build(const AdaptCli& o) {
  experiment::AdaptRequest req;
  experiment::RunConfig& c = req.base;
  if (!o.config.empty()) experiment::load_run_config(o.config, c);
  c.scenario = sim::parse_terrain(o.scenario);
  c.gait = o.gait.empty() ? default_gait(c.scenario) : o.gait;
  if (!o.course.empty()) c.world.terrain.course = o.course;
  if (o.steps) {
    c.steps = *o.steps;
  } else if (c.scenario == sim::TerrainKind::Flat && c.steps == 0) {
    c.steps = experiment::kAdaptFlatSteps;
  }
  c.seed = o.seed;
  if (!o.weights.empty()) c.weights = o.weights;
  c.world.changes.insert(c.world.changes.end(), o.changes.begin(), o.changes.end());
  req.seeds = o.seeds;
  req.jobs = o.jobs;
  req.series_dir = o.series;
  c.validate(o.config.empty() ? "adapt" : o.config);
  return req;
}

void adapt(const AdaptCli& o) {
  const experiment::AdaptRequest req = build(o);
  const experiment::AdaptResult res = experiment::run_adapt(req);
  if (o.json) {
    std::cout << experiment::adapt_json(req, res).dump(2) << "\n";
  } else {
    std::cout << experiment::adapt_table(req, res);
  }
}

Registration reg{[](CLI::App& app) {
  auto o = std::make_shared<AdaptCli>();
  auto* sub = app.add_subcommand(
      "adapt", "A body, sensor or ground change, run with the gated learner and five yardsticks");
  sub->add_option("--change", o->changes,
                  "KIND:ARGS[@T] (repeatable): foot-gain:LEG:G, payload:KG[:X], leg-short:LEG:S, "
                  "leg-lifted:LEG, slope:DEG, soft-ground:K")
      ->required();
  sub->add_option("--scenario", o->scenario, "flat | gap | obstacle | stairs | uneven | course")
      ->capture_default_str();
  sub->add_option("--course", o->course,
                  "--scenario course only: a preset (mixed, hills) or a course YAML file");
  sub->add_option("--gait", o->gait,
                  "default: tetrapod on flat, auto (the behaviour selector) on a course, else "
                  "the scenario's gait");
  sub->add_option("--steps", o->steps, "control steps (default: 120 s on flat, else the limit)")
      ->check(CLI::Range(1LL, 10'000'000LL));
  sub->add_option("--seeds", o->seeds, "seeds S … S+K−1")->check(CLI::Range(1, 1000));
  sub->add_option("--seed", o->seed, "first seed")->check(CLI::Range(0LL, 1'000'000'000LL));
  sub->add_option("--weights", o->weights, "trained forward models (neurohex train)")->required();
  sub->add_option("--config", o->config, "YAML run config (world:, agent: …)");
  sub->add_option("--series", o->series, "write DIR/<variant>-seed<S>.csv of every run");
  sub->add_option("--jobs", o->jobs, "parallel runs (default: the cores)")
      ->check(CLI::Range(0, 64));
  sub->add_flag("--json", o->json, "the numbers as JSON, keyed by variant");
  sub->callback([o] { adapt(*o); });
}};

}  // namespace
}  // namespace neurohex::cli
