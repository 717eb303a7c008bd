#include "neurohex/experiment/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace neurohex::experiment {

namespace {
constexpr int kBarWidth = 30;

double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}
}  // namespace

bool stderr_is_terminal() {
  return isatty(fileno(stderr)) != 0;
}

ProgressBar::ProgressBar(std::string label, long total, bool enabled, double delay_s,
                         double interval_s, double log_interval_s)
    : label_(std::move(label)),
      total_(std::max(1L, total)),
      enabled_(enabled),
      delay_s_(delay_s),
      interval_s_(interval_s),
      start_(std::chrono::steady_clock::now()),
      last_(start_),
      log_interval_s_(log_interval_s),
      terminal_(stderr_is_terminal()) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(long done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!terminal_) {
    if (seconds(now - last_) < log_interval_s_) return;
    last_ = now;
    const double f = std::clamp(static_cast<double>(done) / static_cast<double>(total_), 0.0, 1.0);
    const double t = seconds(now - start_);
    fmt::print(stderr, "{}: {:.0f}% {}/{} steps, {:.0f} s, ETA {:.0f} s\n", label_, 100 * f, done,
               total_, t, f > 0 ? t * (1 - f) / f : 0.0);
    std::fflush(stderr);
    return;
  }
  if (seconds(now - start_) < delay_s_ || (drawn_ && seconds(now - last_) < interval_s_)) return;
  last_ = now;
  drawn_ = true;
  const double frac = std::clamp(static_cast<double>(done) / static_cast<double>(total_), 0.0, 1.0);
  const int filled = static_cast<int>(frac * kBarWidth);
  const double elapsed = seconds(now - start_);
  const double eta = frac > 0 ? elapsed * (1 - frac) / frac : 0.0;
  fmt::print(stderr, "\r{} [{}{}] {:3.0f}% {}/{} steps, ETA {:.0f} s ", label_,
             std::string(static_cast<std::size_t>(filled), '#'),
             std::string(static_cast<std::size_t>(kBarWidth - filled), '.'), 100 * frac, done,
             total_, eta);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (drawn_) fmt::print(stderr, "\n");
  drawn_ = false;
  enabled_ = false;
}

}  // namespace neurohex::experiment
