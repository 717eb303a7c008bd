#pragma once
/// @file so2_oscillator.hpp
/// The rhythm generator of the CPG layer: a two-neuron SO(2) oscillator whose frequency is set
/// by the modulatory input MI (model.md §2.1, [ref] Pasemann et al. 2003, Manoonpong et al. 2013).
///
///     a1(t+1) = w_self·o1(t) + (w_cross + MI)·o2(t)
///     a2(t+1) = w_self·o2(t) − (w_cross + MI)·o1(t)
///     oi = tanh(ai),   o(0) = initial_output
///
/// The period (in control steps) falls as MI grows: 106.6 at MI 0.02, 30.4 at MI 0.18.
#include <array>
#include <string_view>

#include "neurohex/core/fields.hpp"

namespace neurohex::cpg {

/// Fixed weights of the oscillator (model.md §2.1).
struct So2Params {
  double w_self = 1.4;    ///< self-excitation (model.md §2.1: 1.4)
  double w_cross = 0.18;  ///< cross weight before MI (model.md §2.1: 0.18)
  std::array<double, 2> initial_output{0.1, 0.1};  ///< o(0) (model.md §2.1: (0.1, 0.1))

  /// Throws InputError naming `where` and the key when a value is not finite or w_self ≤ 0.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(w_self, w_cross, initial_output)
};

/// Outputs o1, o2 of the oscillator (the activations are not needed: o = tanh(a)).
struct So2State {
  std::array<double, 2> output{0.1, 0.1};
};

/// The state at t = 0.
So2State make_so2_state(const So2Params& params);

/// Advances the oscillator by one control step with modulatory input `mi`.
void so2_step(const So2Params& params, double mi, So2State& state);

}  // namespace neurohex::cpg
