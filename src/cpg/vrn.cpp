#include "neurohex/cpg/vrn.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "neurohex/core/validate.hpp"

namespace neurohex::cpg {

void VrnParams::validate(std::string_view where) const {
  const std::string wh(where);
  constexpr double kHuge = std::numeric_limits<double>::max();
  require_in(wh, "w", w, -kHuge, kHuge);
  require_in(wh, "b", b, -kHuge, kHuge);
  require_in(wh, "gain_x", gain_x, -kHuge, kHuge);
  require_in(wh, "gain_y", gain_y, -kHuge, kHuge);
  require_in(wh, "gain_v", gain_v, -kHuge, kHuge);
}

double vrn_output(const VrnParams& params, double n11, double steer) {
  const double x = std::tanh(params.gain_x * n11);
  const double y = std::tanh(params.gain_y * steer);
  const double h1 = std::tanh(params.w * (x + y) + params.b);
  const double h2 = std::tanh(-params.w * (x + y) + params.b);
  const double h3 = std::tanh(params.w * (x - y) + params.b);
  const double h4 = std::tanh(-params.w * (x - y) + params.b);
  return std::tanh(params.gain_v * (h1 + h2 - h3 - h4));
}

}  // namespace neurohex::cpg
