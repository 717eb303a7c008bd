// Fig. 3 of the paper: held-out forward-model error vs spectral radius and reservoir size.
#include <cmath>
#include <limits>

#include "neurohex/core/series_io.hpp"
#include "neurohex/experiment/parallel.hpp"
#include "neurohex/report/format.hpp"
#include "neurohex/report/stages.hpp"
#include "neurohex/reservoir/evaluate.hpp"

namespace neurohex::report {

namespace {

constexpr double kTrainFraction = 0.8;  // [choose] the forward models' evaluation split
constexpr const char* kInputFile = "InputData_4000.txt";
constexpr const char* kTargetFile = "TargetData_4000.txt";

double held_out_mse(const reservoir::SplitResult& r, const std::vector<double>& target) {
  const std::size_t start = target.size() - r.predictions.size();
  double s = 0.0;
  for (std::size_t i = 0; i < r.predictions.size(); ++i) {
    const double d = r.predictions[i] - target[start + i];
    s += d * d;
  }
  return r.predictions.empty() ? std::numeric_limits<double>::quiet_NaN()
                               : s / static_cast<double>(r.predictions.size());
}

}  // namespace

reservoir::EsnParams fig3_point_params(const Fig3Point& p, const FigureSettings& f,
                                       std::size_t train_steps) {
  reservoir::EsnParams e;
  if (p.sweep == Fig3Sweep::SpectralRadius) {
    e = f.radius_sweep;
    e.reservoir.spectral_radius = p.value;
  } else {
    e = f.size_sweep;
    e.reservoir.size = static_cast<int>(p.value);
  }
  if (p.ip) {
    e.ip = f.ip;
    e.ip.warmup_steps = std::llround(static_cast<double>(train_steps) * f.ip_warmup_share);
  } else {
    e.ip.rule = reservoir::IpRule::Off;
  }
  return e;
}

const char* fig3_sweep_name(Fig3Sweep sweep) {
  return sweep == Fig3Sweep::SpectralRadius ? "spectral_radius" : "size";
}

double fig3_median(const std::vector<Fig3Point>& points, Fig3Sweep sweep, double value, bool ip) {
  std::vector<double> v;
  for (const auto& p : points)
    if (p.sweep == sweep && p.ip == ip && std::abs(p.value - value) < 1e-9) v.push_back(p.nrmse);
  return median(v);
}

std::vector<Fig3Point> fig3_sweeps(const std::vector<double>& input,
                                   const std::vector<double>& target,
                                   const ReproduceSettings& settings, int threads) {
  std::vector<Fig3Point> points;
  for (const bool ip : {false, true}) {
    for (int t = 0; t < settings.fig3_trials; ++t) {
      for (const double r : settings.fig3_radii)
        points.push_back({Fig3Sweep::SpectralRadius, r, ip, t});
      for (const int n : settings.fig3_sizes)
        points.push_back({Fig3Sweep::Size, static_cast<double>(n), ip, t});
    }
  }
  const std::size_t train_steps = reservoir::train_length(input.size(), kTrainFraction);
  experiment::parallel_for(points.size(), threads, [&](std::size_t i) {
    Fig3Point& p = points[i];
    const auto r = reservoir::evaluate_split(fig3_point_params(p, settings.figures, train_steps),
                                             static_cast<std::uint64_t>(p.trial) + 1, input, target,
                                             kTrainFraction);
    p.nrmse = r.nrmse;
    p.mse = held_out_mse(r, target);
  });
  return points;
}

std::vector<Fig3Point> fig3_recording(const std::filesystem::path& folder,
                                      const StageContext& ctx) {
  if (!std::filesystem::exists(folder / kInputFile)) return {};
  progress_line(ctx.progress, "Fig. 3 on the real data " + folder.string());
  const auto in = read_series(folder / kInputFile);
  const auto tg = read_series(folder / kTargetFile);
  return fig3_sweeps(in, tg, ctx.settings, ctx.threads);
}

}  // namespace neurohex::report
