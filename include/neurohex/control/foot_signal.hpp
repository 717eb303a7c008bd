#pragma once
/// @file foot_signal.hpp
/// Foot-contact preprocessing and the forward-model error of model.md §3.5:
///     s(t) = 1 − 2·f(t)                (+1 = no contact, −1 = loaded)
///     d(t) = (1 − α_d)·s(t) + α_d·d(t−1)   (target of the forward model, α_d = 0.8)
///     e(t) = d(t) − ŷ(t)               (+ in stance: lost ground; − in swing: hit something)
///     ē(t) = α_e·ē(t−1) + (1 − α_e)·e(t)   (α_e = 0.95)
#include <string>
#include <string_view>

#include "neurohex/core/fields.hpp"

namespace neurohex::control {

/// Filter constants of model.md §3.5.
struct FootSignalParams {
  double target_retention = 0.8;  ///< α_d: weight of d(t−1) in the target low-pass [model.md §3.5]
  double error_retention = 0.95;  ///< α_e: weight of ē(t−1) in the error low-pass [model.md §3.5]

  /// Throws InputError unless both retentions lie in [0, 1).
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(target_retention, error_retention)
};

/// Filter memory of one leg.
struct FootSignalState {
  double target = -1.0;         ///< d(t−1); starts loaded (robot standing)
  double error = 0.0;           ///< e(t−1), unfiltered
  double filtered_error = 0.0;  ///< ē(t−1)
};

/// The contact signal s = 1 − 2f (f clipped to [0, 1]; a non-finite f counts as no contact).
double contact_to_signal(double foot_contact);

/// Advances the target low-pass with a new foot contact f and returns d(t).
double foot_target_step(const FootSignalParams& params, FootSignalState& state,
                        double foot_contact);

/// Records e(t) = d(t) − ŷ(t), advances ē and returns ē(t). Call after foot_target_step.
double foot_error_step(const FootSignalParams& params, FootSignalState& state, double prediction);

}  // namespace neurohex::control
