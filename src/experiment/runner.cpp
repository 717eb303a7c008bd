#include "neurohex/experiment/runner.hpp"

#include <fmt/format.h>

#include <chrono>
#include <ctime>

#include "neurohex/control/weights_file.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/adaptive_agent.hpp"
#include "neurohex/experiment/course.hpp"
#include "neurohex/experiment/course_agents.hpp"
#include "neurohex/experiment/episode.hpp"
#include "neurohex/experiment/progress.hpp"
#include "neurohex/experiment/series_log.hpp"
#include "neurohex/experiment/summary.hpp"

namespace neurohex::experiment {

namespace {

using Json = nlohmann::json;

Json terrain_json(const RunConfig& c, const sim::TerrainLayout& l) {
  const sim::TerrainParams& t = c.world.terrain;
  Json j{{"feature_start_x_m", l.feature_start_x_m},
         {"feature_end_x_m", l.feature_end_x_m},
         {"top_z_m", l.top_z_m},
         {"success_margin_m", l.success_margin_m},
         {"time_limit_s", l.time_limit_s},
         {"feature_width_m", t.feature_width_m}};
  switch (c.scenario) {
    case sim::TerrainKind::Flat:
      break;
    case sim::TerrainKind::Gap:
      j["gap_width_m"] = t.gap_width_m;
      j["gap_floor_depth_m"] = t.gap_floor_depth_m;
      break;
    case sim::TerrainKind::Obstacle:
      j["obstacle_height_m"] = t.obstacle_height_m;
      j["obstacle_depth_m"] = t.obstacle_depth_m;
      break;
    case sim::TerrainKind::Stairs:
      j["stairs_steps"] = t.stairs_steps;
      j["stairs_rise_m"] = t.stairs_rise_m;
      j["stairs_tread_m"] = t.stairs_tread_m;
      j["stairs_landing_m"] = t.stairs_landing_m;
      break;
    case sim::TerrainKind::Uneven:
      j["relief_m"] = t.uneven_relief_m;
      j["patch_length_m"] = t.uneven_length_m;
      j["cell_m"] = t.uneven_cell_m;
      break;
    case sim::TerrainKind::Course:
      j["course"] = t.course;  // the sections: course_summary (experiment/course.hpp)
      break;
  }
  return j;
}

/// Every change in force (sim/changes.hpp), as written and in words.
Json changes_json(const RunConfig& c) {
  Json out = Json::array();
  for (const auto& ch : sim::parse_changes(c.world.changes, c.world.robot, c.scenario, "changes")) {
    out.push_back({{"spec", ch.spec}, {"onset_s", ch.onset_s}, {"what", sim::describe(ch)}});
  }
  return out;
}

Json summary_json(const RunConfig& c, const RunResult& r) {
  const WalkMetrics& m = r.metrics;
  const sim::RobotParams& robot = c.world.robot;
  Json j;
  j["scenario"] = std::string(sim::terrain_name(c.scenario));
  j["gait"] = std::string(cpg::gait_name(c.resolved_gait()));
  j["seed"] = c.seed;
  j["adaptation"] = c.agent.ablation.adaptation;
  j["ablation"] = ablation_name(c.agent);
  j["weights"] = c.weights.empty() ? Json(nullptr) : Json(c.weights);
  j["status"] = r.status;
  j["error"] = r.error.empty() ? Json(nullptr) : Json(r.error);
  j["steps_requested"] = c.resolved_steps();
  j["wall_time_s"] = r.wall_time_s;
  j["realtime_factor"] = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  j["cpu_time_s"] = r.cpu_time_s;
  j["cpu_realtime_factor"] = r.cpu_time_s > 0 ? r.sim_time_s / r.cpu_time_s : 0.0;
  // steps, sim_time_s, the walk metrics and the verdict: the list the Python Env's info
  // shares (summary.hpp)
  add_outcome_fields({r.steps_done, r.sim_time_s, m, r.flipped, r.success, r.success_time_s}, j);
  j["rear_com_final"] = {{"x_m", m.rear_com_final_m[0]}, {"z_m", m.rear_com_final_m[2]}};
  j["start"] = {{"x_m", r.start.x_m},
                {"y_m", r.start.y_m},
                {"heading_deg", r.start.heading_deg},
                {"distance_m", r.start.distance_m}};
  j["terrain"] = terrain_json(c, r.layout);
  if (!c.world.changes.empty()) j["changes"] = changes_json(c);
  j["robot"] = {{"mass_kg", r.mass_kg},
                {"leg_torque_limit_nm", robot.leg_torque_limit_nm},
                {"bj_torque_limit_nm", robot.bj_torque_limit_nm},
                {"max_joint_speed_rad_s", robot.max_joint_speed_rad_s},
                {"foot_friction", robot.foot_friction},
                {"timestep_s", robot.timestep_s()}};
  j["contact_agreement"] = {{"threshold", c.contact_threshold},
                            {"best_lag_steps", r.agreement.best_lag_steps},
                            {"best_fraction", r.agreement.best_fraction},
                            {"zero_lag_fraction", r.agreement.zero_lag_fraction},
                            {"fraction_by_lag", r.agreement.fraction_by_lag}};
  return j;
}

}  // namespace

std::unique_ptr<Agent> make_agent(const RunConfig& config) {
  if (config.gait == kAutoGait) return make_auto_agent(config);  // course_agents.hpp
  const cpg::Gait gait = config.resolved_gait();
  if (!config.agent.ablation.adaptation && config.weights.empty() && !config.learn_online) {
    CpgAgentParams p;  // the pure CPG; with weights the forward models also run (fm_nrmse)
    p.gait = gait;
    p.cpg = config.agent.cpg;
    return std::make_unique<CpgAgent>(p);
  }
  std::unique_ptr<control::Controller> controller;
  if (config.weights.empty()) {
    controller = std::make_unique<control::Controller>(config.agent, gait,
                                                       static_cast<std::uint64_t>(config.seed));
  } else {
    controller = std::make_unique<control::Controller>(
        config.agent, gait,
        control::forward_models(config.agent.forward_model, control::load_weights(config.weights)));
  }
  controller->set_learning(config.learn_online);
  return std::make_unique<AdaptiveAgent>(std::move(controller),
                                         config.agent.integrator.warmup_steps);
}

RunResult run_scenario(const RunConfig& config, const RunOptions& options) {
  config.validate("run");
  auto agent = make_agent(config);
  return run_scenario(config, *agent, options);
}

RunResult run_scenario(const RunConfig& config, Agent& agent, const RunOptions& options) {
  config.validate("run");
  sim::WorldParams wp = config.world;
  wp.terrain.kind = config.scenario;
  const long steps = static_cast<long>(config.resolved_steps());
  Episode episode(wp, &agent, config.contact_threshold, steps);
  sim::World& world = episode.world();
  const auto seed = static_cast<std::uint64_t>(config.seed);

  RunResult r;
  r.layout = world.layout();
  r.mass_kg = world.mass_kg();
  CourseSummary course(config);  // section pass times; nothing for other scenarios
  SeriesLog log(options.record_series ? steps : 0, &agent);
  ProgressBar bar(fmt::format("{} {}", sim::terrain_name(config.scenario),
                              cpg::gait_name(config.resolved_gait())),
                  steps, options.progress);
  // Timing covers the control loop (not the model build and the settling in reset).
  auto t0 = std::chrono::steady_clock::now();
  std::clock_t cpu0 = std::clock();
  try {
    episode.reset(seed);
    t0 = std::chrono::steady_clock::now();
    cpu0 = std::clock();
    r.start = world.start();
    if (options.observer) options.observer->on_step(world, 0);
    for (long t = 1; t <= steps; ++t) {
      const EpisodeStep& s = episode.step();
      course.observe(s.pose, episode.frame().time_s);
      if (options.record_series) {
        log.add({t, s.command, episode.frame(), s.report.stance, s.pose, s.report.steering},
                &agent);
      }
      if (options.observer) options.observer->on_step(world, t);
      r.steps_done = t;
      r.metrics = episode.metrics();
      bar.update(t);
      if (options.stop_on_success && episode.judge().success().value_or(false)) break;
      if (options.stop_on_flip && episode.judge().flipped()) break;
    }
  } catch (const sim::SimulationError& e) {
    r.status = "unstable";
    r.error = e.what();
  }
  bar.finish();
  if (options.observer) options.observer->finish();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_time_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  r.sim_time_s = static_cast<double>(r.steps_done) * kControlStepS;
  const sim::SuccessJudge& judge = episode.judge();
  r.flipped = judge.flipped();
  r.success = judge.success();
  if (r.status != "ok" && r.success) r.success = false;
  r.success_time_s = judge.reached_at_s();
  r.agreement = episode.agreement(options.agreement_max_lag, options.agreement_skip_steps);
  r.series_csv = log.text();
  r.series = log.series();
  r.summary = summary_json(config, r);
  course.add_summary(r.summary);
  agent.add_summary(r.summary);
  if (options.observer) options.observer->add_summary(r.summary);
  return r;
}

void write_run_outputs(const std::filesystem::path& dir, const RunConfig& config,
                       const RunResult& result) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw InputError(fmt::format("cannot create output folder {}: {}", dir.string(), ec.message()));
  // summary.json marks the set complete: an older one goes first and the new one is written
  // last, so a folder with a summary.json never mixes files of two runs.
  std::filesystem::remove(dir / "summary.json", ec);
  if (ec)
    throw InputError(fmt::format("{}: cannot replace the old summary: {}",
                                 (dir / "summary.json").string(), ec.message()));
  write_file_atomically(dir / "config.yaml", resolved_config_yaml(config));
  write_file_atomically(dir / "series.csv", result.series_csv);
  write_file_atomically(dir / "summary.json", result.summary.dump(2) + "\n");
}

int run_exit_code(const RunResult& result) {
  if (result.status != "ok") return kExitFailed;
  if (result.success.has_value() && !*result.success) return kExitFailed;
  return kExitOk;
}

}  // namespace neurohex::experiment
