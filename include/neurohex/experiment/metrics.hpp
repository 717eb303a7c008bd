#pragma once
/// @file metrics.hpp
/// Walking metrics of one run, accumulated step by step from the simulation state.
///   distance_m          forward progress of the rear segment's CoM along world x
///   lateral_drift_m     its sideways (world y) change
///   heading_change_deg  wrap(yaw_end − yaw_start), signed
///   max_roll/pitch_deg  largest |roll|, |pitch| of the rear segment over the run
///   energy_j            Σ|τ·ω|·dt over all joints and physics substeps (World::energy_j)
///   cost_of_transport   energy / (m·g·distance); undefined (nullopt) for distance ≤ 0
#include <array>
#include <optional>

#include "neurohex/sim/world.hpp"

namespace neurohex::experiment {

/// The numbers.
struct WalkMetrics {
  double distance_m = 0.0;
  double lateral_drift_m = 0.0;
  double heading_change_deg = 0.0;
  double max_roll_deg = 0.0;
  double max_pitch_deg = 0.0;
  double energy_j = 0.0;
  std::optional<double> cost_of_transport;
  std::array<double, 3> rear_com_start_m{};
  std::array<double, 3> rear_com_final_m{};
};

/// Accumulates WalkMetrics.
class MetricsMeter {
 public:
  /// Starts at the state right after World::reset.
  explicit MetricsMeter(const sim::World& world);
  /// Resumes a run measured so far (`so_far`, with the yaw at its start): what a saved
  /// episode's meter is rebuilt from.
  MetricsMeter(const sim::World& world, const WalkMetrics& so_far, double yaw_start_rad);
  /// Call after every World::step.
  void observe(const sim::World& world);
  const WalkMetrics& metrics() const { return metrics_; }
  double yaw_start_rad() const { return yaw_start_rad_; }

 private:
  WalkMetrics metrics_;
  double yaw_start_rad_ = 0.0;
  double gravity_ = 0.0;
};

}  // namespace neurohex::experiment
