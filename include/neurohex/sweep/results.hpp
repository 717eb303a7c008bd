#pragma once
/// @file results.hpp
/// The table of a sweep: one row per finished point, columns `id, index, seed`, the swept
/// parameters in spec order, then every scalar of the run's summary.json flattened with dots
/// (`rear_com_final.x_m`, `fm_nrmse.R1`), sorted by name. Rows are ordered by grid index.
#include <filesystem>
#include <string>
#include <vector>

namespace neurohex::sweep {

struct ResultRow {
  std::string id;
  std::size_t index = 0;
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> parameters;  ///< key, value
  std::vector<std::pair<std::string, std::string>> metrics;     ///< flattened summary
};

/// Reads every finished point under dir/runs/ (point.json + summary.json).
std::vector<ResultRow> collect_rows(const std::filesystem::path& dir);

/// CSV text of the rows (RFC 4180 quoting where needed).
std::string rows_to_csv(const std::vector<ResultRow>& rows);

}  // namespace neurohex::sweep
