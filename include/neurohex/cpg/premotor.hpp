#pragma once
/// @file premotor.hpp
/// Premotor neurons (model.md §2.6, [ref]): computed once per step for the right hind leg R3; every
/// other leg reads delayed copies of them (leg_coordination.hpp).
///
///     TC_right = tanh(g_tc·v_right)          TC_left = tanh(g_tc·v_left)
///     CTr      = tanh(g_ctr·n11 + b)
///     FTi_fh   = tanh(g_fti_fh·n11 + b)      (front and hind legs)
///     FTi_mid  = tanh(g_fti_mid·n10 + b)     (middle legs)
#include <string_view>

#include "neurohex/core/fields.hpp"

namespace neurohex::cpg {

struct PremotorParams {
  double gain_tc = -2.5;      ///< g_tc on the VRN output (model.md §2.6: −2.5)
  double gain_ctr = 5.0;      ///< g_ctr on n11 (model.md §2.6: 5)
  double gain_fti_fh = -5.0;  ///< g_fti_fh on n11 (model.md §2.6: −5)
  double gain_fti_mid = 5.0;  ///< g_fti_mid on n10 (model.md §2.6: 5)
  double bias = -0.5;         ///< b of CTr and FTi neurons (model.md §2.6: −0.5)

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(gain_tc, gain_ctr, gain_fti_fh, gain_fti_mid, bias)
};

/// The five premotor signals of one step, in network units (−1…1).
struct PremotorSignals {
  double tc_right = 0.0;
  double tc_left = 0.0;
  double ctr = 0.0;
  double fti_front_hind = 0.0;
  double fti_middle = 0.0;
};

/// Premotor signals from the PSN outputs n10, n11 and the VRN outputs of both sides.
PremotorSignals premotor_signals(const PremotorParams& params, double n10, double n11,
                                 double v_left, double v_right);

}  // namespace neurohex::cpg
