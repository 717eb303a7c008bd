#pragma once
/// @file psn.hpp
/// Phase switching network (PSN, 12 neurons, model.md §2.4, [ref]). Input I2 = 1 walks forward,
/// I2 = 0 switches the phase of the two PCPG signals (backward walking).
///
///     n0 = tanh(b_in − I2)                   n1 = tanh(I2)
///     n2 = tanh(w_p·p0 − w_inh·n0)           n3 = tanh(w_p·p1 − w_inh·n1)
///     n4 = tanh(w_p·p1 − w_inh·n0)           n5 = tanh(w_p·p0 − w_inh·n1)
///     n6..n9 = tanh(w_hid·n2..n5 + b_hid)
///     n10 = tanh(w_out·n6 + w_out·n7 + b_out)   n11 = tanh(w_out·n8 + w_out·n9 + b_out)
///
/// Neurons read the previous step's outputs of other neurons (synchronous update); p0, p1 and
/// I2 are this step's inputs.
#include <array>
#include <string_view>

#include "neurohex/core/fields.hpp"

namespace neurohex::cpg {

inline constexpr int kPsnNeurons = 12;

struct PsnParams {
  double input_bias = 1.0;  ///< b_in of n0 (model.md §2.4: tanh(1 − I2))
  double w_p = 0.5;         ///< PCPG → n2..n5 (model.md §2.4: 0.5)
  double w_inh = 5.0;       ///< inhibition n0/n1 → n2..n5 (model.md §2.4: 5)
  double w_hid = 0.5;       ///< n2..n5 → n6..n9 (model.md §2.4: 0.5)
  double b_hid = 0.5;       ///< bias of n6..n9 (model.md §2.4: 0.5)
  double w_out = 3.0;       ///< n6..n9 → n10, n11 (model.md §2.4: 3)
  double b_out = -1.35;     ///< bias of n10, n11 (model.md §2.4: −1.35)

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(input_bias, w_p, w_inh, w_hid, b_hid, w_out, b_out)
};

/// Outputs of the 12 neurons; n10 drives the middle-leg FTi, n11 the CTr and front/hind FTi.
struct PsnState {
  std::array<double, kPsnNeurons> n{};
};

/// Advances the PSN one step with PCPG outputs p0, p1 and input I2.
void psn_step(const PsnParams& params, double p0, double p1, double i2, PsnState& state);

}  // namespace neurohex::cpg
