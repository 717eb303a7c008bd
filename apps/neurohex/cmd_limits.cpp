/// `neurohex limits`: the widest gap / highest obstacle crossed on every one of K seeds, for the
/// full system and one ablation (issue 5).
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
  int seeds = 3;
  std::string ablation = "pure_cpg";
  bool json = false;
  std::optional<double> min, max, resolution;
  std::optional<double> gap_depth;
  int threads = 2;
};

experiment::LimitsConfig build(const LimitsArgs& a) {
  experiment::LimitsConfig c;
  if (a.scenario != "gap" && a.scenario != "obstacle")
    throw InputError(fmt::format("--scenario {}: valid: gap, obstacle", a.scenario));
  c.base.scenario = sim::parse_terrain(a.scenario);
  c.base.weights = a.weights;
  if (a.gap_depth) c.base.world.terrain.gap_floor_depth_m = *a.gap_depth;
  c.seeds = a.seeds;
  c.threads = a.threads;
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
  try {
    c.validate("limits");
  } catch (const InputError& e) {
    if (std::string(e.what()).find("gap_floor_depth_m") == std::string::npos) throw;
    throw InputError(fmt::format("--gap-depth: {}", e.what()));
  }
  return c;
}

std::string limit_text(const std::optional<double>& m, double reference) {
  if (!m) return "none (the easiest size failed)";
  return fmt::format("{:.3f} m ({:.0f} % of {:.3f} m)", *m, 100.0 * *m / reference, reference);
}

void run(const LimitsArgs& a) {
  const auto config = build(a);
  experiment::warn_on_weights_sensor_mismatch(config.base.weights, config.base.world.sensors);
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
  sub->add_option("--seeds", a->seeds, "seeds 1…K that must all succeed (default 3)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--ablation", a->ablation,
                  "full | pure_cpg (default) | no_reflexes | no_backbone | template");
  sub->add_flag("--json", a->json, "print the result as JSON");
  sub->add_option("--min", a->min, "easiest size in m (default: gap 0, obstacle 0.01)");
  sub->add_option("--max", a->max, "hardest size in m (default: gap 0.35, obstacle 0.30)");
  sub->add_option("--resolution", a->resolution, "search step in m (default 0.005)");
  sub->add_option("--gap-depth", a->gap_depth,
                  "gap floor depth below the platform tops in m (default 0.3; trench: 0.11)");
  sub->add_option("--threads", a->threads, "runs at once (default 2)")->check(CLI::Range(1, 64));
  sub->callback([a] { run(*a); });
}};

}  // namespace
}  // namespace neurohex::cli
