#pragma once
/// @file pcpg.hpp
/// CPG post-processing (PCPG, model.md §2.3, [ref]): turns one oscillator output into an asymmetric
/// sawtooth with a short rise (≈ 16 % of the period: the swing) and a long fall (the stance).
///
/// A step neuron s = +1 while o ≥ threshold, else −1. The layer counts the steps spent in the
/// current state (1 on the first step of a state) and remembers, at each change, the length of
/// the phase that just ended (Δup, Δdown). Output, clipped to [−1, 1]:
///     rising ramp   p = 2·count/Δup − 1     while s = +1
///     falling ramp  p = 1 − 2·count/Δdown   while s = −1
#include <string_view>

#include "neurohex/core/fields.hpp"

namespace neurohex::cpg {

struct PcpgParams {
  double threshold = 0.85;  ///< step-neuron threshold on o (model.md §2.3: 0.85)
  /// Phase lengths assumed before the first phase has been measured (steps) [choose]: 1 makes
  /// the first ramp saturate at once instead of dividing by zero.
  int initial_phase_steps = 1;

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(threshold, initial_phase_steps)
};

/// State of one post-processing channel.
struct PcpgState {
  bool up = false;       ///< step neuron s = +1
  int count = 0;         ///< steps spent in the current state
  int up_steps = 1;      ///< Δup: length of the last finished s = +1 phase
  int down_steps = 1;    ///< Δdown: length of the last finished s = −1 phase
  double output = -1.0;  ///< p in [−1, 1]
};

PcpgState make_pcpg_state(const PcpgParams& params);

/// Feeds one oscillator output o; returns and stores p.
double pcpg_step(const PcpgParams& params, double o, PcpgState& state);

}  // namespace neurohex::cpg
