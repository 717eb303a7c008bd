// `neurohex reproduce`: orchestration of the stages and report.md.
#include "neurohex/experiment/reproduce.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "neurohex/control/weights_file.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/experiment/reproduce_stages.hpp"
#include "neurohex/experiment/reproduce_util.hpp"
#include "neurohex/experiment/training.hpp"
#include "neurohex/render/renderer.hpp"

#ifndef NEUROHEX_REPRO_PLOTS_DIR
#define NEUROHEX_REPRO_PLOTS_DIR "scripts/plots"
#endif
#ifndef NEUROHEX_REPRO_DATA_DIR
#define NEUROHEX_REPRO_DATA_DIR "../shared/data"
#endif

namespace neurohex::experiment {

namespace fs = std::filesystem;
using namespace repro;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kFmNrmseGoal = 0.25;      // issue 5: fm_nrmse ≤ 0.25 on flat ground
constexpr double kPaperGapM = 0.15;        // SPEC §7.4
constexpr double kPaperObstacleM = 0.15;   // SPEC §7.5
constexpr double kObstacleMarginM = 0.05;  // issue 5: full − pure CPG ≥ 5 cm
constexpr double kConvergedShare = 0.1;    // Fig. 4: last 10 % moves < 10 % of the total
constexpr double kFlatSpread = 0.05;       // Fig. 3a: "flat" = medians within 0.05 NRMSE
constexpr double kSizeTolerance = 0.02;    // Fig. 3b: N=30 within 0.02 NRMSE of N=100
constexpr double kSmallRadius = 0.1;
constexpr double kPaperRadius = 0.95;
constexpr int kPaperSize = 30;
constexpr int kLargeSize = 100;
constexpr const char* kRealDataSet = "amos2-tetrapod-ctr-footcontact";

std::vector<double> range_values(double lo, double hi, double step) {
  std::vector<double> v;
  for (int i = 0; lo + i * step <= hi + 1e-9; ++i)
    v.push_back(std::round((lo + i * step) * 1e6) / 1e6);
  return v;
}

fs::path env_or(const char* env, const fs::path& given, const char* fallback) {
  if (!given.empty()) return given;
  if (const char* e = std::getenv(env); e && *e) return e;
  return fallback;
}

struct Claim {
  std::string claim, paper, measured, holds;
};

std::string yes_no(bool b) {
  return b ? "yes" : "no";
}

// Everything the report needs.
struct Report {
  ReproduceSettings s;
  ReproduceOptions o;
  std::string weights;
  nlohmann::json train_log;
  std::vector<std::pair<std::string, std::string>> figures;  // name, markdown block
  std::vector<std::string> notes;
  std::vector<Fig3Point> fig3_real, fig3_sim;
  double fig4_moved_share = kNaN;
  std::vector<RunRow> table, matrix;
  std::vector<LimitRow> limits;
  bool fig6_crossed = false;
  int png_count = 0;
};

void write(const fs::path& p, const std::string& text) {
  write_file_atomically(p, text);
}

// Writes `csv` to out/name.csv, plots it with scripts/plots/script.py into out/name.png and
// adds the figure block to the report.
void figure(Report& r, const std::string& name, const std::string& script, const std::string& csv,
            const std::string& caption) {
  const fs::path csv_path = r.o.out / (name + ".csv");
  const fs::path png = r.o.out / (name + ".png");
  write(csv_path, csv);
  const fs::path plots = env_or("NEUROHEX_PLOTS_DIR", r.o.plots_dir, NEUROHEX_REPRO_PLOTS_DIR);
  if (run_plot(r.o.python, plots / (script + ".py"), csv_path, png)) {
    ++r.png_count;
    r.figures.emplace_back(
        name, fmt::format("![{0}]({0}.png)\n\n*{1}* Data: [{0}.csv]({0}.csv).\n", name, caption));
  } else {
    r.notes.push_back(fmt::format("{}.png: plotting failed (see {}.png.log); the data is in {}.csv",
                                  name, name, name));
    r.figures.emplace_back(name,
                           fmt::format("*{0} — plot failed; data: [{0}.csv]({0}.csv).*\n", name));
  }
}

/// The training log `neurohex train` wrote next to the weights (empty when there is none).
nlohmann::json read_train_log(const fs::path& log) {
  if (!fs::exists(log)) return {};
  try {
    return nlohmann::json::parse(read_text_file(log));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(
        fmt::format("{}: not valid JSON (the training log of the weights; remake both "
                    "with 'neurohex train'): {}",
                    log.string(), untagged(e.what())));
  }
}

void train_or_load(Report& r) {
  if (!r.o.weights.empty()) {
    r.weights = r.o.weights;
    r.train_log = read_train_log(r.weights + ".log.json");
    progress_line(r.o.progress, "using the weights " + r.weights);
    return;
  }
  TrainConfig t;
  t.steps_per_gait = r.s.train_steps_per_gait;
  t.eval_steps = r.s.train_eval_steps;
  t.transition_steps = r.s.train_transition_steps;
  progress_line(r.o.progress, "training the forward models (gated protocol)");
  const auto result = train_forward_models(t, false);
  r.weights = (r.o.out / "weights.json").string();
  write_training_outputs(r.weights, t, result);
  r.train_log = result.log;
}

double max_train_nrmse(const Report& r) {
  if (!r.train_log.contains("nrmse")) return kNaN;
  double m = 0.0;
  for (const auto& [gait, legs] : r.train_log["nrmse"].items())
    for (const auto& [leg, v] : legs.items())
      m = std::max(m, v.is_number() ? v.get<double>() : 1e9);
  return m;
}

void stage_fig3(Report& r, const std::vector<double>& sim_in, const std::vector<double>& sim_tg) {
  const fs::path data =
      env_or("NEUROHEX_DATA_DIR", r.o.data_dir, NEUROHEX_REPRO_DATA_DIR) / kRealDataSet;
  if (fs::exists(data / "InputData_4000.txt")) {
    progress_line(r.o.progress, "Fig. 3 on the real data " + data.string());
    const auto in = read_series(data / "InputData_4000.txt");
    const auto tg = read_series(data / "TargetData_4000.txt");
    r.fig3_real = fig3_sweeps(in, tg, r.s, r.o.threads);
    figure(r, "fig3_real", "fig3", fig3_csv(r.fig3_real),
           "Fig. 3 (real AMOS-II data, R1, tetrapod): held-out NRMSE vs spectral radius (N = 30) "
           "and vs reservoir size (SR 0.95), with Weibull IP and without; median and quartiles "
           "over the trials.");
  } else {
    r.notes.push_back("Fig. 3 on the real data skipped: " + data.string() + " not found");
  }
  if (sim_in.size() > 10) {
    progress_line(r.o.progress, "Fig. 3 on the simulated R1 leg");
    r.fig3_sim = fig3_sweeps(sim_in, sim_tg, r.s, r.o.threads);
    figure(r, "fig3_sim", "fig3", fig3_csv(r.fig3_sim),
           "Fig. 3 (simulated R1 leg, tetrapod on flat ground, this project's MuJoCo robot): "
           "held-out NRMSE vs spectral radius and reservoir size, with and without IP.");
  }
}

// Share of the readout change of each gait's output that happens in its last 10 % of logged
// training steps (max over gaits); small = converged.
double weights_moved_share(const std::string& csv) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::vector<std::vector<double>>> rows;  // gait → w per logged step
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string step, gait, output;
    std::getline(ls, step, ',');
    std::getline(ls, gait, ',');
    std::getline(ls, output, ',');
    int out_index = -1;
    for (std::size_t g = 0; g < control::kTrainedGaits.size(); ++g)
      if (cpg::gait_name(control::kTrainedGaits[g]) == gait) out_index = static_cast<int>(g);
    if (std::to_string(out_index) != output) continue;
    std::vector<double> w;
    std::string cell;
    while (std::getline(ls, cell, ',')) w.push_back(std::strtod(cell.c_str(), nullptr));
    rows[gait].push_back(w);
  }
  double worst = kNaN;
  for (const auto& [gait, ws] : rows) {
    if (ws.size() < 10) continue;
    const auto dist = [](const std::vector<double>& a, const std::vector<double>& b) {
      double s = 0.0;
      for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
      return std::sqrt(s);
    };
    const std::size_t tail = ws.size() - std::max<std::size_t>(1, ws.size() / 10);
    const double total = dist(ws.back(), ws.front());
    const double share = total > 0 ? dist(ws.back(), ws[tail]) / total : 0.0;
    worst = std::isnan(worst) ? share : std::max(worst, share);
  }
  return worst;
}

