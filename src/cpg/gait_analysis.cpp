#include "neurohex/cpg/gait_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "neurohex/core/units.hpp"

namespace neurohex::cpg {

void GaitRecorder::add(const CpgOutput& out) {
  ++seen_;
  if (seen_ <= settle_) return;
  o1_.push_back(out.oscillator[0]);
  stance_.push_back(out.stance);
}

namespace {

/// Times (fractional steps) where o1 crosses zero upward.
std::vector<double> rising_crossings(const std::vector<double>& o) {
  std::vector<double> times;
  for (std::size_t k = 1; k < o.size(); ++k) {
    if (o[k - 1] < 0.0 && o[k] >= 0.0) {
      const double fraction = -o[k - 1] / (o[k] - o[k - 1]);
      times.push_back(static_cast<double>(k - 1) + fraction);
    }
  }
  return times;
}

/// Steps at which a leg changes from `from_stance` to the other state.
std::vector<long long> transitions(const std::vector<std::array<bool, kLegCount>>& stance,
                                   std::size_t leg, bool from_stance) {
  std::vector<long long> steps;
  for (std::size_t k = 1; k < stance.size(); ++k) {
    if (stance[k - 1][leg] == from_stance && stance[k][leg] != from_stance) {
      steps.push_back(static_cast<long long>(k));
    }
  }
  return steps;
}

/// Circular mean of (event − preceding reference event) / period, in [0, 1).
double mean_phase(const std::vector<long long>& events, const std::vector<long long>& reference,
                  double period) {
  double sum_sin = 0.0;
  double sum_cos = 0.0;
  for (const long long r : reference) {
    const auto it = std::lower_bound(events.begin(), events.end(), r);
    if (it == events.end()) break;
    const double angle = 2.0 * kPi * static_cast<double>(*it - r) / period;
    sum_sin += std::sin(angle);
    sum_cos += std::cos(angle);
  }
  double phase = std::atan2(sum_sin, sum_cos) / (2.0 * kPi);
  if (phase < 0.0) phase += 1.0;
  return phase >= 1.0 ? 0.0 : phase;
}

/// Fraction of stance steps per leg over [begin, end).
std::array<double, kLegCount> duty_factors(const std::vector<std::array<bool, kLegCount>>& stance,
                                           std::size_t begin, std::size_t end) {
  std::array<double, kLegCount> duty{};
  if (end <= begin) return duty;
  for (std::size_t k = begin; k < end; ++k) {
    for (std::size_t leg = 0; leg < kLegCount; ++leg) duty[leg] += stance[k][leg] ? 1.0 : 0.0;
  }
  for (double& d : duty) d /= static_cast<double>(end - begin);
  return duty;
}

int most_legs_in_swing(const std::vector<std::array<bool, kLegCount>>& stance) {
  int most = 0;
  for (const auto& step : stance) {
    most = std::max(most, static_cast<int>(std::count(step.begin(), step.end(), false)));
  }
  return most;
}

}  // namespace

GaitMetrics GaitRecorder::metrics() const {
  GaitMetrics m;
  const std::vector<double> crossings = rising_crossings(o1_);
  if (crossings.size() >= 2) {
    m.cycles = static_cast<int>(crossings.size()) - 1;
    m.period_steps = (crossings.back() - crossings.front()) / static_cast<double>(m.cycles);
    m.frequency_hz = kControlRateHz / m.period_steps;
  }
  m.max_swing_legs = most_legs_in_swing(stance_);
  const std::size_t r1 = static_cast<std::size_t>(leg_index(Leg::R1));
  const std::vector<long long> r1_lift = transitions(stance_, r1, true);
  const std::vector<long long> r1_down = transitions(stance_, r1, false);
  if (r1_lift.size() >= 2) {
    m.duty_factor = duty_factors(stance_, static_cast<std::size_t>(r1_lift.front()),
                                 static_cast<std::size_t>(r1_lift.back()));
  } else {
    m.duty_factor = duty_factors(stance_, 0, stance_.size());
  }
  std::array<double, kLegCount> touchdown_phase{};
  if (m.period_steps > 0.0) {
    for (std::size_t leg = 0; leg < kLegCount; ++leg) {
      m.phase[leg] = mean_phase(transitions(stance_, leg, true), r1_lift, m.period_steps);
      touchdown_phase[leg] = mean_phase(transitions(stance_, leg, false), r1_down, m.period_steps);
    }
  }
  std::array<std::size_t, kLegCount> order{};
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return touchdown_phase[a] < touchdown_phase[b];
  });
  for (std::size_t i = 0; i < kLegCount; ++i) m.footfall_order[i] = static_cast<Leg>(order[i]);
  return m;
}

GaitMetrics measure_gait(const CpgParams& params, double mi, long long steps,
                         long long settle_steps) {
  Cpg cpg(params, mi);
  CpgInput input;
  input.mi = mi;
  GaitRecorder recorder(settle_steps);
  for (long long t = 0; t < settle_steps + steps; ++t) recorder.add(cpg.step(input));
  return recorder.metrics();
}

}  // namespace neurohex::cpg
