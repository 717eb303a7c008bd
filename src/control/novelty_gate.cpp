#include "neurohex/control/novelty_gate.hpp"

#include <algorithm>
#include <cmath>

#include "neurohex/core/validate.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::control {

namespace {

StrideStats close_stride(NoveltyGateState& s, double std_floor) {
  StrideStats st;
  st.rms = std::sqrt(s.sum_sq / s.steps);
  const double mean_d = s.sum_d / s.steps;
  const double std_d = std::sqrt(std::max(0.0, s.sum_d2 / s.steps - mean_d * mean_d));
  st.nrmse = st.rms / std::max(std_d, std_floor);
  st.stance_mean = s.stance_steps > 0 ? s.sum_stance / s.stance_steps : 0.0;
  st.swing_mean = s.swing_steps > 0 ? s.sum_swing / s.swing_steps : 0.0;
  s.history[static_cast<std::size_t>(s.head)] = st;
  s.head = (s.head + 1) % kMaxGateStrides;
  if (s.count < kMaxGateStrides) ++s.count;
  s.steps = s.stance_steps = s.swing_steps = 0;
  s.sum_sq = s.sum_d = s.sum_d2 = s.sum_stance = s.sum_swing = 0.0;
  return st;
}

const StrideStats& recent(const NoveltyGateState& s, int back) {
  const int i = (s.head - 1 - back + 2 * kMaxGateStrides) % kMaxGateStrides;
  return s.history[static_cast<std::size_t>(i)];
}

/// Updates the open/closed decision at the end of a stride.
void decide(const NoveltyGateParams& p, NoveltyGateState& s, const StrideStats& st, int others_open,
            NoveltyGateOutput& out) {
  s.mismatched_run = st.rms > p.open_rms || st.nrmse > p.open_nrmse ? s.mismatched_run + 1 : 0;
  s.fitting_run = st.nrmse < p.close_nrmse ? s.fitting_run + 1 : 0;
  out.regular = strides_regular(p, s, p.open_strides);
  if (!s.open) {
    const bool recruited = p.recruit_open_legs > 0 && others_open >= p.recruit_open_legs;
    if (s.mismatched_run >= p.open_strides && (out.regular || recruited)) {
      s.open = true;
      s.open_strides = 0;
      s.fitting_run = 0;
      ++s.openings;
      out.opened = true;
    }
    return;
  }
  ++s.open_strides;
  if (s.fitting_run >= p.close_strides || s.open_strides >= p.max_open_strides) {
    s.open = false;
    s.mismatched_run = 0;
  }
}

}  // namespace

void NoveltyGateParams::validate(const std::string& where) const {
  require_in(where, "open_rms", open_rms, 0.0, 2.0, Bounds::OpenLow);
  require_in(where, "open_nrmse", open_nrmse, 0.0, 100.0, Bounds::OpenLow);
  require_in(where, "close_nrmse", close_nrmse, 0.0, 2.0, Bounds::OpenLow);
  require_in(where, "std_floor", std_floor, 0.0, 2.0, Bounds::OpenLow);
  require_in(where, "open_strides", open_strides, 2.0, kMaxGateStrides);
  require_in(where, "close_strides", close_strides, 1.0, kMaxGateStrides);
  require_in(where, "regularity", regularity, 0.0, 2.0, Bounds::OpenLow);
  require_in(where, "max_open_strides", max_open_strides, 1.0, 1.0e6);
  require_in(where, "min_stride_steps", min_stride_steps, 1.0, 1000.0);
  require_in(where, "covariance_reset", covariance_reset, 0.0, 1.0e8);
  require_in(where, "recruit_open_legs", recruit_open_legs, 0.0, kLegCount - 1.0);
}

bool strides_regular(const NoveltyGateParams& p, const NoveltyGateState& s, int n) {
  if (s.count < n) return false;
  double mean_st = 0.0, mean_sw = 0.0, mean_rms = 0.0;
  for (int k = 0; k < n; ++k) {
    mean_st += recent(s, k).stance_mean;
    mean_sw += recent(s, k).swing_mean;
    mean_rms += recent(s, k).rms;
  }
  mean_st /= n;
  mean_sw /= n;
  mean_rms /= n;
  double spread = 0.0, rms_spread = 0.0;
  for (int k = 0; k < n; ++k) {
    const auto& r = recent(s, k);
    spread += (r.stance_mean - mean_st) * (r.stance_mean - mean_st) +
              (r.swing_mean - mean_sw) * (r.swing_mean - mean_sw);
    rms_spread += (r.rms - mean_rms) * (r.rms - mean_rms);
  }
  const double size = std::hypot(mean_st, mean_sw);
  return std::sqrt(spread / n) < p.regularity * size &&
         std::sqrt(rms_spread / n) < p.regularity * mean_rms;
}

NoveltyGateOutput novelty_gate_step(const NoveltyGateParams& p, NoveltyGateState& s,
                                    const NoveltyGateInput& in) {
  NoveltyGateOutput out;
  const double e = std::isfinite(in.error) ? in.error : 0.0;
  const bool touchdown = in.stance && !s.was_stance;
  s.was_stance = in.stance;
  if (touchdown) {
    if (s.started && s.steps >= p.min_stride_steps) {
      out.stride_end = true;
      out.stride = close_stride(s, p.std_floor);
      decide(p, s, out.stride, in.others_open, out);
    } else if (!s.started) {
      s.started = true;
      s.steps = s.stance_steps = s.swing_steps = 0;
      s.sum_sq = s.sum_d = s.sum_d2 = s.sum_stance = s.sum_swing = 0.0;
    }
  }
  const double d = std::isfinite(in.target) ? in.target : 0.0;
  ++s.steps;
  s.sum_sq += e * e;
  s.sum_d += d;
  s.sum_d2 += d * d;
  if (in.stance) {
    s.sum_stance += e;
    ++s.stance_steps;
  } else {
    s.sum_swing += e;
    ++s.swing_steps;
  }
  out.open = s.open;
  return out;
}

}  // namespace neurohex::control