void stage_fig4(Report& r) {
  const fs::path csv = r.weights + ".weights.csv";
  if (!fs::exists(csv)) {
    r.notes.push_back("Fig. 4 skipped: " + csv.string() + " not found (train writes it)");
    return;
  }
  const std::string text = read_text_file(csv);
  r.fig4_moved_share = weights_moved_share(text);
  figure(r, "fig4_weights", "fig4", text,
         "Fig. 4: the readout weights of R1 during sequential training (wave, tetrapod, "
         "caterpillar), one panel per output.");
}

void stage_scenarios(Report& r) {
  progress_line(r.o.progress, "Fig. 6: the gap run");
  const std::string fig6 = fig6_csv(r.weights, r.s, &r.fig6_crossed);
  figure(r, "fig6_gap", "fig6", fig6,
         fmt::format("Fig. 6: the 0.15 m gap with the caterpillar gait, seed 1 (crossed: {}): "
                     "R1's error, A and A_prev; the BJ command and angle; R1's TC, CTr and FTi.",
                     yes_no(r.fig6_crossed)));
  for (const auto s :
       {sim::TerrainKind::Obstacle, sim::TerrainKind::Stairs, sim::TerrainKind::Uneven}) {
    const std::string name = fmt::format("fig7_{}", sim::terrain_name(s));
    progress_line(r.o.progress, "Fig. 7: snapshots of " + std::string(sim::terrain_name(s)));
    try {
      figure(r, name, "fig7", fig7_snapshots(s, r.weights, r.s, r.o.out),
             fmt::format("Fig. 7: the {} run (adaptive, its SPEC gait) at four moments up to "
                         "success or the time limit.",
                         sim::terrain_name(s)));
    } catch (const render::RenderError& e) {
      r.notes.push_back(fmt::format("{} skipped: rendering failed: {}", name, e.what()));
    }
  }
  const std::vector<AblationKind> kinds = {AblationKind::Full, AblationKind::PureCpg,
                                           AblationKind::NoReflexes, AblationKind::NoBackbone,
                                           AblationKind::Template};
  const std::vector<sim::TerrainKind> scenarios = {
      sim::TerrainKind::Gap, sim::TerrainKind::Obstacle, sim::TerrainKind::Stairs,
      sim::TerrainKind::Uneven};
  std::vector<RunConfig> configs;
  std::vector<std::string> names;
  for (const auto s : scenarios)
    for (const auto k : kinds)
      for (int seed = 1; seed <= r.s.table_seeds; ++seed) {
        configs.push_back(scenario_config(s, "", k, r.weights, r.s));
        configs.back().seed = seed;
        names.emplace_back(ablation_kind_name(k));
      }
  progress_line(r.o.progress, fmt::format("ablation table: {} runs", configs.size()));
  r.table = run_rows(configs, names, r.o.threads, r.o.progress);
  write(r.o.out / "ablations.csv", run_rows_csv(r.table));
  configs.clear();
  names.clear();
  for (const auto s : scenarios)
    for (const auto g : control::kTrainedGaits)
      for (int seed = 1; seed <= r.s.matrix_seeds; ++seed) {
        configs.push_back(
            scenario_config(s, std::string(cpg::gait_name(g)), AblationKind::Full, r.weights, r.s));
        configs.back().seed = seed;
        names.emplace_back("full");
      }
  progress_line(r.o.progress, fmt::format("gait x scenario matrix: {} runs", configs.size()));
  r.matrix = run_rows(configs, names, r.o.threads, r.o.progress);
  write(r.o.out / "gait_matrix.csv", run_rows_csv(r.matrix));
  if (r.s.limits) {
    progress_line(r.o.progress, "limits (gap, obstacle)");
    r.limits = limit_rows(r.weights, r.s, r.o.threads, r.o.progress);
    figure(r, "limits", "limits", limit_rows_csv(r.limits),
           "Limits: the widest gap and highest obstacle passed on every seed, full system vs "
           "ablations, as a share of the body length (gap) and leg length (obstacle).");
  } else {
    r.notes.push_back("limits skipped in this mode");
  }
}

