#pragma once
/// @file points.hpp
/// Per-point aggregates of a sweep (`neurohex sweep report DIR`): the rows of results.csv that
/// share every swept parameter value are one point; for each, the number of runs (seeds), how
/// many succeeded, the success rate and the median success time of the successful runs.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "neurohex/sweep/results.hpp"

namespace neurohex::sweep {

struct PointSummary {
  std::vector<std::pair<std::string, std::string>> parameters;  ///< key, value (spec order)
  int runs = 0;
  int successes = 0;  ///< runs whose summary says "success": true
  int judged = 0;     ///< runs with a success criterion (not flat)
  std::optional<double> median_success_time_s;

  /// successes / judged, or nothing when no run had a criterion.
  std::optional<double> success_rate() const;
};

/// Groups rows by their parameter values, in the order the points first appear (grid order).
std::vector<PointSummary> summarise_points(const std::vector<ResultRow>& rows);

/// CSV: the parameters, then runs, judged, successes, success_rate, median_success_time_s.
std::string points_to_csv(const std::vector<PointSummary>& points);

}  // namespace neurohex::sweep
