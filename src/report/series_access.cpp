#include "neurohex/report/series_access.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "neurohex/core/error.hpp"

namespace neurohex::report {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}
}  // namespace

// The run's series is only available as its CSV text until the typed series lands in RunResult.
std::vector<std::vector<double>> series_columns(const experiment::RunResult& run,
                                                const std::vector<std::string>& names) {
  std::stringstream in(run.series_csv);
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  std::vector<std::size_t> index;
  for (const auto& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it == header.end()) throw NumericalError(fmt::format("series CSV has no column {}", n));
    index.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  std::vector<std::vector<double>> out(names.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split(line);
    for (std::size_t k = 0; k < names.size(); ++k)
      out[k].push_back(index[k] < cells.size() ? std::strtod(cells[index[k]].c_str(), nullptr)
                                               : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

}  // namespace neurohex::report
