/// `neurohex fm`: the reservoir forward model on a user's own time series.
///   neurohex fm eval --input FILE --target FILE [--train-fraction 0.8] [--seeds K] [--seed S]
///                    [--config FILE] [--save MODEL] [--json]
///   neurohex fm predict --model MODEL --input FILE [--out FILE]
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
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
  double train_fraction = reservoir::kDefaultTrainFraction;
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

/// Rows of numbers, one row per line (columns separated by spaces, tabs or commas).
using Table = std::vector<std::vector<double>>;

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (const char ch : line + " ") {
    if (ch == ' ' || ch == '\t' || ch == ',' || ch == '\r') {
      if (!field.empty()) fields.push_back(field);
      field.clear();
    } else {
      field += ch;
    }
  }
  return fields;
}

/// Longest first line column_count() reads (a file of one huge line is read_series' to refuse).
constexpr std::size_t kMaxProbeBytes = 1 << 20;

/// Columns in the first non-empty line of `path`; 1 for anything read_series must judge (not a
/// regular file, unreadable, no line end within kMaxProbeBytes).
std::size_t column_count(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return 1;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (char ch = 0; line.size() < kMaxProbeBytes && in.get(ch);) {
    if (ch != '\n') {
      line += ch;
      continue;
    }
    const auto fields = split_fields(line);
    if (!fields.empty()) return fields.size();
    line.clear();
  }
  const auto fields = split_fields(line);
  return fields.empty() || line.size() >= kMaxProbeBytes ? 1 : fields.size();
}

double parse_number(const std::string& path, std::size_t line_no, const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw InputError(fmt::format("{}:{}: not a finite number: '{}'", path, line_no, text));
}

/// A file of one or more columns; every line must have the same number of columns.
Table read_table(const std::string& path) {
  if (column_count(path) == 1) {
    Table t;
    for (const double v : read_series(path)) t.push_back({v});
    return t;
  }
  std::ifstream in(path);
  Table t;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    const auto fields = split_fields(line);
    if (fields.empty()) continue;
    if (!t.empty() && fields.size() != t.front().size())
      throw InputError(fmt::format("{}:{}: {} columns, but the first line has {}", path, n,
                                   fields.size(), t.front().size()));
    std::vector<double> row;
    for (const auto& f : fields) row.push_back(parse_number(path, n, f));
    t.push_back(std::move(row));
  }
  if (t.empty()) throw InputError(path + ": no numbers");
  return t;
}

std::vector<double> column(const Table& t, std::size_t j) {
  std::vector<double> c;
  for (const auto& row : t) c.push_back(row[j]);
  return c;
}

struct ColumnsResult {
  std::vector<double> nrmse;  ///< per target column, held out
  double us_per_step = 0.0;
};

/// The protocol of evaluate_split for K input and M target columns: one network with K inputs
/// and M outputs (gated: output j learns target column j), trained online, frozen, scored.
ColumnsResult evaluate_columns(const EsnParams& params, std::uint64_t seed, const Table& u,
                               const Table& d, double train_fraction,
                               std::optional<reservoir::Esn>* model) {
  const std::size_t n = reservoir::train_length(u.size(), train_fraction);
  const auto outputs = static_cast<int>(d.front().size());
  reservoir::Esn esn(params, static_cast<int>(u.front().size()), outputs, seed);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t t = 0; t < n; ++t) {
    esn.step(u[t]);
    for (int j = 0; j < outputs; ++j) esn.train(j, d[t][static_cast<std::size_t>(j)]);
  }
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() /
      static_cast<double>(n);
  esn.set_learning(false);
  Table predicted(static_cast<std::size_t>(outputs));
  for (std::size_t t = n; t < u.size(); ++t) {
    esn.step(u[t]);
    for (int j = 0; j < outputs; ++j)
      predicted[static_cast<std::size_t>(j)].push_back(esn.output(j));
  }
  ColumnsResult r;
  r.us_per_step = us;
  const Table held(d.begin() + static_cast<std::ptrdiff_t>(n), d.end());
  for (std::size_t j = 0; j < predicted.size(); ++j)
    r.nrmse.push_back(reservoir::nrmse(predicted[j], column(held, j)));
  if (model) model->emplace(std::move(esn));
  return r;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

