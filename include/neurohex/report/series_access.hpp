#pragma once
/// @file series_access.hpp
/// The one place the report reads a run's recorded time series.
#include <string>
#include <vector>

#include "neurohex/experiment/runner.hpp"

namespace neurohex::report {

/// The named recorded signals of a run, one vector per name, in the order asked. InputError
/// naming a signal the run did not record.
std::vector<std::vector<double>> series_columns(const experiment::RunResult& run,
                                                const std::vector<std::string>& names);

}  // namespace neurohex::report
