#include "neurohex/core/series_io.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex {

namespace {
/// Largest input file read [choose: 1 GiB; the recordings are < 1 MB, a weights file of six
/// N = 1000 reservoirs ≈ 150 MB; anything larger is a wrong path, not a project file].
constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{1} << 30U;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

double parse_value(std::string_view field, std::string_view source, std::size_t line_no) {
  double value = 0.0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec != std::errc() || ptr != end) {
    throw InputError(fmt::format("{}:{}: not a number: '{}'", source, line_no, printable(field)));
  }
  if (!std::isfinite(value)) {
    throw InputError(fmt::format("{}:{}: value '{}' is not finite (NaN or Inf are not allowed)",
                                 source, line_no, printable(field)));
  }
  return value;
}

/// Collects the lines of text, dropping trailing empty ones.
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto nl = text.find('\n', start);
    const auto stop = nl == std::string_view::npos ? text.size() : nl;
    lines.push_back(text.substr(start, stop - start));
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();
  return lines;
}
}  // namespace

std::vector<double> parse_series(std::string_view text, std::string_view source) {
  const auto lines = split_lines(text);
  if (lines.empty()) throw InputError(fmt::format("{}: the file holds no values", source));
  std::vector<double> values;
  values.reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto field = trim(lines[i]);
    if (field.empty()) throw InputError(fmt::format("{}:{}: empty line", source, i + 1));
    values.push_back(parse_value(field, source, i + 1));
  }
  return values;
}

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(fmt::format("{}: file not found", path.string()));
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(fmt::format("{}: is a folder, expected a file", path.string()));
  }
  // A device (/dev/zero), FIFO or socket would block or never end: only regular files.
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(fmt::format(
        "{}: not a regular file (a device, FIFO or socket is not read), expected a file",
        path.string()));
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxTextFileBytes) {
    throw InputError(fmt::format("{}: {} bytes, larger than the {} bytes an input file may have",
                                 path.string(), size, kMaxTextFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot be read", path.string()));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: read error", path.string()));
  return buffer.str();
}

std::vector<double> read_series(const std::filesystem::path& path) {
  return parse_series(read_text_file(path), path.string());
}

void write_series(const std::filesystem::path& path, const std::vector<double>& values) {
  std::string text;
  text.reserve(values.size() * 24);
  for (const double v : values) text += fmt::format("{:.17g}\n", v);
  write_file_atomically(path, text);
}

}  // namespace neurohex
