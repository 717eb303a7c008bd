/// `neurohex run`: one scenario of model.md §6 in the MuJoCo world, with the adaptive controller
/// (trained forward models from --weights) or an ablation of it.
///   neurohex run --scenario NAME [--gait NAME] [--steps N] [--seed S] [--config FILE]
///                [--weights FILE] [--learn] [--no-adaptation] [--ablate reflexes|backbone]…
///                [--forward-model reservoir|template]
///                [--out DIR] [--video FILE.mp4] [--snapshot STEP:FILE.png]… [--view NAME]
///                [--json] [--gap-width M] [--obstacle-height M] [--stairs-steps N]
///                [--stairs-rise M] [--stairs-tread M] [--relief M]
/// Writes DIR/config.yaml (resolved), DIR/series.csv, DIR/summary.json. Exit 0 = ran (and
/// succeeded, where the scenario has a criterion), 1 = unstable or not successful, 2 = bad input
/// (checked before the simulation starts).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "neurohex/control/ablation.hpp"
#include "neurohex/control/weights_file.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/folder_lock.hpp"
#include "neurohex/experiment/recorder.hpp"
#include "neurohex/experiment/run_config.hpp"
#include "neurohex/experiment/run_folder.hpp"
#include "neurohex/experiment/runner.hpp"
#include "neurohex/experiment/weights_sensor_check.hpp"
#include "neurohex/render/video_writer.hpp"