// ---- tables ----

struct Cell {
  int n = 0, k = 0;
  double time_sum = 0.0, dist_sum = 0.0;
  double mean_time() const { return k ? time_sum / k : kNaN; }
  double mean_dist() const { return n ? dist_sum / n : kNaN; }
};

Cell cell(const std::vector<RunRow>& rows, const std::string& scenario, const std::string& key,
          bool by_gait) {
  Cell c;
  for (const auto& row : rows) {
    if (row.scenario != scenario || (by_gait ? row.gait : row.ablation) != key) continue;
    ++c.n;
    c.dist_sum += row.distance_m;
    if (row.success) {
      ++c.k;
      c.time_sum += row.time_s.value_or(0.0);
    }
  }
  return c;
}

int count_at_least(const std::vector<double>& v, double lo) {
  return static_cast<int>(
      std::count_if(v.begin(), v.end(), [lo](double x) { return x >= lo - 1e-9; }));
}

const std::vector<std::string> kScenarioNames = {"gap", "obstacle", "stairs", "uneven"};
const std::vector<std::string> kAblationNames = {"full", "pure_cpg", "no_reflexes", "no_backbone",
                                                 "template"};
const std::vector<std::string> kGaitNames = {"wave", "tetrapod", "caterpillar"};

std::string ablation_table(const Report& r) {
  std::string t =
      "| scenario | ablation | success | mean time to success (s) | mean distance (m) |\n"
      "|---|---|---|---|---|\n";
  for (const auto& s : kScenarioNames)
    for (const auto& a : kAblationNames) {
      const Cell c = cell(r.table, s, a, false);
      t += fmt::format("| {} | {} | {} | {} | {} |\n", s, a, fraction(c.k, c.n),
                       number(c.mean_time(), 1), number(c.mean_dist(), 2));
    }
  return t;
}

