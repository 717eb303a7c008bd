/// `neurohex mjcf`: writes a scenario's scene as MJCF (the robot at its start pose for the
/// seed, as a keyframe "start"), for MuJoCo's own tools, e.g. the `mujoco-simulate` viewer
/// (docs/python.md, "The scene in MuJoCo's viewer").
#include <fmt/format.h>

#include <iostream>
#include <optional>
#include <string>

#include "command.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/run_config.hpp"
#include "neurohex/sim/scene_export.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::cli {
namespace {

struct MjcfOptions {
  std::string scenario;
  long long seed = 1;
  std::string config;
  std::string out;
  std::optional<double> gap_width, obstacle_height, relief;
};

void write_mjcf(const MjcfOptions& o) {
  experiment::RunConfig config;
  if (!o.config.empty()) experiment::load_run_config(o.config, config);
  if (!o.scenario.empty()) config.scenario = sim::parse_terrain(o.scenario);
  config.world.terrain.kind = config.scenario;
  if (o.gap_width) config.world.terrain.gap_width_m = *o.gap_width;
  if (o.obstacle_height) config.world.terrain.obstacle_height_m = *o.obstacle_height;
  if (o.relief) config.world.terrain.uneven_relief_m = *o.relief;
  config.world.validate("mjcf");
  require_writable(o.out);
  sim::World world(config.world);
  world.reset(static_cast<std::uint64_t>(o.seed));
  for (const auto& path : sim::write_scene(world, o.out)) std::cout << "wrote " << path << "\n";
  std::cout << fmt::format(
      "open it in MuJoCo's viewer: mujoco-simulate {} (Debian package libmujoco-samples), then "
      "load the key 'start' for the start pose\n",
      o.out);
}

Registration reg{[](CLI::App& app) {
  auto o = std::make_shared<MjcfOptions>();
  auto* sub = app.add_subcommand(
      "mjcf", "Write a scenario's scene as MJCF (robot at its start pose) for MuJoCo's viewer");
  sub->add_option("--scenario", o->scenario,
                  "flat | gap | obstacle | stairs | uneven (default: flat, or the config's)");
  sub->add_option("--seed", o->seed, "seed of the start pose and the uneven height field")
      ->check(CLI::Range(0LL, 9'000'000'000'000'000'000LL));
  sub->add_option("--config", o->config, "YAML run config (its world: section is used)");
  sub->add_option("--out", o->out, "the MJCF file to write (e.g. scene.xml)")->required();
  sub->add_option("--gap-width", o->gap_width, "gap width in m, [0, 1] (default 0.15)");
  sub->add_option("--obstacle-height", o->obstacle_height,
                  "obstacle height in m, (0, 0.5] (default 0.15)");
  sub->add_option("--relief", o->relief, "uneven relief ± m, [0, 0.2] (default 0.03)");
  sub->callback([o] { write_mjcf(*o); });
}};

}  // namespace
}  // namespace neurohex::cli
