/// `neurohex limits`: the widest gap / highest obstacle crossed on every one of K seeds, for the
/// full system and one ablation.
///   neurohex limits --scenario gap|obstacle --weights W.json [--seeds K]
///                   [--ablation full|pure_cpg|no_reflexes|no_backbone|template] [--json]
///                   [--min M] [--max M] [--resolution M] [--threads N]
///                   [--gap-depth M]
/// Exit 0 = searched, 2 = bad input.
#include <fmt/format.h>

#include <iostream>
#include <optional>
#include <string>

#include "command.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/limits.hpp"
#include "neurohex/experiment/weights_sensor_check.hpp"

namespace neurohex::cli {
namespace {

struct LimitsArgs {
  std::string scenario;
  std::string weights;
  std::string config;
  experiment::LimitsConfig defaults;  ///< seeds and threads bind to its fields
  std::string ablation = std::string(experiment::ablation_kind_name(defaults.ablation));
  bool json = false;
  std::optional<double> min, max, resolution;
  std::optional<double> gap_depth;
};

experiment::LimitsConfig build(const LimitsArgs& a) {
  experiment::LimitsConfig c = a.defaults;
  if (!a.config.empty()) experiment::load_run_config(a.config, c.base);
  if (a.scenario != "gap" && a.scenario != "obstacle")
    throw InputError(fmt::format("--scenario {}: valid: gap, obstacle", a.scenario));
  c.base.scenario = sim::parse_terrain(a.scenario);
  if (!a.weights.empty()) c.base.weights = a.weights;
  if (a.gap_depth) {
    c.base.world.terrain.gap_floor_depth_m = *a.gap_depth;
    sim::TerrainParams t = c.base.world.terrain;
    t.kind = c.base.scenario;
    t.validate("--gap-depth: limits.world.terrain");
  }
  c.ablation = experiment::parse_ablation(a.ablation, "--ablation");
  c.search = experiment::LimitsConfig::defaults_for(c.base.scenario);
  if (a.min) c.search.lo = *a.min;
  if (a.max) c.search.hi = *a.max;
  if (a.resolution) c.search.resolution = *a.resolution;
  try {
    c.search.validate("limits");
  } catch (const InputError& e) {
    throw InputError(fmt::format("--min/--max/--resolution: {}", e.what()));
  }
  c.validate(a.config.empty() ? "limits" : a.config);
  return c;
}

std::string limit_text(const std::optional<double>& m, double reference) {
  if (!m) return "none (the easiest size failed)";
  return fmt::format("{:.3f} m ({:.0f} % of {:.3f} m)", *m, 100.0 * *m / reference, reference);
}

void run(const LimitsArgs& a) {
  const auto config = build(a);
  experiment::warn_on_weights_mismatch(config.base.weights, config.base.world.sensors,
                                       config.base.agent);
  const auto r = experiment::find_limits(config, true);
  if (a.json) {
    std::cout << r.to_json(config).dump(2) << "\n";
  } else {
    fmt::print("{} limits on seeds 1…{} ({:.0f} s):\n", a.scenario, config.seeds, r.wall_time_s);
    fmt::print("  full system: {}\n", limit_text(r.adaptive.limit_m, r.reference_length_m));
    fmt::print("  {}: {}\n", a.ablation, limit_text(r.ablation.limit_m, r.reference_length_m));
  }
  set_exit_code(kExitOk);
}

Registration reg{[](CLI::App& app) {
  auto a = std::make_shared<LimitsArgs>();
  auto* sub = app.add_subcommand(
      "limits", "Widest gap / highest obstacle passed on all seeds (full system vs an ablation)");
  sub->add_option("--scenario", a->scenario, "gap | obstacle")->required();
  sub->add_option("--weights", a->weights, "trained forward models (from 'neurohex train')");
  sub->add_option("--config", a->config,
                  "run config (YAML, as for run): its world and agent sections (and weights)");
  sub->add_option("--seeds", a->defaults.seeds, "seeds 1…K that must all succeed")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sub->add_option(
         "--ablation", a->ablation,
         "the ablation searched next to the full system: " + control::ablation_preset_list())
      ->capture_default_str();
  sub->add_flag("--json", a->json, "print the result as JSON");
  sub->add_option("--min", a->min, "easiest size in m (default: gap 0, obstacle 0.01)");
  sub->add_option("--max", a->max, "hardest size in m (default: gap 0.35, obstacle 0.30)");
  sub->add_option("--resolution", a->resolution, "search step in m (default 0.005)");
  sub->add_option("--gap-depth", a->gap_depth,
                  "gap floor depth below the platform tops in m (default 0.3; trench: 0.11)");
  sub->add_option("--threads", a->defaults.threads, "runs at once")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  sub->callback([a] { run(*a); });
}};

}  // namespace
}  // namespace neurohex::cli
