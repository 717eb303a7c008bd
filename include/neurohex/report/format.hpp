#pragma once
/// @file format.hpp
/// Small text and number helpers of the report.
#include <string>
#include <vector>

namespace neurohex::report {

/// "3/5".
std::string fraction(int k, int n);
/// A number with `digits` decimals, or "–" when not finite.
std::string number(double v, int digits);
/// Median of the finite values (NaN when there are none).
double median(std::vector<double> v);
/// Progress line on stderr ("[reproduce 12 s] message") when enabled.
void progress_line(bool enabled, const std::string& message);

}  // namespace neurohex::report
