#pragma once
/// @file start.hpp
/// Start randomisation (model.md §6): every run's seed draws where and how the robot starts.
///
/// The robot is placed behind the feature (which starts at world x = 0): the front face of its
/// trunk at x = −distance, its trunk centre at y = lateral, rotated by `heading` about world z.
/// distance ~ U(0.3, 0.6) m, lateral ~ U(−0.02, 0.02) m, heading ~ U(−5°, 5°).
#include <cstdint>
#include <string_view>

#include "neurohex/core/fields.hpp"

namespace neurohex::sim {

/// Ranges of the start draw (defaults = model.md §6).
struct StartParams {
  double distance_min_m = 0.3;
  double distance_max_m = 0.6;
  double lateral_max_m = 0.02;   ///< lateral offset ~ U(−max, max)
  double heading_max_deg = 5.0;  ///< heading ~ U(−max, max)
  double settle_s = 1.0;         ///< the robot stands in its start posture this long in reset

  /// Throws InputError naming the key and range.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(distance_min_m, distance_max_m, lateral_max_m, heading_max_deg, settle_s)
};

/// One drawn start.
struct StartPose {
  double distance_m = 0.0;   ///< front face of the trunk → feature start (x = 0)
  double x_m = 0.0;          ///< trunk centre x (world)
  double y_m = 0.0;          ///< trunk centre y (world) = lateral offset
  double heading_deg = 0.0;  ///< rotation about world z
};

/// Draws the start from the seed (deterministic). `front_offset_m` = trunk centre → front face.
StartPose draw_start(const StartParams& params, std::uint64_t seed, double front_offset_m);

/// Derives independent generator seeds from one run seed (SplitMix64 of seed + stream).
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

}  // namespace neurohex::sim
