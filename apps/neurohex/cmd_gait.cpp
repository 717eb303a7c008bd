/// `neurohex gait`: runs the CPG layer alone (no robot) and reports the gait it produces:
/// period, frequency, duty factor and phase per leg, most legs in swing, footfall order.
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "command.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"
#include "neurohex/cpg/gait_analysis.hpp"
#include "neurohex/experiment/run_config.hpp"

namespace neurohex::cli {
namespace {

/// Longest run: 10⁶ steps ≈ 10 h of walking (a CSV of ≈ 0.3 GB).
constexpr long long kMaxGaitSteps = 1'000'000;

struct GaitOptions {
  std::string gait;
  std::optional<double> mi;
  long long steps = cpg::kDefaultGaitSteps;
  std::string csv;
  std::string config;
  bool json = false;
};

/// Steps excluded from the analysis: the default settling time, at most half the run.
long long settle_steps(long long steps) {
  return std::min(cpg::kDefaultSettleSteps, steps / 2);
}

double resolve_mi(const GaitOptions& o) {
  if (o.mi && !o.gait.empty()) throw InputError("gait: give either --gait or --mi, not both");
  if (o.mi) {
    cpg::require_valid_mi("gait", "--mi", *o.mi);
    return *o.mi;
  }
  if (o.gait.empty()) {
    throw InputError("gait: give --gait NAME (" + cpg::gait_name_list() + ") or --mi X");
  }
  return cpg::gait_mi(cpg::parse_gait(o.gait));
}

/// The CPG the runs use: the run config's `agent.cpg` (its defaults are the robot's CPG,
/// control::robot_cpg_params()). A file with the old top-level `cpg:` section is refused with
/// the key that replaces it; every other key is checked as by `neurohex run`.
cpg::CpgParams load_cpg_params(const std::string& config) {
  experiment::RunConfig run;
  if (!config.empty()) {
    const YAML::Node root = load_yaml_file(config);
    if (root.IsMap() && root["cpg"]) {
      throw InputError(config +
                       ": 'cpg' at the top is the old layout of gait --config; --config is the "
                       "run config now, whose CPG section is agent.cpg (write 'agent: {cpg: "
                       "...}')");
    }
    experiment::load_run_config(config, run);
  }
  run.agent.cpg.validate(config.empty() ? "agent.cpg" : config + ".agent.cpg");
  return run.agent.cpg;
}

std::string csv_header() {
  std::string h = "step,o1,o2";
  for (int j = 0; j < kJointCount; ++j) h += "," + joint_name(j);
  for (const Leg leg : kAllLegs) h += fmt::format(",{}.stance", leg_name(leg));
  return h + "\n";
}

void append_csv_row(std::string& csv, long long step, const cpg::CpgOutput& out) {
  csv += fmt::format("{},{:.9g},{:.9g}", step, out.oscillator[0], out.oscillator[1]);
  for (const double t : out.command.target_rad) csv += fmt::format(",{:.9g}", t);
  for (const bool s : out.stance) csv += s ? ",1" : ",0";
  csv += "\n";
}

nlohmann::ordered_json to_json(const GaitOptions& o, double mi, long long settle,
                               const cpg::GaitMetrics& m) {
  nlohmann::ordered_json j;
  j["gait"] = o.gait.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(o.gait);
  j["mi"] = mi;
  j["steps"] = o.steps;
  j["settle_steps"] = settle;
  const bool known = m.period_steps > 0.0;
  j["period_steps"] =
      known ? nlohmann::ordered_json(m.period_steps) : nlohmann::ordered_json(nullptr);
  j["frequency_hz"] =
      known ? nlohmann::ordered_json(m.frequency_hz) : nlohmann::ordered_json(nullptr);
  j["cycles"] = m.cycles;
  for (const Leg leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(leg_index(leg));
    j["duty_factor"][std::string(leg_name(leg))] = m.duty_factor[i];
    j["phase"][std::string(leg_name(leg))] = m.phase[i];
  }
  j["max_swing_legs"] = m.max_swing_legs;
  j["footfall_order"] = nlohmann::ordered_json::array();
  for (const Leg leg : m.footfall_order) j["footfall_order"].push_back(std::string(leg_name(leg)));
  return j;
}

void print_text(double mi, const cpg::GaitMetrics& m) {
  fmt::print("MI {:.4f}: period {:.2f} steps ({:.3f} Hz at {:.0f} Hz control), {} cycles\n", mi,
             m.period_steps, m.frequency_hz, kControlRateHz, m.cycles);
  fmt::print("leg   duty   phase\n");
  for (const Leg leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(leg_index(leg));
    fmt::print("{}   {:.3f}  {:.3f}\n", leg_name(leg), m.duty_factor[i], m.phase[i]);
  }
  std::string order;
  for (const Leg leg : m.footfall_order)
    order += std::string(order.empty() ? "" : " ") + std::string(leg_name(leg));
  fmt::print("max legs in swing: {}; footfall order: {}\n", m.max_swing_legs, order);
}

void run_gait(const GaitOptions& o) {
  const double mi = resolve_mi(o);
  require_in("gait", "--steps", static_cast<double>(o.steps), 1.0,
             static_cast<double>(kMaxGaitSteps));
  if (!o.csv.empty()) require_writable(o.csv);
  const cpg::CpgParams params = load_cpg_params(o.config);
  cpg::Cpg cpg(params, mi);
  cpg::CpgInput input;
  input.mi = mi;
  const long long settle = settle_steps(o.steps);
  cpg::GaitRecorder recorder(settle);
  std::string csv = o.csv.empty() ? std::string() : csv_header();
  for (long long t = 0; t < o.steps; ++t) {
    const cpg::CpgOutput& out = cpg.step(input);
    recorder.add(out);
    if (!o.csv.empty()) append_csv_row(csv, t, out);
  }
  if (!o.csv.empty()) write_file_atomically(o.csv, csv);
  const cpg::GaitMetrics m = recorder.metrics();
  if (m.period_steps <= 0.0 && o.csv.empty()) {
    throw InputError(fmt::format(
        "gait: --steps {}: too few steps to measure the gait at MI {:.4f} (the first {} steps "
        "settle, and at least two oscillator cycles must follow; the default {} is enough for "
        "every MI)",
        o.steps, mi, settle, GaitOptions{}.steps));
  }
  if (o.json) {
    fmt::print("{}\n", to_json(o, mi, settle, m).dump(2));
  } else {
    print_text(mi, m);
  }
  set_exit_code(kExitOk);
}

const Registration reg{[](CLI::App& app) {
  auto options = std::make_shared<GaitOptions>();
  auto* sub = app.add_subcommand(
      "gait", "Run the CPG alone at one gait and report period, duty factors, phases, footfalls");
  auto* gait = sub->add_option("--gait", options->gait, "Gait preset: " + cpg::gait_name_list());
  auto* mi =
      sub->add_option("--mi", options->mi, "Modulatory input MI in [0, 0.5] instead of a preset");
  gait->excludes(mi);
  mi->excludes(gait);
  sub->add_option(
         "--steps", options->steps,
         "Control steps to run (1/27 s each), 1…1000000; the first min(300, N/2) are not analysed")
      ->capture_default_str();
  sub->add_option("--csv", options->csv,
                  "Write one row per step: step, o1, o2, 19 joint targets (rad), 6 stance flags");
  sub->add_option("--config", options->config,
                  "run config (YAML, as for run): its agent.cpg section, on top of the robot's "
                  "CPG that runs use");
  sub->add_flag("--json", options->json, "Print the metrics as one JSON object");
  sub->callback([options] { run_gait(*options); });
}};

}  // namespace
}  // namespace neurohex::cli
