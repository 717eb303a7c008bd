#pragma once
/// @file delay_line.hpp
/// A fixed-size ring buffer that returns a signal delayed by a whole number of steps. No heap:
/// the capacity is a template parameter; delays ≥ Capacity are rejected by the params that set
/// them (LegCoordinationParams::validate).
#include <array>
#include <cstddef>

namespace neurohex::cpg {

/// Largest delay any line of the CPG can hold (steps): L1's CTr line (82) plus the swing-timing
/// extra delay of the TC lines and headroom.
inline constexpr int kMaxDelaySteps = 127;

/// History of one signal: push() once per step, then at(d) is the value pushed d steps ago
/// (at(0) = the latest). Before anything was pushed d steps ago, at(d) returns the fill value.
template <int Capacity = kMaxDelaySteps + 1>
class DelayLine {
 public:
  static_assert(Capacity > 0);
  explicit DelayLine(double fill = 0.0) { values_.fill(fill); }

  void push(double value) {
    head_ = (head_ + 1) % Capacity;
    values_[static_cast<std::size_t>(head_)] = value;
  }
  /// Value pushed `delay` steps ago, 0 ≤ delay < Capacity (not checked here: params are).
  double at(int delay) const {
    const int index = (head_ - delay + Capacity) % Capacity;
    return values_[static_cast<std::size_t>(index)];
  }
  static constexpr int capacity() { return Capacity; }

 private:
  std::array<double, Capacity> values_{};
  int head_ = 0;
};

}  // namespace neurohex::cpg
