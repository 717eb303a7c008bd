#include "neurohex/cpg/so2_oscillator.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "neurohex/core/validate.hpp"

namespace neurohex::cpg {

namespace {
constexpr double kHuge = std::numeric_limits<double>::max();
}

void So2Params::validate(std::string_view where) const {
  const std::string w(where);
  require_positive(w, "w_self", w_self);
  require_in(w, "w_cross", w_cross, -kHuge, kHuge);
  require_in(w, "initial_output[0]", initial_output[0], -1.0, 1.0, Bounds::Open);
  require_in(w, "initial_output[1]", initial_output[1], -1.0, 1.0, Bounds::Open);
}

So2State make_so2_state(const So2Params& params) {
  return So2State{params.initial_output};
}

void so2_step(const So2Params& params, double mi, So2State& state) {
  const double o1 = state.output[0];
  const double o2 = state.output[1];
  const double cross = params.w_cross + mi;
  state.output[0] = std::tanh(params.w_self * o1 + cross * o2);
  state.output[1] = std::tanh(params.w_self * o2 - cross * o1);
}

}  // namespace neurohex::cpg
