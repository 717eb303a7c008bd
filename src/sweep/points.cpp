#include "neurohex/sweep/points.hpp"

#include <algorithm>
#include <string_view>

#include "neurohex/core/error.hpp"

namespace neurohex::sweep {
namespace {

std::optional<std::string> metric(const ResultRow& row, std::string_view name) {
  for (const auto& [key, value] : row.metrics) {
    if (key == name) return value;
  }
  return std::nullopt;
}

std::optional<double> median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 == 1 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

std::string number(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string q = "\"";
  for (const char ch : text) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

}  // namespace

std::optional<double> PointSummary::success_rate() const {
  if (judged == 0) return std::nullopt;
  return static_cast<double>(successes) / static_cast<double>(judged);
}

std::vector<PointSummary> summarise_points(const std::vector<ResultRow>& unordered) {
  std::vector<ResultRow> rows = unordered;  // grid order: the points appear as the grid has them
  std::stable_sort(rows.begin(), rows.end(),
                   [](const ResultRow& a, const ResultRow& b) { return a.index < b.index; });
  std::vector<PointSummary> points;
  std::vector<std::vector<double>> times;
  for (const auto& row : rows) {
    auto it = std::find_if(points.begin(), points.end(), [&row](const PointSummary& p) {
      return p.parameters == row.parameters;
    });
    if (it == points.end()) {
      points.push_back({row.parameters, 0, 0, 0, std::nullopt});
      times.emplace_back();
      it = points.end() - 1;
    }
    auto& t = times[static_cast<std::size_t>(it - points.begin())];
    ++it->runs;
    const auto success = metric(row, "success");
    if (success == "true" || success == "false") ++it->judged;
    if (success == "true") {
      ++it->successes;
      if (const auto s = metric(row, "success_time_s"); s && !s->empty())
        t.push_back(std::stod(*s));
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i)
    points[i].median_success_time_s = median(times[i]);
  return points;
}

std::string points_to_csv(const std::vector<PointSummary>& points) {
  std::string csv;
  if (!points.empty()) {
    for (const auto& [key, value] : points.front().parameters) csv += csv_field(key) + ",";
  }
  csv += "runs,judged,successes,success_rate,median_success_time_s\n";
  for (const auto& p : points) {
    for (const auto& [key, value] : p.parameters) csv += csv_field(value) + ",";
    const auto rate = p.success_rate();
    csv += std::to_string(p.runs) + "," + std::to_string(p.judged) + "," +
           std::to_string(p.successes) + "," + (rate ? number(*rate) : "") + "," +
           (p.median_success_time_s ? number(*p.median_success_time_s) : "") + "\n";
  }
  return csv;
}

}  // namespace neurohex::sweep
