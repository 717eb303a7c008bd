#include "neurohex/cpg/psn.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "neurohex/core/validate.hpp"

namespace neurohex::cpg {

void PsnParams::validate(std::string_view where) const {
  const std::string w(where);
  constexpr double kHuge = std::numeric_limits<double>::max();
  require_in(w, "input_bias", input_bias, -kHuge, kHuge);
  require_in(w, "w_p", w_p, -kHuge, kHuge);
  require_in(w, "w_inh", w_inh, -kHuge, kHuge);
  require_in(w, "w_hid", w_hid, -kHuge, kHuge);
  require_in(w, "b_hid", b_hid, -kHuge, kHuge);
  require_in(w, "w_out", w_out, -kHuge, kHuge);
  require_in(w, "b_out", b_out, -kHuge, kHuge);
}

void psn_step(const PsnParams& params, double p0, double p1, double i2, PsnState& state) {
  const auto& n = state.n;  // previous outputs (synchronous update)
  std::array<double, kPsnNeurons> next{};
  next[0] = std::tanh(params.input_bias - i2);
  next[1] = std::tanh(i2);
  next[2] = std::tanh(params.w_p * p0 - params.w_inh * n[0]);
  next[3] = std::tanh(params.w_p * p1 - params.w_inh * n[1]);
  next[4] = std::tanh(params.w_p * p1 - params.w_inh * n[0]);
  next[5] = std::tanh(params.w_p * p0 - params.w_inh * n[1]);
  for (std::size_t i = 6; i <= 9; ++i) {
    next[i] = std::tanh(params.w_hid * n[i - 4] + params.b_hid);
  }
  next[10] = std::tanh(params.w_out * (n[6] + n[7]) + params.b_out);
  next[11] = std::tanh(params.w_out * (n[8] + n[9]) + params.b_out);
  state.n = next;
}

}  // namespace neurohex::cpg
