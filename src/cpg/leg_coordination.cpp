#include "neurohex/cpg/leg_coordination.hpp"

#include <limits>
#include <string>

#include <fmt/format.h>

#include "neurohex/core/validate.hpp"

namespace neurohex::cpg {

namespace {

constexpr int kLongestDelay = DelayLine<>::capacity() - 1;

void require_delays(const std::string& where, std::string_view key,
                    const std::array<int, kLegCount>& delays, int extra) {
  for (const Leg leg : kAllLegs) {
    const int d = delays[static_cast<std::size_t>(leg_index(leg))];
    const std::string k = fmt::format("{}.{}", key, leg_name(leg));
    require_in(where, k, d, 0.0, kLongestDelay - extra);
  }
}

}  // namespace

void LegCoordinationParams::validate(std::string_view where) const {
  const std::string w(where);
  constexpr double kHuge = std::numeric_limits<double>::max();
  require_in(w, "tc_extra_delay", tc_extra_delay, 0.0, kLongestDelay);
  require_delays(w, "tc_delay", tc_delay, tc_extra_delay);
  require_delays(w, "ctr_delay", ctr_delay, 0);
  require_delays(w, "fti_delay", fti_delay, 0);
  for (std::size_t i = 0; i < fti_scale.size(); ++i) {
    require_in(w, fmt::format("fti_scale[{}]", i), fti_scale[i], -kHuge, kHuge);
  }
  require_in(w, "swing_rise_threshold", swing_rise_threshold, 0.0, 2.0);
  require_in(w, "stance_ctr", stance_ctr, -1.0, 1.0);
}

namespace {

void push_premotor(const PremotorSignals& premotor, LegCoordinationState& state) {
  state.tc_right.push(premotor.tc_right);
  state.tc_left.push(premotor.tc_left);
  state.ctr.push(premotor.ctr);
  state.fti_front_hind.push(premotor.fti_front_hind);
  state.fti_middle.push(premotor.fti_middle);
}

/// Delayed, scaled and steered signals of one leg, with the stance clamp applied.
LegSignals leg_signals(const LegCoordinationParams& params, Leg leg, double steer_left,
                       double steer_right, LegCoordinationState& state) {
  const auto i = static_cast<std::size_t>(leg_index(leg));
  const auto position = static_cast<std::size_t>(leg_position(leg));
  const bool left = is_left(leg);
  LegSignals s;
  const int tc_delay = params.tc_delay[i] + params.tc_extra_delay;
  s.tc = left ? state.tc_left.at(tc_delay) : state.tc_right.at(tc_delay);
  const DelayLine<>& fti_line = is_middle(leg) ? state.fti_middle : state.fti_front_hind;
  const double steer = left ? steer_left : steer_right;
  s.fti = fti_line.at(params.fti_delay[i]) * params.fti_scale[position] * (-steer);
  s.ctr_unclamped = state.ctr.at(params.ctr_delay[i]);
  const double rise = s.ctr_unclamped - state.previous_ctr[i];
  state.previous_ctr[i] = s.ctr_unclamped;
  s.stance = !(rise > params.swing_rise_threshold);
  s.ctr = s.stance ? params.stance_ctr : s.ctr_unclamped;
  return s;
}

}  // namespace

std::array<LegSignals, kLegCount> coordinate_legs(const LegCoordinationParams& params,
                                                  const PremotorSignals& premotor,
                                                  double steer_left, double steer_right,
                                                  LegCoordinationState& state) {
  push_premotor(premotor, state);
  std::array<LegSignals, kLegCount> legs{};
  for (const Leg leg : kAllLegs) {
    legs[static_cast<std::size_t>(leg_index(leg))] =
        leg_signals(params, leg, steer_left, steer_right, state);
  }
  return legs;
}

}  // namespace neurohex::cpg
