#include "neurohex/core/validate.hpp"

#include <fmt/format.h>

#include <limits>

namespace neurohex {

namespace {
bool inside(double v, double lo, double hi, Bounds b) {
  const bool low_ok = (b == Bounds::OpenLow || b == Bounds::Open) ? v > lo : v >= lo;
  const bool high_ok = (b == Bounds::OpenHigh || b == Bounds::Open) ? v < hi : v <= hi;
  return low_ok && high_ok;
}
}  // namespace

std::string format_interval(double lo, double hi, Bounds bounds) {
  const bool open_lo = bounds == Bounds::OpenLow || bounds == Bounds::Open;
  const bool open_hi = bounds == Bounds::OpenHigh || bounds == Bounds::Open;
  return fmt::format("{}{:g}, {:g}{}", open_lo ? '(' : '[', lo, hi, open_hi ? ')' : ']');
}

void require_in(std::string_view where, std::string_view key, double value, double lo, double hi,
                Bounds bounds) {
  if (std::isfinite(value) && inside(value, lo, hi, bounds)) return;
  throw InputError(fmt::format("{}: {} = {:g} is outside the allowed range {}", where, key, value,
                               format_interval(lo, hi, bounds)));
}

void require_at_least(std::string_view where, std::string_view key, long long value, long long lo) {
  if (value >= lo) return;
  throw InputError(fmt::format("{}: {} = {} must be at least {}", where, key, value, lo));
}

void require_positive(std::string_view where, std::string_view key, double value) {
  require_in(where, key, value, 0.0, std::numeric_limits<double>::max(), Bounds::OpenLow);
}

}  // namespace neurohex
