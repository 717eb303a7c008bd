#include "neurohex/experiment/reproduce_util.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "neurohex/core/error.hpp"

namespace neurohex::experiment::repro {

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f) {
  std::atomic<std::size_t> next{0};
  std::mutex m;
  std::exception_ptr error;
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        f(i);
      } catch (...) {
        const std::lock_guard lock(m);
        if (!error) error = std::current_exception();
      }
    }
  };
  const std::size_t used = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, threads)));
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < used; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}
}  // namespace

std::map<std::string, std::vector<double>> csv_columns(const std::string& csv,
                                                       const std::vector<std::string>& names) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  std::vector<std::size_t> index;
  for (const auto& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it == header.end()) throw NumericalError(fmt::format("series CSV has no column {}", n));
    index.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split(line);
    for (std::size_t k = 0; k < names.size(); ++k) {
      const double v = index[k] < cells.size() ? std::strtod(cells[index[k]].c_str(), nullptr)
                                               : std::numeric_limits<double>::quiet_NaN();
      out[names[k]].push_back(v);
    }
  }
  return out;
}

bool run_plot(const std::string& python, const std::filesystem::path& script,
              const std::filesystem::path& csv, const std::filesystem::path& png) {
  std::error_code ec;
  std::filesystem::remove(png, ec);
  const std::string cmd = fmt::format("'{}' '{}' '{}' '{}' >'{}.log' 2>&1", python, script.string(),
                                      csv.string(), png.string(), png.string());
  const int status = std::system(cmd.c_str());
  const bool ok = status == 0 && std::filesystem::exists(png);
  if (ok) std::filesystem::remove(png.string() + ".log", ec);
  return ok;
}

void progress_line(bool enabled, const std::string& message) {
  static const auto start = std::chrono::steady_clock::now();
  if (!enabled) return;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(stderr, "[reproduce {:5.0f} s] {}\n", s, message);
}

std::string fraction(int k, int n) {
  return fmt::format("{}/{}", k, n);
}

std::string number(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  return fmt::format("{:.{}f}", v, digits);
}

double median(std::vector<double> v) {
  std::erase_if(v, [](double x) { return !std::isfinite(x); });
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

}  // namespace neurohex::experiment::repro
