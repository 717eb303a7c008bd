#include "neurohex/cpg/premotor.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "neurohex/core/validate.hpp"

namespace neurohex::cpg {

void PremotorParams::validate(std::string_view where) const {
  const std::string w(where);
  constexpr double kHuge = std::numeric_limits<double>::max();
  require_in(w, "gain_tc", gain_tc, -kHuge, kHuge);
  require_in(w, "gain_ctr", gain_ctr, -kHuge, kHuge);
  require_in(w, "gain_fti_fh", gain_fti_fh, -kHuge, kHuge);
  require_in(w, "gain_fti_mid", gain_fti_mid, -kHuge, kHuge);
  require_in(w, "bias", bias, -kHuge, kHuge);
}

PremotorSignals premotor_signals(const PremotorParams& params, double n10, double n11,
                                 double v_left, double v_right) {
  PremotorSignals s;
  s.tc_right = std::tanh(params.gain_tc * v_right);
  s.tc_left = std::tanh(params.gain_tc * v_left);
  s.ctr = std::tanh(params.gain_ctr * n11 + params.bias);
  s.fti_front_hind = std::tanh(params.gain_fti_fh * n11 + params.bias);
  s.fti_middle = std::tanh(params.gain_fti_mid * n10 + params.bias);
  return s;
}

}  // namespace neurohex::cpg
