#include "neurohex/report/format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace neurohex::report {

std::string fraction(int k, int n) {
  return fmt::format("{}/{}", k, n);
}

std::string number(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  return fmt::format("{:.{}f}", v, digits);
}

double median(std::vector<double> v) {
  std::erase_if(v, [](double x) { return !std::isfinite(x); });
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

void progress_line(bool enabled, const std::string& message) {
  static const auto start = std::chrono::steady_clock::now();
  if (!enabled) return;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(stderr, "[reproduce {:5.0f} s] {}\n", s, message);
}

}  // namespace neurohex::report