std::string matrix_table(const Report& r) {
  std::string t = "| scenario |";
  for (const auto& g : kGaitNames) t += " " + g + " |";
  t += "\n|---|---|---|---|\n";
  for (const auto& s : kScenarioNames) {
    t += "| " + s + " |";
    for (const auto& g : kGaitNames) {
      const Cell c = cell(r.matrix, s, g, true);
      t += fmt::format(" {} ({} s) |", fraction(c.k, c.n), number(c.mean_time(), 1));
    }
    t += "\n";
  }
  return t;
}

const LimitRow* find_limit(const Report& r, const std::string& s, const std::string& a) {
  for (const auto& l : r.limits)
    if (l.scenario == s && l.ablation == a) return &l;
  return nullptr;
}

std::string limits_table(const Report& r) {
  if (r.limits.empty()) return "*Limits not searched in this mode.*\n";
  std::string t =
      "| scenario | ablation | limit (m) | ratio | probes | non-monotonic |\n"
      "|---|---|---|---|---|---|\n";
  for (const auto& l : r.limits) {
    const auto& m = l.search.limit_m;
    t += fmt::format("| {} | {} | {} | {} | {} | {} |\n", l.scenario, l.ablation,
                     m ? number(*m, 3) : "none", m ? number(*m / l.reference_length_m, 2) : "–",
                     l.search.probes.size(), l.search.non_monotonic ? "yes" : "no");
  }
  return t;
}

// The paper's gait has the most successes (ties: the shortest mean time).
std::pair<std::string, std::string> best_gait(const Report& r, const std::string& scenario) {
  std::string best;
  Cell bc;
  for (const auto& g : kGaitNames) {
    const Cell c = cell(r.matrix, scenario, g, true);
    const bool better =
        best.empty() || c.k > bc.k || (c.k == bc.k && c.k > 0 && c.mean_time() < bc.mean_time());
    if (better) {
      best = g;
      bc = c;
    }
  }
  if (bc.k == 0) return {"", fmt::format("no gait succeeded ({} runs each)", bc.n)};
  return {best,
          fmt::format("{} ({} in {} s)", best, fraction(bc.k, bc.n), number(bc.mean_time(), 1))};
}

void scenario_claim(std::vector<Claim>& out, const Report& r, const std::string& scenario,
                    const std::string& claim, const std::string& paper) {
  const Cell c = cell(r.table, scenario, "full", false);
  out.push_back(
      {claim, paper,
       fmt::format("full system {} seeds, mean {} s", fraction(c.k, c.n), number(c.mean_time(), 1)),
       c.n ? yes_no(c.k == c.n) : "n/a"});
}

