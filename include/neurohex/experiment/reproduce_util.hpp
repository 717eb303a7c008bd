#pragma once
/// @file reproduce_util.hpp
/// Small tools of `neurohex reproduce`: a parallel loop, CSV column extraction, plot calls,
/// Markdown helpers.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace neurohex::experiment::repro {

/// Calls f(0 … n−1) on `threads` threads; rethrows the first exception after all joined.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f);

/// The named columns of a CSV text with a header row (NumericalError naming a missing one).
std::map<std::string, std::vector<double>> csv_columns(const std::string& csv,
                                                       const std::vector<std::string>& names);

/// Runs `python script csv png`; true when it exited 0 and the PNG exists.
bool run_plot(const std::string& python, const std::filesystem::path& script,
              const std::filesystem::path& csv, const std::filesystem::path& png);

/// Progress line on stderr ("[reproduce 12 s] message") when enabled.
void progress_line(bool enabled, const std::string& message);

/// "3/5", a number with `digits` decimals or "–" for NaN.
std::string fraction(int k, int n);
std::string number(double v, int digits);

/// Median of the values (NaN when empty).
double median(std::vector<double> v);

}  // namespace neurohex::experiment::repro
