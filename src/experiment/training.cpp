#include "neurohex/experiment/training.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "neurohex/control/weights_file.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"
#include "neurohex/experiment/adaptive_agent.hpp"
#include "neurohex/experiment/episode.hpp"
#include "neurohex/experiment/progress.hpp"
#include "neurohex/experiment/weights_sensor_check.hpp"

namespace neurohex::experiment {

namespace {
constexpr std::array<std::pair<TrainProtocol, std::string_view>, 2> kProtocolNames = {
    {{TrainProtocol::Gated, "gated"}, {TrainProtocol::Paper, "paper"}}};

using Snapshot = std::array<Eigen::MatrixXd, kLegCount>;

/// The robot and its controller walking flat ground, through one Episode.
struct Walk {
  std::shared_ptr<control::Controller> controller;
  AdaptiveAgent agent;
  Episode episode;
  long step = 0;  ///< control steps since training started

  Walk(const sim::WorldParams& world, const control::Controller& c)
      : controller(std::make_shared<control::Controller>(c)),
        agent(controller, 0),
        episode(world, &agent, kUnusedContactThreshold) {}

  template <class OnStep>
  void steps(long n, OnStep&& on_step) {
    for (long i = 0; i < n; ++i) {
      episode.step();
      ++step;
      on_step();
    }
  }
  void steps(long n) {
    steps(n, [] {});
  }
  /// Puts the robot back at rest (a new start drawn from `seed`) with the controller restarted
  /// in `gait` (Controller::reset: the forward models' weights are kept): the state a run
  /// starts from.
  void restart(cpg::Gait gait, std::uint64_t seed) {
    controller->set_gait(gait);
    episode.reset(seed);
  }

  /// The contact agreement is not used in training; any threshold will do.
  static constexpr double kUnusedContactThreshold = 0.5;
};

void log_weights(WeightLog& log, const control::Controller& c, long step, cpg::Gait gait) {
  const auto& w = c.models()[leg_index(Leg::R1)].readout();
  for (Eigen::Index j = 0; j < w.rows(); ++j) {
    WeightSample& s = log.samples.emplace_back(WeightSample{step, gait, static_cast<int>(j), {}});
    for (Eigen::Index k = 0; k < w.cols(); ++k) s.w.push_back(w(j, k));
  }
}

std::array<double, kLegCount> evaluate(Walk& walk, const TrainConfig& config, cpg::Gait gait) {
  walk.controller->set_gait(gait);
  walk.steps(config.transition_steps);
  std::array<PredictionStats, kLegCount> stats{};
  walk.steps(config.eval_steps, [&] {
    const auto& t = walk.controller->telemetry();
    for (std::size_t i = 0; i < kLegCount; ++i)
      stats[i].add(t.legs[i].fm.target, t.legs[i].fm.prediction);
  });
  std::array<double, kLegCount> out{};
  for (std::size_t i = 0; i < kLegCount; ++i) out[i] = stats[i].nrmse();
  return out;
}

/// Paper protocol: fold the per-gait snapshots into a gated readout (row g = Σ_j W^(g)[j]).
control::LegNetworks fold_paper_readouts(const control::Controller& c,
                                         const std::vector<Snapshot>& snapshots) {
  control::Controller folded = c;
  Snapshot w = folded.readouts();
  for (std::size_t i = 0; i < kLegCount; ++i) {
    for (std::size_t g = 0; g < snapshots.size(); ++g) {
      w[i].row(static_cast<Eigen::Index>(g)) = snapshots[g][i].colwise().sum();
    }
  }
  folded.set_readouts(w);
  auto nets = folded.networks();
  for (auto& net : nets) {
    auto params = net.params();
    params.readout.mode = reservoir::ReadoutMode::Gated;
    net = reservoir::Esn(params, net.reservoir(), net.readout(), net.seed());
  }
  return nets;
}

nlohmann::json nrmse_json(const std::vector<std::array<double, kLegCount>>& table) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t g = 0; g < table.size(); ++g) {
    nlohmann::json legs = nlohmann::json::object();
    for (const Leg leg : kAllLegs) {
      const double v = table[g][static_cast<std::size_t>(leg_index(leg))];
      legs[std::string(leg_name(leg))] =
          std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    }
    out[std::string(cpg::gait_name(control::kTrainedGaits[g]))] = legs;
  }
  return out;
}
nlohmann::json trained_gait_names() {
  nlohmann::json names = nlohmann::json::array();
  for (const auto g : control::kTrainedGaits) names.push_back(std::string(cpg::gait_name(g)));
  return names;
}

void remove_old_weights(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
  if (ec) {
    throw InputError(
        fmt::format("{}: cannot replace the old weights file: {}", path.string(), ec.message()));
  }
}
}  // namespace

std::span<const std::pair<TrainProtocol, std::string_view>> enum_names(TrainProtocol) {
  return kProtocolNames;
}

