#include "neurohex/experiment/run_config.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "neurohex/control/gait_selector.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/validate.hpp"
#include "neurohex/experiment/course_agents.hpp"

namespace neurohex::experiment {

namespace {
constexpr long long kMaxSteps = 10'000'000;
}

cpg::Gait default_gait(sim::TerrainKind scenario) {
  switch (scenario) {
    case sim::TerrainKind::Flat:
      return cpg::Gait::Tripod;
    case sim::TerrainKind::Gap:
      return cpg::Gait::Caterpillar;
    case sim::TerrainKind::Obstacle:
    case sim::TerrainKind::Stairs:
      return cpg::Gait::Wave;
    case sim::TerrainKind::Uneven:
      return cpg::Gait::Tetrapod;
    case sim::TerrainKind::Course:
      return cpg::Gait::Wave;  // the one gait with a backbone mode for climbing
  }
  return cpg::Gait::Tripod;
}

cpg::Gait RunConfig::resolved_gait() const {
  if (gait == kAutoGait) return gait_selector.cruise_gait;  // the start gait
  return gait.empty() ? default_gait(scenario) : cpg::parse_gait(gait);
}

long long RunConfig::resolved_steps() const {
  if (steps > 0) return steps;
  sim::TerrainParams t = world.terrain;
  t.kind = scenario;
  return std::llround(sim::terrain_layout(t).time_limit_s / kControlStepS);
}

void RunConfig::validate(std::string_view where) const {
  const std::string w(where);
  resolved_gait();  // throws InputError for an unknown gait
  require_in(w, "steps", static_cast<double>(steps), 0.0, static_cast<double>(kMaxSteps));
  require_at_least(w, "seed", seed, 0);
  require_in(w, "contact_threshold", contact_threshold, 0.0, 1.0, Bounds::Open);
  sim::WorldParams wp = world;
  wp.terrain.kind = scenario;
  wp.validate(w + ".world");
  sim::require_onsets_before(world.changes, static_cast<double>(resolved_steps()) * kControlStepS,
                             w + ".world.changes (--change)");
  agent.validate(w + ".agent");
  gait_selector.validate(w + ".gait_selector");
  if (gait == kAutoGait && needs_weights() && std::filesystem::exists(weights)) {
    require_selector_gaits(weights, gait_selector);  // before the weights loader's message
  }
  if (needs_weights() && weights.empty()) {
    throw InputError(
        "an adaptive run needs trained forward models: make them with 'neurohex train --out "
        "weights.json' and pass '--weights weights.json' (or run the pure CPG with "
        "--no-adaptation, the trivial predictor with --forward-model template, or learn online "
        "from scratch with --learn)");
  }
  if (!weights.empty() && !std::filesystem::exists(weights)) {
    throw InputError(w + ": weights file " + weights +
                     " not found (make it with 'neurohex train --out " + weights + "')");
  }
}

bool RunConfig::needs_weights() const {
  return agent.ablation.adaptation && !learn_online &&
         agent.forward_model.predictor == control::Predictor::Reservoir;
}

namespace {

/// A relative path named in the config file `file` is relative to that file's folder. A file
/// written before that rule may hold a path relative to the current folder: it is still found,
/// with a warning.
std::string resolve_from_file(const std::string& file, const std::string& key,
                              const std::string& value) {
  namespace fs = std::filesystem;
  if (value.empty() || fs::path(value).is_absolute()) return value;
  const fs::path beside = (fs::path(file).parent_path() / value).lexically_normal();
  if (fs::exists(beside) || !fs::exists(value)) return beside.string();
  fmt::print(stderr,
             "warning: {}: {} '{}' is read relative to the current folder; paths in a config "
             "file are relative to the file now (this one would be {})\n",
             file, key, value, beside.string());
  return value;
}

/// The BJ rest posture has one key, agent.cpg.joints.bj_normal; agent.gap.normal_command and
/// agent.climb.rest_command follow it. A file that sets them to another value is refused with
/// the key to use instead.
void derive_bj_rest(const std::string& where, AgentConfig& agent) {
  const double rest = agent.cpg.joints.bj_normal;
  const auto check = [&](const char* key, double value, double default_value) {
    if (value != rest && value != default_value) {
      throw InputError(fmt::format(
          "{}: agent.{} = {} differs from agent.cpg.joints.bj_normal = {}: the backbone's rest "
          "posture has one key now, agent.cpg.joints.bj_normal; set it there and drop agent.{}",
          where, key, value, rest, key));
    }
  };
  const AgentConfig defaults;
  check("gap.normal_command", agent.gap.normal_command, defaults.gap.normal_command);
  check("climb.rest_command", agent.climb.rest_command, defaults.climb.rest_command);
  agent.gap.normal_command = rest;
  agent.climb.rest_command = rest;
}

/// A course is a preset name unless it names a file (sim::load_course's rule).
bool names_a_file(const std::string& course) {
  return course.find('.') != std::string::npos || course.find('/') != std::string::npos;
}

}  // namespace

void load_run_config(const std::string& path, RunConfig& config) {
  load_params(load_yaml_file(path), path, config);
  config.weights = resolve_from_file(path, "weights", config.weights);
  auto& course = config.world.terrain.course;
  if (names_a_file(course)) course = resolve_from_file(path, "world.terrain.course", course);
  derive_bj_rest(path, config.agent);
}

std::string resolved_config_yaml(const RunConfig& config) {
  RunConfig r = config;
  if (config.gait != kAutoGait) r.gait = std::string(cpg::gait_name(config.resolved_gait()));
  r.steps = config.resolved_steps();
  r.world.terrain.kind = config.scenario;
  // Stored resolved, so that `--config DIR/config.yaml` repeats the run from any folder.
  if (!r.weights.empty())
    r.weights = std::filesystem::absolute(r.weights).lexically_normal().string();
  if (names_a_file(r.world.terrain.course))
    r.world.terrain.course =
        std::filesystem::absolute(r.world.terrain.course).lexically_normal().string();
  YAML::Emitter out;
  out << params_to_yaml(r);
  return std::string(out.c_str()) + "\n";
}

}  // namespace neurohex::experiment
