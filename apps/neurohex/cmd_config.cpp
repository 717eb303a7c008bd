/// `neurohex config --defaults [--scenario NAME]`: prints the default run config, every key of
/// every layer with its default value, in the layout `--config FILE` reads (run, train, limits,
/// gait: agent.cpg, fm eval: agent.forward_model.esn).
#include <fmt/format.h>

#include <memory>
#include <string>

#include "command.hpp"
#include "neurohex/experiment/run_config.hpp"

namespace neurohex::cli {
namespace {

struct ConfigOptions {
  bool defaults = false;
  std::string scenario;
};

void print_config(const ConfigOptions& o) {
  if (!o.defaults) throw InputError("config: give --defaults (the only action so far)");
  experiment::RunConfig c;
  if (!o.scenario.empty()) c.scenario = sim::parse_terrain(o.scenario);
  fmt::print("# neurohex default run config{} (neurohex config --defaults)\n",
             o.scenario.empty() ? "" : " for scenario " + o.scenario);
  fmt::print("{}", experiment::resolved_config_yaml(c));
  set_exit_code(kExitOk);
}

const Registration reg{[](CLI::App& app) {
  auto o = std::make_shared<ConfigOptions>();
  auto* sub = app.add_subcommand(
      "config", "Print the default run config (every key with its default) as YAML");
  sub->add_flag("--defaults", o->defaults, "print the defaults (the layout --config reads)");
  sub->add_option("--scenario", o->scenario,
                  "flat | gap | obstacle | stairs | uneven: that scenario's gait and steps");
  sub->callback([o] { print_config(*o); });
}};

}  // namespace
}  // namespace neurohex::cli
