#pragma once
/// @file gait_analysis.hpp
/// Measures a running CPG's gait: period from the oscillator, duty factor, phases and footfall
/// order from the stance flags. Used by `neurohex gait`, the tests and docs/cpg.md. Not for
/// the control step (it stores the whole record).
#include <array>
#include <vector>

#include "neurohex/cpg/cpg.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::cpg {

/// Gait metrics over the analysed steps.
struct GaitMetrics {
  /// Mean interval between rising zero crossings of o1 (linear interpolation), steps; 0 when
  /// fewer than two crossings were seen.
  double period_steps = 0.0;
  double frequency_hz = 0.0;                    ///< kControlRateHz / period_steps (0 when unknown)
  int cycles = 0;                               ///< whole oscillator cycles measured
  std::array<double, kLegCount> duty_factor{};  ///< fraction of steps in stance, per leg
  /// Swing onset of each leg after R1's, as a fraction of the period in [0, 1) (mean over
  /// cycles, circular); R1 = 0.
  std::array<double, kLegCount> phase{};
  int max_swing_legs = 0;  ///< most legs in swing at the same step
  /// Legs ordered by touch-down (stance onset) within one cycle, starting with R1.
  std::array<Leg, kLegCount> footfall_order{};
};

/// Collects per-step outputs and computes GaitMetrics.
class GaitRecorder {
 public:
  /// Steps before `settle_steps` are recorded but not analysed (start-up transient).
  explicit GaitRecorder(long long settle_steps) : settle_(settle_steps) {}
  void add(const CpgOutput& out);
  GaitMetrics metrics() const;

 private:
  long long settle_;
  long long seen_ = 0;
  std::vector<double> o1_;
  std::vector<std::array<bool, kLegCount>> stance_;
};

/// Settling time used by `neurohex gait` and the tests [choose]: the longest delay line (82)
/// plus two periods of the slowest preset-range gait (MI 0.02: 2 × 107) ≈ 300 steps.
inline constexpr long long kDefaultSettleSteps = 300;
/// Steps `neurohex gait` runs by default [choose]: 2000 steps (74 s) hold ≥ 20 periods of every
/// preset gait (wave, the slowest, has 75-step periods; docs/cpg.md), enough for stable duty
/// factors.
inline constexpr long long kDefaultGaitSteps = 2000;

/// Runs a fresh CPG (heading keeper input yaw = 0) at constant `mi` for settle + `steps` steps
/// and measures the gait.
GaitMetrics measure_gait(const CpgParams& params, double mi, long long steps,
                         long long settle_steps = kDefaultSettleSteps);

}  // namespace neurohex::cpg
