#include "neurohex/experiment/series_log.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iterator>

namespace neurohex::experiment {

namespace {

constexpr std::size_t kBytesPerRow = 2000;  // reserve estimate (with the adaptive columns)

class NameCollector final : public SignalVisitor {
 public:
  void operator()(const Signal& signal, std::string_view item, double /*value*/) override {
    names.push_back(column_name(signal, item));
  }
  std::vector<std::string> names;
};

/// Appends the CSV cells of a row to `text` and the values to `row`.
class RowWriter final : public SignalVisitor {
 public:
  RowWriter(std::string& text, std::vector<double>& row) : text_(text), row_(row) {}
  void operator()(const Signal& signal, std::string_view /*item*/, double value) override {
    auto out = std::back_inserter(text_);
    if (!row_.empty()) text_ += ',';
    switch (signal.format) {
      case SignalFormat::Integer:
        fmt::format_to(out, "{}", static_cast<long long>(value));
        break;
      case SignalFormat::Fixed3:
        fmt::format_to(out, "{:.3f}", value);
        break;
      case SignalFormat::Fixed4:
        fmt::format_to(out, "{:.4f}", value);
        break;
      case SignalFormat::Fixed5:
        fmt::format_to(out, "{:.5f}", value);
        break;
      case SignalFormat::Fixed6:
        fmt::format_to(out, "{:.6f}", value);
        break;
      case SignalFormat::General4:
        fmt::format_to(out, "{:.4g}", value);
        break;
      case SignalFormat::General5:
        fmt::format_to(out, "{:.5g}", value);
        break;
    }
    row_.push_back(value);
  }

 private:
  std::string& text_;
  std::vector<double>& row_;
};

}  // namespace

std::vector<std::string> series_columns(const Agent* agent) {
  NameCollector names;
  visit_step_signals(StepRecord{}, names);
  if (agent) agent->signals(names);
  return std::move(names.names);
}

SeriesLog::SeriesLog(long reserve_steps, const Agent* agent) : series_(series_columns(agent)) {
  const auto rows = static_cast<std::size_t>(reserve_steps);
  text_.reserve(rows * kBytesPerRow);
  series_.reserve(rows);
  row_.reserve(series_.names().size());
  text_ = fmt::format("{}\n", fmt::join(series_.names(), ","));
}

void SeriesLog::add(const StepRecord& record, const Agent* agent) {
  row_.clear();
  RowWriter writer(text_, row_);
  visit_step_signals(record, writer);
  if (agent) agent->signals(writer);
  text_ += '\n';
  series_.add_row(row_);
  ++rows_;
}

}  // namespace neurohex::experiment
