/// `neurohex fm`: the reservoir forward model on a user's own time series.
///   neurohex fm eval --input FILE --target FILE [--train-fraction 0.8] [--seeds K] [--seed S]
///                    [--config FILE] [--save MODEL] [--json]
///   neurohex fm predict --model MODEL --input FILE [--out FILE]
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/core/validate.hpp"
#include "neurohex/experiment/run_config.hpp"
#include "neurohex/reservoir/evaluate.hpp"
#include "neurohex/reservoir/model_file.hpp"

namespace neurohex::cli {
namespace {

using reservoir::EsnParams;

struct EvalOptions {
  std::string input;
  std::string target;
  double train_fraction = 0.8;
  int seeds = 1;
  long long seed = 1;
  std::string config;
  std::string save;
  bool json = false;
};

struct PredictOptions {
  std::string model;
  std::string input;
  std::string out;
};

constexpr int kMaxSeeds = 100000;

/// True when the file is the old layout of fm eval --config: EsnParams at the top.
bool is_bare_esn_layout(const YAML::Node& root) {
  if (!root.IsMap()) return false;
  EsnParams probe;
  bool bare = false;
  auto check = [&root, &bare](std::string_view key, auto&) {
    if (root[std::string(key)]) bare = true;
  };
  probe.visit_fields(check);
  return bare;
}

/// The reservoir of `--config FILE`: the run config's agent.forward_model.esn (the robot's
/// forward model and its defaults). The old layout (EsnParams at the top, on the library's
/// defaults) still works, with a note naming the section that replaces it. Without a file:
/// the library's defaults (reservoir/params.hpp, the paper's Table I).
EsnParams load_config(const std::string& path) {
  EsnParams params;
  if (!path.empty()) {
    const YAML::Node root = load_yaml_file(path);
    if (is_bare_esn_layout(root)) {
      fmt::print(stderr,
                 "note: {}: reservoir/ip/rls/readout at the top is the old layout of fm eval "
                 "--config; the run config's section is agent.forward_model.esn (which starts "
                 "from the robot's forward model, leak 0.3)\n",
                 path);
      load_params(root, path, params);
    } else {
      experiment::RunConfig run;
      experiment::load_run_config(path, run);
      params = run.agent.forward_model.esn;
    }
  }
  params.validate(path.empty() ? "defaults" : path);
  return params;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

void run_eval(const EvalOptions& o) {
  require_in("fm eval", "--train-fraction", o.train_fraction, 0.0, 1.0, Bounds::Open);
  require_in("fm eval", "--seeds", o.seeds, 1, kMaxSeeds);
  const EsnParams params = load_config(o.config);
  if (!o.save.empty()) require_writable(o.save);
  const auto input = read_series(o.input);
  const auto target = read_series(o.target);
  if (input.size() != target.size()) {
    throw InputError(fmt::format("{} has {} lines but {} has {}; they must be equally long",
                                 o.input, input.size(), o.target, target.size()));
  }
  std::vector<double> scores;
  double total_us = 0.0;
  for (int i = 0; i < o.seeds; ++i) {
    const auto seed = static_cast<std::uint64_t>(o.seed) + static_cast<std::uint64_t>(i);
    std::optional<reservoir::Esn> model;
    const auto r = reservoir::evaluate_split(params, seed, input, target, o.train_fraction,
                                             i == 0 && !o.save.empty() ? &model : nullptr);
    scores.push_back(r.nrmse);
    total_us += r.us_per_step;
    if (model) reservoir::save_model(o.save, *model);
    if (!o.json) fmt::print("seed {}: NRMSE {:.4f}\n", seed, r.nrmse);
  }
  const double median = quantile(scores, 0.5);
  const double worst = *std::max_element(scores.begin(), scores.end());
  const double us = total_us / static_cast<double>(scores.size());
  if (o.json) {
    nlohmann::json out = {{"input", o.input},
                          {"target", o.target},
                          {"train_fraction", o.train_fraction},
                          {"seed", o.seed},
                          {"seeds", o.seeds},
                          {"nrmse", scores},
                          {"median_nrmse", median},
                          {"p90_nrmse", quantile(scores, 0.9)},
                          {"max_nrmse", worst},
                          {"us_per_step", us}};
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print("median NRMSE {:.4f}, worst {:.4f}, {:.2f} us per online step\n", median, worst, us);
  }
  if (!o.save.empty() && !o.json) fmt::print("model of seed {} saved to {}\n", o.seed, o.save);
}

void run_predict(const PredictOptions& o) {
  if (!o.out.empty()) require_writable(o.out);
  auto model = reservoir::load_model(o.model);
  if (model.inputs() != 1) {
    throw InputError(
        fmt::format("{}: the model has {} inputs; fm predict feeds 1", o.model, model.inputs()));
  }
  const auto input = read_series(o.input);
  model.set_learning(false);
  const auto predictions = reservoir::predict_series(model, input);
  if (o.out.empty()) {
    std::string text;
    for (const double p : predictions) text += fmt::format("{:.17g}\n", p);
    fmt::print("{}", text);
  } else {
    write_series(o.out, predictions);
  }
}

void add_eval(CLI::App& fm) {
  auto o = std::make_shared<EvalOptions>();
  auto* sub = fm.add_subcommand(
      "eval", "Train online on the first part of a series, freeze, score the rest (NRMSE)");
  sub->add_option("--input", o->input, "Input series, one number per line")->required();
  sub->add_option("--target", o->target, "Target series, same length")->required();
  sub->add_option("--train-fraction", o->train_fraction, "Share used for training, in (0, 1)")
      ->capture_default_str();
  sub->add_option("--seeds", o->seeds, "Number of seeds S, S+1, ..., S+K-1")->capture_default_str();
  sub->add_option("--seed", o->seed, "First seed, ≥ 0")
      ->check(CLI::Range(0LL, 9'000'000'000'000'000'000LL))
      ->capture_default_str();
  sub->add_option("--config", o->config,
                  "run config (YAML, as for run): its agent.forward_model.esn section (the old "
                  "layout, reservoir/ip/rls/readout at the top, still works)");
  sub->add_option("--save", o->save, "Write the trained model of the first seed (JSON)");
  sub->add_flag("--json", o->json, "Print one JSON object");
  sub->callback([o] {
    run_eval(*o);
    set_exit_code(kExitOk);
  });
}

void add_predict(CLI::App& fm) {
  auto o = std::make_shared<PredictOptions>();
  auto* sub = fm.add_subcommand("predict", "Run a saved model (frozen) over an input series");
  sub->add_option("--model", o->model, "Model file written by fm eval --save")->required();
  sub->add_option("--input", o->input, "Input series, one number per line")->required();
  sub->add_option("--out", o->out, "Output file (default: standard output)");
  sub->callback([o] {
    run_predict(*o);
    set_exit_code(kExitOk);
  });
}

const Registration reg{[](CLI::App& app) {
  auto* fm = app.add_subcommand("fm", "Reservoir forward model on your own time series");
  fm->require_subcommand(1);
  add_eval(*fm);
  add_predict(*fm);
}};

}  // namespace
}  // namespace neurohex::cli
