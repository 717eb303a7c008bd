#pragma once
/// @file vrn.hpp
/// Velocity regulating network (VRN, model.md §2.5, [ref]): a 4-hidden-neuron network that
/// approximates the product of its inputs x = tanh(g_x·n11) and y = tanh(g_y·I), so the input I
/// scales (and for I > 0 inverts) the TC amplitude of one body side. One VRN per side: the left
/// one reads I3, the right one I4; I = −1 walks straight forward.
///
///     h1 = tanh( W(x+y) + B)   h2 = tanh(−W(x+y) + B)
///     h3 = tanh( W(x−y) + B)   h4 = tanh(−W(x−y) + B)
///     v  = tanh(g_v·(h1 + h2 − h3 − h4))
#include <string_view>

#include "neurohex/core/fields.hpp"

namespace neurohex::cpg {

struct VrnParams {
  double w = 1.7246;     ///< W (model.md §2.5: 1.7246)
  double b = -2.48285;   ///< B (model.md §2.5: −2.48285)
  double gain_x = 1.75;  ///< g_x on n11 (model.md §2.5: 1.75)
  double gain_y = 5.0;   ///< g_y on the steering input (model.md §2.5: 5)
  double gain_v = 0.5;   ///< g_v on the output sum (model.md §2.5: 0.5)

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(w, b, gain_x, gain_y, gain_v)
};

/// Output v of one VRN for PSN output n11 and steering input `steer` (I3 or I4). Stateless.
double vrn_output(const VrnParams& params, double n11, double steer);

}  // namespace neurohex::cpg
