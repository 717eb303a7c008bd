#include "neurohex/sim/success.hpp"

namespace neurohex::sim {

bool goal_reached(TerrainKind kind, const TerrainLayout& layout, const BodyPose& pose) {
  if (kind == TerrainKind::Flat) return false;
  const bool past = pose.com_m[0] >= layout.feature_end_x_m + layout.success_margin_m;
  // A course: the stairs rule generalised, above the ground where the last section ends.
  if (kind == TerrainKind::Stairs || kind == TerrainKind::Course) {
    return past && pose.com_m[2] > layout.top_z_m;
  }
  return past;
}

void SuccessJudge::observe(const BodyPose& pose, double time_s) {
  if (pose.up_z < kFlippedUpZ) flipped_ = true;
  if (!reached_at_s_ && time_s <= layout_.time_limit_s + 1e-9 && !flipped_ &&
      goal_reached(kind_, layout_, pose)) {
    reached_at_s_ = time_s;
  }
}

std::optional<bool> SuccessJudge::success() const {
  if (kind_ == TerrainKind::Flat) return std::nullopt;
  return reached_at_s_.has_value() && !flipped_;
}

}  // namespace neurohex::sim