namespace neurohex::cli {
namespace {

struct RunOptionsCli {
  std::string scenario;
  std::string gait;
  std::optional<long long> steps;
  std::optional<long long> seed;
  std::string config;
  bool no_adaptation = false;
  bool learn = false;
  bool gate = false;  ///< --gate: learning through the novelty gate
  std::string weights;
  std::vector<std::string> ablation;
  std::vector<std::string> ablate;
  std::string forward_model;
  std::string out;
  bool overwrite = false;
  std::string video;
  std::string view = "three_quarter";
  std::vector<std::string> snapshots;
  std::vector<std::string> changes;  ///< --change SPEC (sim/changes.hpp)
  bool json = false;
  bool keep_going = false;
  std::optional<double> gap_width, gap_depth, obstacle_height, stairs_rise, stairs_tread, relief;
  std::optional<int> stairs_steps;
  std::string course;
};

/// Validates the terrain sizes alone, so that an error names where the size came from.
void validate_terrain(const experiment::RunConfig& c, const std::string& where) {
  sim::TerrainParams t = c.world.terrain;
  t.kind = c.scenario;
  t.validate(where + ".world.terrain");
}

/// Sets one terrain size from its option; a bad value is reported under the option's name.
template <class T, class Set>
void apply_size(experiment::RunConfig& c, const std::optional<T>& value, const char* option,
                Set set) {
  if (!value) return;
  set(c.world.terrain, *value);
  validate_terrain(c, fmt::format("{}: run", option));
}

void apply_terrain_options(const RunOptionsCli& o, experiment::RunConfig& c) {
  using T = sim::TerrainParams;
  apply_size(c, o.gap_width, "--gap-width", [](T& t, double v) { t.gap_width_m = v; });
  apply_size(c, o.gap_depth, "--gap-depth", [](T& t, double v) { t.gap_floor_depth_m = v; });
  apply_size(c, o.obstacle_height, "--obstacle-height",
             [](T& t, double v) { t.obstacle_height_m = v; });
  apply_size(c, o.stairs_steps, "--stairs-steps", [](T& t, int v) { t.stairs_steps = v; });
  apply_size(c, o.stairs_rise, "--stairs-rise", [](T& t, double v) { t.stairs_rise_m = v; });
  apply_size(c, o.stairs_tread, "--stairs-tread", [](T& t, double v) { t.stairs_tread_m = v; });
  apply_size(c, o.relief, "--relief", [](T& t, double v) { t.uneven_relief_m = v; });
}

/// --ablation NAME and its older spellings (--no-adaptation, --ablate, --forward-model).
void apply_ablation_options(const RunOptionsCli& o, experiment::RunConfig& c) {
  using control::AblationPreset;
  for (const auto& name : o.ablation)
    control::apply(control::parse_ablation_preset(name, "--ablation"), c.agent);
  if (o.no_adaptation) control::apply(AblationPreset::PureCpg, c.agent);
  for (const auto& a : o.ablate) {
    if (a == "reflexes") {
      control::apply(AblationPreset::NoReflexes, c.agent);
    } else if (a == "backbone") {
      control::apply(AblationPreset::NoBackbone, c.agent);
    } else {
      throw InputError(fmt::format(
          "--ablate {}: unknown ablation; valid: reflexes, backbone (or --ablation NAME with "
          "NAME one of {})",
          a, control::ablation_preset_list()));
    }
  }
  if (o.forward_model == "template") {
    control::apply(AblationPreset::Template, c.agent);
  } else if (o.forward_model == "reservoir") {
    c.agent.forward_model.predictor = control::Predictor::Reservoir;
  } else if (!o.forward_model.empty()) {
    throw InputError(
        fmt::format("--forward-model {}: valid: reservoir, template", o.forward_model));
  }
}

experiment::RunConfig build_config(const RunOptionsCli& o) {
  experiment::RunConfig c;
  if (!o.config.empty()) experiment::load_run_config(o.config, c);
  if (!o.scenario.empty()) c.scenario = sim::parse_terrain(o.scenario);
  if (!o.course.empty()) {
    c.world.terrain.course = o.course;
    validate_terrain(c, "--course: run");
  }
  validate_terrain(c, o.config.empty() ? "run" : o.config);
  if (!o.gait.empty()) c.gait = o.gait;
  if (o.steps) c.steps = *o.steps;
  if (o.seed) c.seed = *o.seed;
  if (o.learn) c.learn_online = true;
  if (o.gate) c.agent.gate.enabled = true;
  if (!o.weights.empty()) c.weights = o.weights;
  c.world.changes.insert(c.world.changes.end(), o.changes.begin(), o.changes.end());
  apply_ablation_options(o, c);
  apply_terrain_options(o, c);
  c.validate(o.config.empty() ? "run" : o.config);
  return c;
}

void print_human(const experiment::RunResult& r, const std::filesystem::path& dir) {
  const auto& s = r.summary;
  fmt::print("{} / {} / seed {}: {} steps ({:.1f} s simulated, {:.0f}x real time), status {}\n",
             s["scenario"].get<std::string>(), s["gait"].get<std::string>(),
             s["seed"].get<long long>(), r.steps_done, r.sim_time_s,
             s["realtime_factor"].get<double>(), r.status);
  fmt::print(
      "  distance {:.3f} m, drift {:.3f} m, heading change {:.1f} deg, max roll {:.1f} / "
      "pitch {:.1f} deg, flipped {}\n",
      r.metrics.distance_m, r.metrics.lateral_drift_m, r.metrics.heading_change_deg,
      r.metrics.max_roll_deg, r.metrics.max_pitch_deg, r.flipped);
  fmt::print("  success {}\n", r.success ? (*r.success ? "yes" : "no") : "n/a (flat)");
  if (!r.error.empty()) fmt::print("  error: {}\n", r.error);
  if (s.contains("changes")) {
    for (const auto& ch : s["changes"]) fmt::print("  change: {}\n", ch["what"].get<std::string>());
  }
  fmt::print("  wrote {}/{{config.yaml, series.csv, summary.json}}\n", dir.string());
}

void run(const RunOptionsCli& o) {
  const experiment::RunConfig config = build_config(o);
  experiment::RunFolder folder(
      o.out.empty() ? experiment::default_run_folder(config) : std::filesystem::path(o.out), config,
      o.overwrite);
  const std::filesystem::path& dir = folder.path();
  const FolderLock lock(dir, "--out " + dir.string());  // one live writer per run folder
  std::vector<experiment::SnapshotRequest> snaps;
  for (const auto& s : o.snapshots) {
    snaps.push_back(experiment::parse_snapshot(s));
    if (snaps.back().step > config.resolved_steps()) {
      throw InputError(fmt::format("--snapshot {}: step {} is after the last step {}", s,
                                   snaps.back().step, config.resolved_steps()));
    }
  }
  std::optional<std::filesystem::path> video;
  if (!o.video.empty()) {
    render::require_ffmpeg();
    require_writable(o.video);
    video = o.video;
  }
  experiment::RecorderParams params;
  params.camera = render::camera_preset(o.view, "--view");
  std::unique_ptr<experiment::Recorder> recorder;
  if (video || !snaps.empty()) {
    recorder = std::make_unique<experiment::Recorder>(params, video, snaps);
  }
  experiment::RunOptions options;
  options.progress = true;
  // A scenario is over when its goal is reached or the robot has flipped (it cannot succeed
  // any more); --keep-going walks on to the time limit.
  options.stop_on_success = !o.keep_going;
  options.stop_on_flip = !o.keep_going;
  options.observer = recorder.get();
  experiment::warn_on_weights_mismatch(config.weights, config.world.sensors, config.agent);
  const experiment::RunResult result = experiment::run_scenario(config, options);
  experiment::write_run_outputs(dir, config, result);
  folder.keep();
  if (o.json) {
    std::cout << result.summary.dump(2) << "\n";
  } else {
    print_human(result, dir);
  }
  set_exit_code(experiment::run_exit_code(result));
}

Registration reg{[](CLI::App& app) {
  auto o = std::make_shared<RunOptionsCli>();
  auto* sub =
      app.add_subcommand("run", "Run one scenario (flat, gap, obstacle, stairs, uneven) in MuJoCo");
  sub->add_option(
      "--scenario", o->scenario,
      "flat | gap | obstacle | stairs | uneven | course (default: flat, or the config's)");
  sub->add_option("--gait", o->gait,
                  "wave | tetrapod | caterpillar | tripod | auto (the behaviour selector, "
                  "docs/course.md) (default: the scenario's, docs/model.md §6)");
  sub->add_option("--steps", o->steps, "control steps (default: the scenario's time limit)")
      ->check(CLI::Range(1LL, 10'000'000LL));
  sub->add_option("--seed", o->seed, "run seed: start pose, sensor noise, height field")
      ->check(CLI::Range(0LL, 9'000'000'000'000'000'000LL));
  sub->add_option("--config", o->config, "YAML config (see configs/run.yaml)");
  sub->add_option("--weights", o->weights, "trained forward models (from 'neurohex train')");
  sub->add_option("--ablation", o->ablation,
                  "switch parts off by name (repeatable): " + control::ablation_preset_list() +
                      " (docs/model.md §7)");
  sub->add_flag("--no-adaptation", o->no_adaptation, "= --ablation pure_cpg");
  sub->add_flag("--learn", o->learn,
                "forward models learn online during the run (fresh reservoirs from --seed, or on "
                "from --weights)");
  sub->add_flag("--gate", o->gate,
                "with --learn: each leg learns only while the novelty gate is open "
                "(docs/adaptation.md)");
  sub->add_option("--change", o->changes,
                  "body/sensor/ground change KIND:ARGS[@T] (repeatable; docs/adaptation.md)");
  sub->add_option("--ablate", o->ablate,
                  "reflexes | backbone (repeatable): = --ablation no_reflexes | no_backbone");
  sub->add_option("--forward-model", o->forward_model,
                  "reservoir (default) | template (the CPG's stance flag with a fixed lag; = "
                  "--ablation template)");
  sub->add_option(
      "--out", o->out,
      "output folder (default: runs/<scenario>-<gait>-<ablation>[-learn]-seed<S>[-<hash "
      "of other changes>])");
  sub->add_flag("--overwrite", o->overwrite,
                "empty the output folder first when it holds another run (default: refuse)");
  sub->add_option("--video", o->video, "render an MP4 video (needs ffmpeg)");
  sub->add_option("--snapshot", o->snapshots, "save the frame of STEP as PNG: STEP:FILE.png")
      ->take_all();
  sub->add_option("--view", o->view,
                  "camera of --video/--snapshot: three_quarter | side | front | top")
      ->capture_default_str();
  sub->add_flag("--json", o->json, "print summary.json to stdout");
  sub->add_flag("--keep-going", o->keep_going,
                "walk on to the time limit after success or a flip (default: stop there)");
  sub->add_option("--gap-width", o->gap_width, "gap width in m, [0, 1] (default 0.15)");
  sub->add_option("--gap-depth", o->gap_depth,
                  "depth of the floor below the platform tops in m, (0, 20] (default 0.3: a "
                  "drop; the authors' trench: 0.11)");
  sub->add_option("--obstacle-height", o->obstacle_height,
                  "obstacle height in m, (0, 0.5] (default 0.15)");
  sub->add_option("--stairs-steps", o->stairs_steps, "number of steps, 1…20 (default 4)");
  sub->add_option("--stairs-rise", o->stairs_rise, "rise per step in m, (0, 0.3] (default 0.06)");
  sub->add_option("--stairs-tread", o->stairs_tread, "tread in m (default 0.25)");
  sub->add_option("--relief", o->relief, "uneven relief ± m, [0, 0.2] (default 0.03)");
  sub->add_option("--course", o->course,
                  "--scenario course only: a preset (mixed, hills) or a course YAML file");
  sub->callback([o] { run(*o); });
}};

}  // namespace
}  // namespace neurohex::cli
