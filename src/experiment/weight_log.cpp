#include "neurohex/experiment/weight_log.hpp"

#include <fmt/format.h>

#include <charconv>
#include <sstream>

#include "neurohex/core/error.hpp"

namespace neurohex::experiment {

namespace {

constexpr int kFixedColumns = 3;  // step, gait, output

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

template <class T>
T number_cell(const std::string& cell, std::string_view where, long line) {
  T v{};
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (ec != std::errc() || end != cell.data() + cell.size())
    throw InputError(
        fmt::format("{}: line {}: '{}' is not a number (a weight log written by "
                    "'neurohex train' has step,gait,output,w0,...)",
                    where, line, cell));
  return v;
}

}  // namespace

std::string weight_log_csv(const WeightLog& log) {
  std::string csv = "step,gait,output";
  for (int k = 0; k < log.size; ++k) csv += fmt::format(",w{}", k);
  csv += '\n';
  for (const auto& s : log.samples) {
    csv += fmt::format("{},{},{}", s.step, cpg::gait_name(s.gait), s.output);
    for (const double w : s.w) csv += fmt::format(",{:.6g}", w);
    csv += '\n';
  }
  return csv;
}

WeightLog parse_weight_log(const std::string& csv, std::string_view where) {
  std::stringstream in(csv);
  std::string line;
  WeightLog log;
  if (!std::getline(in, line)) throw InputError(fmt::format("{}: empty weight log", where));
  log.size = static_cast<int>(cells(line).size()) - kFixedColumns;
  if (log.size < 1)
    throw InputError(fmt::format("{}: line 1: header '{}' has no weight columns", where, line));
  for (long n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const auto c = cells(line);
    if (static_cast<int>(c.size()) != log.size + kFixedColumns)
      throw InputError(fmt::format("{}: line {}: {} cells, the header has {}", where, n, c.size(),
                                   log.size + kFixedColumns));
    WeightSample s;
    s.step = number_cell<long>(c[0], where, n);
    try {
      s.gait = cpg::parse_gait(c[1]);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: line {}: {}", where, n, untagged(e.what())));
    }
    s.output = number_cell<int>(c[2], where, n);
    for (std::size_t k = kFixedColumns; k < c.size(); ++k)
      s.w.push_back(number_cell<double>(c[k], where, n));
    log.samples.push_back(std::move(s));
  }
  return log;
}

}  // namespace neurohex::experiment
