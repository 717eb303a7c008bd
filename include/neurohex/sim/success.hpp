#pragma once
/// @file success.hpp
/// The success criteria of model.md §6, in one place, judged from the simulation state alone (the
/// rear segment's centre of mass and up axis), every control step:
///
///  - flipped  = the rear segment's up axis has a world-z component below 0.5 at any time;
///  - reached  = rear CoM x ≥ layout.feature_end_x_m + layout.success_margin_m (gap far edge
///               + 0.3 m, obstacle far face + 0.2 m, last riser + 0.2 m, patch end + 0.3 m),
///               and for stairs also CoM z above the landing (z > top_z_m);
///  - success  = reached within the time limit and never flipped; `flat` has no success
///               criterion (std::nullopt).
#include <optional>

#include "neurohex/sim/terrain.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::sim {

/// model.md §6: flipped when the up axis' world-z component falls below this.
inline constexpr double kFlippedUpZ = 0.5;

/// True when the pose meets the scenario's "reached" condition (ignores time and flipping).
bool goal_reached(TerrainKind kind, const TerrainLayout& layout, const BodyPose& pose);

/// Follows one run and judges it.
class SuccessJudge {
 public:
  SuccessJudge(TerrainKind kind, const TerrainLayout& layout) : kind_(kind), layout_(layout) {}
  /// Feeds the state after one control step at run time `time_s`.
  void observe(const BodyPose& pose, double time_s);
  bool flipped() const { return flipped_; }
  /// Time the goal was first reached within the limit, if it was.
  std::optional<double> reached_at_s() const { return reached_at_s_; }
  /// The verdict so far: nullopt for flat, else reached within the limit and not flipped.
  std::optional<bool> success() const;

 private:
  TerrainKind kind_;
  TerrainLayout layout_;
  bool flipped_ = false;
  std::optional<double> reached_at_s_;
};

}  // namespace neurohex::sim