void limit_claim(std::vector<Claim>& out, const Report& r, const std::string& scenario,
                 double paper_m, const std::string& claim, const std::string& paper) {
  const LimitRow* full = find_limit(r, scenario, "full");
  if (!full) {
    out.push_back({claim, paper, "not measured (limits skipped)", "n/a"});
    return;
  }
  const auto& m = full->search.limit_m;
  out.push_back({claim, paper,
                 m ? fmt::format("{:.3f} m = {:.0f} % of {:.3f} m ({} seed(s))", *m,
                                 100.0 * *m / full->reference_length_m, full->reference_length_m,
                                 r.s.limit_seeds)
                   : "none",
                 yes_no(m && *m >= paper_m - 1e-9)});
}

std::vector<Claim> claims(const Report& r) {
  std::vector<Claim> c;
  scenario_claim(c, r, "gap", "crosses the 0.15 m gap (44 % of body length), caterpillar",
                 "crossed (Fig. 6)");
  limit_claim(c, r, "gap", kPaperGapM, "widest gap ≥ 0.15 m (44 % of body length)",
              "0.15 m was the maximum");
  scenario_claim(c, r, "obstacle", "climbs the 0.15 m obstacle (86 % of leg length), wave + BJ",
                 "climbed (Fig. 7)");
  limit_claim(c, r, "obstacle", kPaperObstacleM, "highest obstacle ≥ 0.15 m (86 % of leg length)",
              "0.15 m");
  scenario_claim(c, r, "stairs", "climbs the stairs, wave + BJ", "climbed (Fig. 7)");
  scenario_claim(c, r, "uneven", "walks from uneven to even ground, tetrapod",
                 "traversed (Fig. 7)");
  const double fm = max_train_nrmse(r);
  c.push_back({"forward models predict the foot signal (learning off, flat ground)",
               "overlay closely (Fig. 5)",
               std::isnan(fm) ? "no training log"
                              : fmt::format("worst NRMSE over 6 legs × 3 gaits {:.3f} (goal ≤ {})",
                                            fm, kFmNrmseGoal),
               std::isnan(fm) ? "n/a" : yes_no(fm <= kFmNrmseGoal)});
  c.push_back(
      {"readout weights converge within 2500 steps per gait", "converge (Fig. 4)",
       std::isnan(r.fig4_moved_share)
           ? "not measured"
           : fmt::format("last 10 % of each gait moves {:.0f} % of its total change (worst gait)",
                         100.0 * r.fig4_moved_share),
       std::isnan(r.fig4_moved_share) ? "n/a" : yes_no(r.fig4_moved_share <= kConvergedShare)});
  for (const auto* set : {&r.fig3_real, &r.fig3_sim}) {
    if (set->empty()) continue;
    const std::string where = set == &r.fig3_real ? "real data" : "simulated R1";
    const double small = fig3_median(*set, "spectral_radius", kSmallRadius, false);
    const double paper = fig3_median(*set, "spectral_radius", kPaperRadius, false);
    if (!std::isnan(small) && !std::isnan(paper))
      c.push_back({"Fig. 3a: a small spectral radius is worse (" + where + ")", "yes",
                   fmt::format("median NRMSE SR 0.1: {:.3f}, SR 0.95: {:.3f}", small, paper),
                   yes_no(small > paper)});
    double lo_ip = 1e9, hi_ip = -1e9, lo_off = 1e9, hi_off = -1e9;
    for (const double v : r.s.fig3_radii) {
      if (v < kPaperRadius - 1e-9) continue;
      const double a = fig3_median(*set, "spectral_radius", v, true);
      const double b = fig3_median(*set, "spectral_radius", v, false);
      lo_ip = std::min(lo_ip, a), hi_ip = std::max(hi_ip, a);
      lo_off = std::min(lo_off, b), hi_off = std::max(hi_off, b);
    }
    if (hi_ip > lo_ip - 1e-12 && count_at_least(r.s.fig3_radii, kPaperRadius) >= 2)
      c.push_back({"Fig. 3a: flat for SR ≥ 0.95 with IP (" + where + ")", "flat thanks to IP",
                   fmt::format("spread of medians over SR ≥ 0.95: with IP {:.3f}, without {:.3f} "
                               "(flat = ≤ {})",
                               hi_ip - lo_ip, hi_off - lo_off, kFlatSpread),
                   yes_no(hi_ip - lo_ip <= kFlatSpread)});
    const double n30 = fig3_median(*set, "size", kPaperSize, false);
    const double n100 = fig3_median(*set, "size", kLargeSize, false);
    if (!std::isnan(n30) && !std::isnan(n100))
      c.push_back({"Fig. 3b: N = 30 as good as N = 100 (" + where + ")", "yes",
                   fmt::format("median NRMSE N=30: {:.3f}, N=100: {:.3f} (tolerance {})", n30, n100,
                               kSizeTolerance),
                   yes_no(n30 <= n100 + kSizeTolerance)});
  }
  const std::vector<std::pair<std::string, std::string>> best = {
      {"gap", "caterpillar"}, {"obstacle", "wave"}, {"stairs", "wave"}, {"uneven", "tetrapod"}};
  for (const auto& [s, g] : best) {
    const auto [winner, text] = best_gait(r, s);
    c.push_back({"best gait for " + s + " is " + g, g, text, yes_no(winner == g)});
  }
  const LimitRow* of = find_limit(r, "obstacle", "full");
  const LimitRow* op = find_limit(r, "obstacle", "pure_cpg");
  if (of && op && of->search.limit_m && op->search.limit_m) {
    const double margin = *of->search.limit_m - *op->search.limit_m;
    c.push_back({"adaptation beats the pure CPG on the obstacle by ≥ 0.05 m", "– (no ablation)",
                 fmt::format("margin {:.3f} m", margin),
                 yes_no(margin >= kObstacleMarginM - 1e-9)});
  }
  const LimitRow* gf = find_limit(r, "gap", "full");
  const LimitRow* gp = find_limit(r, "gap", "pure_cpg");
  if (gf && gp && gf->search.limit_m && gp->search.limit_m) {
    const double margin = *gf->search.limit_m - *gp->search.limit_m;
    c.push_back({"adaptation is never behind the pure CPG at the gap", "– (no ablation)",
                 fmt::format("margin {:.3f} m", margin), yes_no(margin >= -1e-9)});
  }
  int full_k = 0, tmpl_k = 0, n = 0;
  for (const auto& s : kScenarioNames) {
    full_k += cell(r.table, s, "full", false).k;
    tmpl_k += cell(r.table, s, "template", false).k;
    n += cell(r.table, s, "full", false).n;
  }
  c.push_back({"the reservoir earns its place over the template predictor (more successes)",
               "– (no ablation)",
               fmt::format("successes over the 4 scenarios: reservoir {}, template {}",
                           fraction(full_k, n), fraction(tmpl_k, n)),
               n ? yes_no(full_k > tmpl_k) : "n/a"});
  return c;
}

