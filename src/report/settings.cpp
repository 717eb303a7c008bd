#include "neurohex/report/settings.hpp"

#include <algorithm>
#include <cmath>

#include "neurohex/control/forward_model.hpp"
#include "neurohex/report/claims.hpp"

namespace neurohex::report {

namespace {

std::vector<double> range_values(double lo, double hi, double step) {
  std::vector<double> v;
  for (int i = 0; lo + i * step <= hi + 1e-9; ++i)
    v.push_back(std::round((lo + i * step) * 1e6) / 1e6);
  return v;
}

void quick(ReproduceSettings& s) {
  s.fig3_trials = 3;
  s.fig3_radii = {0.1, 0.3, 0.5, 0.7, 0.95, 1.1, 1.3, 1.5};
  s.fig3_sizes = {10, 20, 30, 50, 70, 100};
  s.table_seeds = 2;
  s.matrix_seeds = 1;
  s.limit_seeds = 1;
  s.limit_resolution = 0.01;
  s.limits_all_ablations = false;
  s.course_seeds = 1;
  s.adapt_seeds = 1;
  s.earn_seeds = 1;
}

void smoke(ReproduceSettings& s) {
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
  s.course_seeds = 1;
  s.adapt_seeds = 1;
  s.adapt_change = "foot-gain:L1:0.5@1";  // within the smoke run's 40 steps
  s.adapt_steps = 40;
  s.earn_seeds = 1;
  s.run_steps_cap = 40;
}

}  // namespace

FigureSettings FigureSettings::paper_claims() {
  FigureSettings f;
  f.size_sweep = control::robot_esn_params();
  f.ip.rule = reservoir::IpRule::Gaussian;
  f.ip.gaussian_std = 0.05;  // [choose] IP study, docs/reservoir.md
  f.ip.eta = 2e-3;           // [choose] matched to σ: 5e-3 overshoots, 5e-4 does not converge
  f.ip.schedule = reservoir::IpSchedule::WarmupFirst;
  f.fig4_rls.forgetting = 1.0;  // [choose] convergence study, docs/reservoir.md
  f.fig4_rls.beta = 1e-8;
  return f;
}

ReproduceSettings ReproduceSettings::for_mode(ReproduceMode mode) {
  ReproduceSettings s;
  s.fig3_radii = range_values(0.1, 1.5, 0.1);
  s.fig3_radii.push_back(ClaimThresholds{}.paper_radius);  // the paper's value, used by the claims
  std::sort(s.fig3_radii.begin(), s.fig3_radii.end());
  s.fig3_sizes = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100};
  if (mode == ReproduceMode::Quick) quick(s);
  if (mode == ReproduceMode::Smoke) smoke(s);
  return s;
}

const char* mode_name(ReproduceMode m) {
  return m == ReproduceMode::Full ? "full" : m == ReproduceMode::Quick ? "quick" : "smoke";
}

}  // namespace neurohex::report
