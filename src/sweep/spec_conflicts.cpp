#include "spec_conflicts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <string_view>
#include <vector>

#include "neurohex/core/error.hpp"

namespace neurohex::sweep {

namespace {

/// A `neurohex run` option and the config key it sets (read from apps/neurohex/cmd_run.cpp).
struct OptionKey {
  std::string_view option;
  std::string_view key;
};
constexpr OptionKey kRunOptionKeys[] = {
    {"--scenario", "scenario"},
    {"--gait", "gait"},
    {"--steps", "steps"},
    {"--seed", "seed"},
    {"--weights", "weights"},
    {"--learn", "learn_online"},
    {"--no-adaptation", "agent.ablation.adaptation"},
    {"--ablate", "agent.ablation"},
    {"--forward-model", "agent.forward_model.predictor"},
    {"--gap-width", "world.terrain.gap_width_m"},
    {"--gap-depth", "world.terrain.gap_floor_depth_m"},
    {"--obstacle-height", "world.terrain.obstacle_height_m"},
    {"--stairs-steps", "world.terrain.stairs_steps"},
    {"--stairs-rise", "world.terrain.stairs_rise_m"},
    {"--stairs-tread", "world.terrain.stairs_tread_m"},
    {"--relief", "world.terrain.uneven_relief_m"},
};
/// Options the sweep passes to every run itself; in `args` they would fight its own.
constexpr std::string_view kSweepOwnOptions[] = {"--scenario", "--gait",   "--steps",
                                                 "--seed",     "--config", "--out"};

std::string_view key_of(std::string_view option) {
  for (const auto& o : kRunOptionKeys) {
    if (o.option == option) return o.key;
  }
  return {};
}

/// True when one dotted key is the other or contains it (`agent.ablation` and
/// `agent.ablation.reflexes`).
bool overlaps(std::string_view a, std::string_view b) {
  const auto within = [](std::string_view inner, std::string_view outer) {
    return inner.size() > outer.size() && inner.substr(0, outer.size()) == outer &&
           inner[outer.size()] == '.';
  };
  return a == b || within(a, b) || within(b, a);
}

/// The option name of a command-line word ("--gap-width=0.1" → "--gap-width"), or "".
std::string_view option_name(std::string_view word) {
  if (word.size() < 3 || word.substr(0, 2) != "--") return {};
  return word.substr(0, word.find('='));
}

struct CommandLineKey {
  std::string key;
  std::string why;  // what sets it, for the message
};

std::vector<CommandLineKey> command_line_keys(const SweepSpec& spec, const std::string& source) {
  std::vector<CommandLineKey> keys = {
      {"scenario", "--scenario (the spec's `scenario:`; run one sweep per scenario)"},
      {"seed", "--seed (from the spec's `seeds:`; list the seeds there)"}};
  if (spec.steps > 0) keys.push_back({"steps", "--steps (the spec's `steps:`)"});
  if (!spec.gait.empty()) keys.push_back({"gait", "--gait (the spec's `gait:`)"});
  for (const auto& word : spec.args) {
    const auto option = option_name(word);
    if (option.empty()) continue;
    if (std::find(std::begin(kSweepOwnOptions), std::end(kSweepOwnOptions), option) !=
        std::end(kSweepOwnOptions)) {
      throw InputError(fmt::format(
          "{}: key 'args' holds {}, which the sweep passes to every run itself; use the spec's "
          "own keys (scenario, gait, steps, seeds, config)",
          source, option));
    }
    const auto key = key_of(option);
    if (!key.empty()) keys.push_back({std::string(key), fmt::format("{} (in `args:`)", option)});
  }
  return keys;
}

void check_duplicates(const SweepSpec& spec, const std::string& source) {
  std::set<std::uint64_t> seeds;
  for (const auto s : spec.seeds) {
    if (!seeds.insert(s).second) {
      throw InputError(fmt::format(
          "{}: key 'seeds': seed {} appears twice (two points would be the same run)", source, s));
    }
  }
  for (const auto& p : spec.parameters) {
    std::set<std::string> values;
    for (const auto& v : p.values) {
      if (!values.insert(v).second) {
        throw InputError(fmt::format(
            "{}: key 'parameters.{}': value '{}' appears twice (two points would be the same run)",
            source, p.key, printable(v)));
      }
    }
  }
}

}  // namespace

void check_conflicts(const SweepSpec& spec, const std::string& source) {
  const auto fixed = command_line_keys(spec, source);
  for (const auto& p : spec.parameters) {
    for (const auto& k : fixed) {
      if (overlaps(p.key, k.key)) {
        throw InputError(fmt::format(
            "{}: key 'parameters.{}': every run also gets {} on its command line, which would "
            "override the swept values (results.csv would label rows with values never used); "
            "sweep it one way only",
            source, p.key, k.why));
      }
    }
  }
  check_duplicates(spec, source);
}

}  // namespace neurohex::sweep