std::string mode_name(ReproduceMode m) {
  return m == ReproduceMode::Full ? "full" : m == ReproduceMode::Quick ? "quick" : "smoke";
}

std::string report_text(const Report& r, const std::vector<Claim>& cl, double wall_s) {
  std::string t = "# neurohex: reproduction of Manoonpong et al., IJCNN 2014\n\n";
  t += fmt::format(
      "Mode **{}**, {} thread(s), {:.0f} s wall time. Weights: `{}`. Fig. 3: {} trial(s) per "
      "point. Scenario tables: seeds 1…{} (ablations), 1…{} (gait matrix). Limits: {}. Rerun: "
      "`neurohex reproduce{} --out DIR`.\n\n",
      mode_name(r.o.mode), r.o.threads, wall_s, r.weights, r.s.fig3_trials, r.s.table_seeds,
      r.s.matrix_seeds,
      r.s.limits ? fmt::format("{} seed(s), resolution {} m", r.s.limit_seeds, r.s.limit_resolution)
                 : std::string("skipped"),
      r.o.mode == ReproduceMode::Quick ? " --quick" : "");
  t += "## Claims\n\n| claim | paper | measured | holds |\n|---|---|---|---|\n";
  for (const auto& c : cl)
    t += fmt::format("| {} | {} | {} | {} |\n", c.claim, c.paper, c.measured, c.holds);
  t += "\n## Figures\n\n";
  auto figs = r.figures;
  std::sort(figs.begin(), figs.end());
  for (const auto& f : figs) t += f.second + "\n";
  t += "## Ablations (SPEC §7 a–d)\n\nDefault terrain of each scenario, learning off, each "
       "scenario's SPEC gait. Per-run rows: [ablations.csv](ablations.csv).\n\n" +
       ablation_table(r);
  t += "\n## Gait × scenario (full system)\n\nSuccesses and mean time to success. Rows: "
       "[gait_matrix.csv](gait_matrix.csv).\n\n" +
       matrix_table(r);
  t += "\n## Limits\n\nWidest gap / highest obstacle passed on every seed (bisection to the "
       "resolution with a confirmation of the neighbouring sizes; `neurohex limits`).\n\n" +
       limits_table(r);
  if (!r.notes.empty()) {
    t += "\n## Notes\n\n";
    for (const auto& n : r.notes) t += "- " + n + "\n";
  }
  return t;
}

}  // namespace

