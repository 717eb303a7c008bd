#include "neurohex/reservoir/intrinsic_plasticity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace neurohex::reservoir {

namespace {
/// (y'/λ)^k, with the common k = 2 case spared a call to pow (it runs in every online step).
double weibull_power(double ratio, double shape) {
  return shape == 2.0 ? ratio * ratio : std::pow(ratio, shape);
}
}  // namespace

double weibull_bias_step(double eta, double y, double shape, double scale) {
  const double y01 = 0.5 * (1.0 + y);
  const double grad =
      2.0 * y + 2.0 * (1.0 - y01) * (shape * weibull_power(y01 / scale, shape) - (shape - 1.0));
  return -eta * grad;
}

double gaussian_bias_step(double eta, double y, double mean, double std_dev) {
  const double var = std_dev * std_dev;
  return -eta * (-mean / var + (y / var) * (2.0 * var + 1.0 - y * y + mean * y));
}

double triesch_bias_step(double eta, double y, double mu) {
  return eta * (1.0 - (2.0 + 1.0 / mu) * y + y * y / mu);
}

double ip_bias_step(const IpParams& ip, double y) {
  switch (ip.rule) {
    case IpRule::Weibull:
      return weibull_bias_step(ip.eta, y, ip.weibull_shape, ip.weibull_scale);
    case IpRule::Gaussian:
      return gaussian_bias_step(ip.eta, y, ip.gaussian_mean, ip.gaussian_std);
    case IpRule::Off:
      break;
  }
  return 0.0;
}

void adapt_intrinsic(const IpParams& ip, Reservoir& reservoir) {
  if (ip.rule == IpRule::Off) return;
  const auto& z = reservoir.net_input();
  const auto& y = reservoir.activation();
  auto& a = reservoir.gain();
  auto& b = reservoir.bias();
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double db = ip_bias_step(ip, y[i]);
    const double da = ip.eta / a[i] + db * z[i];
    b[i] = std::clamp(b[i] + db, -ip.max_abs_bias, ip.max_abs_bias);
    a[i] = std::clamp(a[i] + da, ip.min_gain, ip.max_gain);
  }
}

double ip_target_density(const IpParams& ip, double y) {
  switch (ip.rule) {
    case IpRule::Weibull: {
      const double y01 = 0.5 * (1.0 + y);
      if (y01 <= 0.0) return 0.0;
      const double k = ip.weibull_shape;
      const double r = y01 / ip.weibull_scale;
      const double pdf01 =
          (k / ip.weibull_scale) * std::pow(r, k - 1.0) * std::exp(-std::pow(r, k));
      return 0.5 * pdf01;
    }
    case IpRule::Gaussian: {
      const double s = ip.gaussian_std;
      const double d = (y - ip.gaussian_mean) / s;
      return std::exp(-0.5 * d * d) / (s * std::sqrt(2.0 * std::numbers::pi));
    }
    case IpRule::Off:
      break;
  }
  return 0.0;
}

}  // namespace neurohex::reservoir
