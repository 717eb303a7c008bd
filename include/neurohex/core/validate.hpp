#pragma once
/// @file validate.hpp
/// Range checks that produce one clear message: "<where>: <key> = <value> is outside <range>".
#include <cmath>
#include <string>
#include <string_view>

#include "neurohex/core/error.hpp"

namespace neurohex {

/// How the ends of an interval count.
enum class Bounds { Closed, OpenLow, OpenHigh, Open };

/// Formats an interval, e.g. "(0, 1]".
std::string format_interval(double lo, double hi, Bounds bounds);

/// Throws InputError unless value is finite and inside the interval.
void require_in(std::string_view where, std::string_view key, double value, double lo, double hi,
                Bounds bounds = Bounds::Closed);

/// Throws InputError unless value ≥ lo (integers).
void require_at_least(std::string_view where, std::string_view key, long long value, long long lo);

/// Throws InputError unless value is finite and > 0.
void require_positive(std::string_view where, std::string_view key, double value);

}  // namespace neurohex