/// fm eval with more than one input or target column.
void run_eval_columns(const EvalOptions& o, const EsnParams& params, const Table& u,
                      const Table& d) {
  if (u.size() != d.size())
    throw InputError(fmt::format("{} has {} rows but {} has {}; they must be equally long", o.input,
                                 u.size(), o.target, d.size()));
  std::vector<double> scores;
  nlohmann::json per_column = nlohmann::json::array();
  double total_us = 0.0;
  for (int i = 0; i < o.seeds; ++i) {
    const auto seed = static_cast<std::uint64_t>(o.seed) + static_cast<std::uint64_t>(i);
    std::optional<reservoir::Esn> model;
    const auto r = evaluate_columns(params, seed, u, d, o.train_fraction,
                                    i == 0 && !o.save.empty() ? &model : nullptr);
    scores.push_back(mean(r.nrmse));
    per_column.push_back(r.nrmse);
    total_us += r.us_per_step;
    if (model) reservoir::save_model(o.save, *model);
    if (!o.json)
      fmt::print("seed {}: NRMSE per target column {:.4f} (mean {:.4f})\n", seed,
                 fmt::join(r.nrmse, " "), scores.back());
  }
  const double median = quantile(scores, 0.5);
  const double worst = *std::max_element(scores.begin(), scores.end());
  const double us = total_us / static_cast<double>(scores.size());
  if (o.json) {
    fmt::print("{}\n", nlohmann::json({{"input", o.input},
                                       {"target", o.target},
                                       {"inputs", u.front().size()},
                                       {"targets", d.front().size()},
                                       {"train_fraction", o.train_fraction},
                                       {"seed", o.seed},
                                       {"seeds", o.seeds},
                                       {"nrmse", scores},
                                       {"nrmse_per_column", per_column},
                                       {"median_nrmse", median},
                                       {"max_nrmse", worst},
                                       {"us_per_step", us}})
                           .dump());
  } else {
    fmt::print("median of the mean NRMSE {:.4f}, worst {:.4f}, {:.2f} us per online step\n", median,
               worst, us);
  }
}

void run_eval(const EvalOptions& o) {
  require_in("fm eval", "--train-fraction", o.train_fraction, 0.0, 1.0, Bounds::Open);
  require_in("fm eval", "--seeds", o.seeds, 1, kMaxSeeds);
  const EsnParams params = load_config(o.config);
  if (!o.save.empty()) require_writable(o.save);
  if (column_count(o.input) > 1 || column_count(o.target) > 1)
    return run_eval_columns(o, params, read_table(o.input), read_table(o.target));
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

/// A model of several inputs or outputs: one line per row, the outputs separated by spaces.
std::string predict_columns(reservoir::Esn& model, const std::string& input) {
  const Table u = read_table(input);
  if (u.front().size() != static_cast<std::size_t>(model.inputs()))
    throw InputError(fmt::format("{}: {} columns, but the model has {} inputs", input,
                                 u.front().size(), model.inputs()));
  std::string text;
  for (const auto& row : u) {
    model.step(row);
    for (int j = 0; j < model.outputs(); ++j)
      text += fmt::format("{}{:.17g}", j == 0 ? "" : " ", model.output(j));
    text += "\n";
  }
  return text;
}

void run_predict(const PredictOptions& o) {
  if (!o.out.empty()) require_writable(o.out);
  auto model = reservoir::load_model(o.model);
  model.set_learning(false);
  std::string text;
  if (model.inputs() == 1 && model.outputs() == 1 && column_count(o.input) == 1) {
    for (const double p : reservoir::predict_series(model, read_series(o.input)))
      text += fmt::format("{:.17g}\n", p);
  } else {
    text = predict_columns(model, o.input);
  }
  if (o.out.empty()) {
    fmt::print("{}", text);
  } else {
    write_file_atomically(o.out, text);
  }
}

void add_eval(CLI::App& fm) {
  auto o = std::make_shared<EvalOptions>();
  auto* sub = fm.add_subcommand(
      "eval", "Train online on the first part of a series, freeze, score the rest (NRMSE)");
  sub->add_option("--input", o->input,
                  "Input series: one number per line, or several columns per line (spaces, tabs "
                  "or commas): one reservoir input each")
      ->required();
  sub->add_option("--target", o->target,
                  "Target series, same number of lines; several columns: one output each")
      ->required();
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