void TrainConfig::validate(std::string_view where) const {
  require_at_least(where, "steps_per_gait", steps_per_gait, 1);
  require_at_least(where, "eval_steps", eval_steps, 1);
  require_at_least(where, "transition_steps", transition_steps, 0);
  require_at_least(where, "weight_log_every", weight_log_every, 1);
  require_at_least(where, "seed", seed, 0);
  const std::string w(where);
  world.validate(w + ".world");
  controller.validate(w + ".controller");
}

TrainResult train_forward_models(const TrainConfig& config, bool progress) {
  config.validate("train");
  const auto t0 = std::chrono::steady_clock::now();
  sim::WorldParams wp = config.world;
  wp.terrain.kind = sim::TerrainKind::Flat;
  control::ControllerParams cp = config.controller;
  cp.ablation.adaptation = false;  // the pure CPG walks while the models learn
  cp.forward_model.esn.readout.mode = config.protocol == TrainProtocol::Paper
                                          ? reservoir::ReadoutMode::PaperSum
                                          : reservoir::ReadoutMode::Gated;
  const auto seed = static_cast<std::uint64_t>(config.seed);
  Walk walk(wp, control::Controller(cp, control::kTrainedGaits[0], seed));
  walk.episode.reset(seed);
  TrainResult result;
  result.weight_log.size = static_cast<int>(walk.controller->models()[0].readout().cols());
  const long total = static_cast<long>(control::kTrainedGaits.size()) *
                     (config.steps_per_gait + 2 * config.transition_steps + config.eval_steps);
  ProgressBar bar("train", total, progress);
  std::vector<Snapshot> snapshots;
  std::uint64_t block = 0;
  const auto start_block = [&](cpg::Gait gait) {
    if (config.restart_each_gait && block > 0) walk.restart(gait, seed + block);
    ++block;
  };
  for (const auto gait : control::kTrainedGaits) {
    start_block(gait);
    walk.controller->set_gait(gait);
    walk.controller->set_learning(false);
    walk.steps(config.transition_steps, [&] { bar.update(walk.step); });
    walk.controller->set_learning(true);
    walk.steps(config.steps_per_gait, [&] {
      bar.update(walk.step);
      if (walk.step % config.weight_log_every == 0)
        log_weights(result.weight_log, *walk.controller, walk.step, gait);
    });
    snapshots.push_back(walk.controller->readouts());
  }
  walk.controller->set_learning(false);
  const auto measure = [&](cpg::Gait gait) {
    start_block(gait);
    return evaluate(walk, config, gait);
  };
  if (config.protocol == TrainProtocol::Paper) {
    for (const auto gait : control::kTrainedGaits) result.nrmse_unrecalled.push_back(measure(gait));
    const Snapshot final_readout = walk.controller->readouts();
    for (std::size_t g = 0; g < snapshots.size(); ++g) {
      walk.controller->set_readouts(snapshots[g]);  // recall the stored weights of this gait
      result.nrmse.push_back(measure(control::kTrainedGaits[g]));
    }
    walk.controller->set_readouts(final_readout);
    auto folded = fold_paper_readouts(*walk.controller, snapshots);
    cp.forward_model.esn.readout.mode = reservoir::ReadoutMode::Gated;
    result.controller = std::make_unique<control::Controller>(
        cp, control::kTrainedGaits[0],
        control::forward_models(cp.forward_model, std::move(folded)));
  } else {
    for (const auto gait : control::kTrainedGaits) result.nrmse.push_back(measure(gait));
    result.controller = std::make_unique<control::Controller>(*walk.controller);
  }
  bar.finish();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.log = {
      {"protocol", std::string(kProtocolNames[config.protocol == TrainProtocol::Paper].second)},
      {"seed", config.seed},
      {"steps_per_gait", config.steps_per_gait},
      {"eval_steps", config.eval_steps},
      {"transition_steps", config.transition_steps},
      {"restart_each_gait", config.restart_each_gait},
      {kFootForceMeanKey, config.world.sensors.foot_force_mean},
      {"gaits", trained_gait_names()},
      {"nrmse", nrmse_json(result.nrmse)},
      {"wall_time_s", result.wall_time_s},
      {"sim_steps", walk.step}};
  if (!result.nrmse_unrecalled.empty())
    result.log["nrmse_unrecalled"] = nrmse_json(result.nrmse_unrecalled);
  return result;
}

void write_training_outputs(const std::filesystem::path& path, const TrainConfig& config,
                            const TrainResult& result) {
  nlohmann::json meta = result.log;
  meta["controller_yaml"] = YAML::Dump(params_to_yaml(config.controller));
  // The weights file is the commit mark of the set: the old one goes first, the new one is
  // written last, so a weights file next to its .log.json and .weights.csv always belongs to
  // them, and a training killed before the end leaves no weights file a run would accept.
  remove_old_weights(path);
  write_file_atomically(path.string() + ".log.json", result.log.dump(2) + "\n");
  write_file_atomically(path.string() + ".weights.csv", weight_log_csv(result.weight_log));
  control::save_weights(path, result.controller->network_ptrs(), meta.dump());
}

}  // namespace neurohex::experiment