ReproduceSettings ReproduceSettings::for_mode(ReproduceMode mode) {
  ReproduceSettings s;
  s.fig3_radii = range_values(0.1, 1.5, 0.1);  // SPEC §7.1
  s.fig3_radii.push_back(kPaperRadius);        // Table I's value, used by the claims
  std::sort(s.fig3_radii.begin(), s.fig3_radii.end());
  s.fig3_sizes = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100};
  if (mode == ReproduceMode::Quick) {
    s.fig3_trials = 3;
    s.fig3_radii = {0.1, 0.3, 0.5, 0.7, 0.95, 1.1, 1.3, 1.5};
    s.fig3_sizes = {10, 20, 30, 50, 70, 100};
    s.fig3_sim_steps = 2000;
    s.table_seeds = 2;
    s.matrix_seeds = 1;
    s.limit_seeds = 1;
    s.limit_resolution = 0.01;
    s.limits_all_ablations = false;
  } else if (mode == ReproduceMode::Smoke) {
    s.fig3_trials = 1;
    s.fig3_radii = {0.1, 0.95};
    s.fig3_sizes = {10, 30};
    s.fig3_sim_steps = 400;
    s.train_steps_per_gait = 60;
    s.train_eval_steps = 30;
    s.train_transition_steps = 20;
    s.fig5_steps = 150;
    s.fig5_window = 100;
    s.table_seeds = 1;
    s.matrix_seeds = 1;
    s.limits = false;
    s.run_steps_cap = 40;
  }
  return s;
}

ReproduceOutcome reproduce(const ReproduceOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.o = options;
  r.s = ReproduceSettings::for_mode(options.mode);
  if (options.out.empty()) throw InputError("reproduce: --out is required");
  if (!options.weights.empty() && !fs::exists(options.weights))
    throw InputError(
        fmt::format("--weights {}: not found (make it with 'neurohex train --out {}', "
                    "or leave --weights out to train)",
                    options.weights, options.weights));
  if (!options.weights.empty()) {  // a corrupt or mismatched file fails now, not minutes later
    (void)control::load_weights(options.weights);
    (void)read_train_log(options.weights + ".log.json");
  }
  std::error_code ec;
  fs::create_directories(options.out, ec);
  if (ec)
    throw InputError(
        fmt::format("--out {}: cannot create: {}", options.out.string(), ec.message()));
  require_writable(options.out / "report.md");
  train_or_load(r);
  stage_fig4(r);
  progress_line(r.o.progress, "Fig. 5: flat runs per gait");
  std::vector<double> sim_in, sim_tg;
  figure(r, "fig5_prediction", "fig5", fig5_csv(r.weights, r.s, r.o.threads, &sim_in, &sim_tg),
         "Fig. 5: R1's CTr efference copy (input), preprocessed foot signal (target) and the "
         "forward model's prediction on flat ground, learning off, per gait.");
  stage_fig3(r, sim_in, sim_tg);
  stage_scenarios(r);
  const auto cl = claims(r);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write(r.o.out / "report.md", report_text(r, cl, wall));
  progress_line(r.o.progress, "wrote " + (r.o.out / "report.md").string());
  ReproduceOutcome out;
  out.figures = r.png_count;
  out.claims = static_cast<int>(cl.size());
  for (const auto& c : cl) out.claims_held += c.holds == "yes";
  out.notes = r.notes;
  out.wall_time_s = wall;
  return out;
}

}  // namespace neurohex::experiment
