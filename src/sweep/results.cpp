#include "neurohex/sweep/results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/sweep/runner.hpp"

namespace neurohex::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
std::string scalar_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "";
  return v.dump();
}

void flatten(const json& v, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (v.is_object()) {
    for (const auto& [k, child] : v.items())
      flatten(child, prefix.empty() ? k : prefix + "." + k, out);
  } else if (!v.is_array()) {
    out.emplace_back(prefix, scalar_text(v));
  }
}

json read_json(const fs::path& path) {
  try {
    return json::parse(read_text_file(path));
  } catch (const json::parse_error& e) {
    throw InputError(fmt::format("{}: not valid JSON: {}", path.string(), e.what()));
  }
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

ResultRow read_row(const fs::path& run) {
  const json point = read_json(run / "point.json");
  ResultRow row;
  row.id = point.at("id").get<std::string>();
  row.index = point.at("index").get<std::size_t>();
  row.seed = point.at("seed").get<std::uint64_t>();
  for (const auto& kv : point.at("parameters")) {
    row.parameters.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
  }
  flatten(read_json(run / "summary.json"), "", row.metrics);
  return row;
}
}  // namespace

std::optional<ResultRow> read_complete_run(const fs::path& run_dir) {
  try {
    return read_row(run_dir);
  } catch (const InputError&) {  // missing or not JSON: a run that did not finish writing
    return std::nullopt;
  } catch (const json::exception&) {  // JSON, but not a point.json (missing or mistyped key)
    return std::nullopt;
  }
}

std::vector<ResultRow> collect_rows(const fs::path& dir) {
  std::vector<ResultRow> rows;
  const fs::path runs = dir / "runs";
  if (!fs::is_directory(runs)) {
    throw InputError(fmt::format("{}: not a sweep folder (no runs/ inside)", dir.string()));
  }
  for (const auto& entry : fs::directory_iterator(runs)) {
    const auto name = entry.path().filename().string();
    if (name.empty() || name.front() == '.') continue;  // temporary and crashed runs
    if (auto row = read_complete_run(entry.path())) rows.push_back(std::move(*row));
  }
  return rows;
}

std::string rows_to_csv(const std::vector<ResultRow>& rows) {
  std::vector<std::string> params;
  std::set<std::string> metric_set;
  for (const auto& r : rows) {
    for (const auto& [k, v] : r.parameters) {
      if (std::find(params.begin(), params.end(), k) == params.end()) params.push_back(k);
    }
    for (const auto& [k, v] : r.metrics) metric_set.insert(k);
  }
  // A summary value named like a fixed or parameter column would give two columns of one name.
  for (const auto& fixed : {"id", "index", "seed"}) metric_set.erase(fixed);
  for (const auto& p : params) metric_set.erase(p);
  std::string csv = "id,index,seed";
  const auto add = [&csv](const std::string& field) {
    csv += ',';
    csv += csv_field(field);
  };
  for (const auto& p : params) add(p);
  for (const auto& m : metric_set) add(m);
  csv += '\n';
  for (const auto& r : rows) {
    const std::map<std::string, std::string> pv(r.parameters.begin(), r.parameters.end());
    const std::map<std::string, std::string> mv(r.metrics.begin(), r.metrics.end());
    csv += fmt::format("{},{},{}", r.id, r.index, r.seed);
    for (const auto& p : params) add(pv.count(p) ? pv.at(p) : std::string());
    for (const auto& m : metric_set) add(mv.count(m) ? mv.at(m) : std::string());
    csv += '\n';
  }
  return csv;
}

std::size_t write_results(const std::vector<fs::path>& dirs, const fs::path& out_dir) {
  std::map<std::string, ResultRow> unique;
  for (const auto& d : dirs) {
    for (auto& r : collect_rows(d)) unique.emplace(r.id, std::move(r));
  }
  std::vector<ResultRow> rows;
  for (auto& [id, r] : unique) rows.push_back(std::move(r));
  std::sort(rows.begin(), rows.end(), [](const ResultRow& a, const ResultRow& b) {
    return a.index != b.index ? a.index < b.index : a.id < b.id;
  });
  fs::create_directories(out_dir);
  write_file_atomically(out_dir / "results.csv", rows_to_csv(rows));
  return rows.size();
}

}  // namespace neurohex::sweep
