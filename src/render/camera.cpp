#include <array>

#include "mjv_camera.hpp"
#include "neurohex/core/validate.hpp"

namespace neurohex::render {

namespace {
constexpr double kMaxElevationDeg = 90.0;  // straight down / up
constexpr double kMaxDistanceM = 1.0e4;    // anything farther is a typo
constexpr std::array<std::pair<CameraMode, std::string_view>, 2> kModeNames{{
    {CameraMode::Tracking, "tracking"},
    {CameraMode::Fixed, "fixed"},
}};
}  // namespace

std::span<const std::pair<CameraMode, std::string_view>> enum_names(CameraMode) {
  return kModeNames;
}

void CameraParams::validate(std::string_view where, int body_count) const {
  require_in(where, "distance_m", distance_m, 0.0, kMaxDistanceM, Bounds::OpenLow);
  require_in(where, "elevation_deg", elevation_deg, -kMaxElevationDeg, kMaxElevationDeg);
  require_in(where, "azimuth_deg", azimuth_deg, -1.0e6, 1.0e6);
  for (std::size_t i = 0; i < 3; ++i) {
    require_in(where, "lookat_offset", lookat_offset[i], -kMaxDistanceM, kMaxDistanceM);
    require_in(where, "lookat", lookat[i], -kMaxDistanceM, kMaxDistanceM);
  }
  if (mode == CameraMode::Tracking && body_count > 0) {
    require_in(where, "track_body", track_body, 0, body_count - 1);
  }
}

mjvCamera to_mjv_camera(const CameraParams& camera, const mjModel* model, const mjData* data) {
  camera.validate("camera", model->nbody);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  cam.distance = camera.distance_m;
  cam.azimuth = camera.azimuth_deg;
  cam.elevation = camera.elevation_deg;
  for (std::size_t i = 0; i < 3; ++i) {
    cam.lookat[i] = camera.mode == CameraMode::Tracking
                        ? data->subtree_com[3 * camera.track_body + static_cast<int>(i)] +
                              camera.lookat_offset[i]
                        : camera.lookat[i];
  }
  return cam;
}

}  // namespace neurohex::render
