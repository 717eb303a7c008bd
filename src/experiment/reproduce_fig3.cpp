// Fig. 3 of SPEC §7.1: held-out forward-model error vs spectral radius and reservoir size.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numeric>

#include "neurohex/experiment/reproduce_stages.hpp"
#include "neurohex/experiment/reproduce_util.hpp"
#include "neurohex/reservoir/evaluate.hpp"

namespace neurohex::experiment::repro {

namespace {

constexpr double kTrainFraction = 0.8;  // the evaluation protocol of issue 2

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

reservoir::EsnParams point_params(const Fig3Point& p) {
  reservoir::EsnParams e;
  if (p.sweep == "spectral_radius") {
    e.reservoir.spectral_radius = p.value;
  } else {
    e.reservoir.size = static_cast<int>(p.value);
  }
  e.ip.rule = p.ip ? reservoir::IpRule::Weibull : reservoir::IpRule::Off;
  return e;
}

}  // namespace

std::vector<Fig3Point> fig3_sweeps(const std::vector<double>& input,
                                   const std::vector<double>& target,
                                   const ReproduceSettings& settings, int threads) {
  std::vector<Fig3Point> points;
  for (const bool ip : {false, true}) {
    for (int t = 0; t < settings.fig3_trials; ++t) {
      for (const double r : settings.fig3_radii) points.push_back({"spectral_radius", r, ip, t});
      for (const int n : settings.fig3_sizes)
        points.push_back({"size", static_cast<double>(n), ip, t});
    }
  }
  parallel_for(points.size(), threads, [&](std::size_t i) {
    Fig3Point& p = points[i];
    const auto r = reservoir::evaluate_split(
        point_params(p), static_cast<std::uint64_t>(p.trial) + 1, input, target, kTrainFraction);
    p.nrmse = r.nrmse;
    p.mse = held_out_mse(r, target);
  });
  return points;
}

std::string fig3_csv(const std::vector<Fig3Point>& points) {
  std::string csv = "sweep,value,ip,trial,nrmse,mse\n";
  for (const auto& p : points)
    csv += fmt::format("{},{},{},{},{:.6g},{:.6g}\n", p.sweep, p.value, p.ip ? "weibull" : "off",
                       p.trial, p.nrmse, p.mse);
  return csv;
}

double fig3_median(const std::vector<Fig3Point>& points, const std::string& sweep, double value,
                   bool ip) {
  std::vector<double> v;
  for (const auto& p : points)
    if (p.sweep == sweep && p.ip == ip && std::abs(p.value - value) < 1e-9) v.push_back(p.nrmse);
  return median(v);
}

}  // namespace neurohex::experiment::repro
