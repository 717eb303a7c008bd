#include <array>

#include <fmt/format.h>

#include <string>

#include "mjv_camera.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"

namespace neurohex::render {

namespace {
constexpr double kMaxElevationDeg = 90.0;  // straight down / up
constexpr double kMaxDistanceM = 1.0e4;    // anything farther is a typo
constexpr std::array<std::pair<CameraMode, std::string_view>, 2> kModeNames{{
    {CameraMode::Tracking, "tracking"},
    {CameraMode::Fixed, "fixed"},
}};
// Views of camera_preset [choose]: distances frame the 0.5 m robot with a leg's length around
// it at 640×480; the side view is 12° above level so the feet and the terrain edge stay visible.
struct Preset {
  std::string_view name;
  double distance_m, azimuth_deg, elevation_deg;
};
constexpr std::array<Preset, 4> kPresets{{
    {"three_quarter", 1.6, 60.0, -25.0},
    {"side", 1.4, 90.0, -12.0},
    {"front", 1.3, 180.0, -10.0},
    {"top", 1.4, 90.0, -89.0},
}};
}  // namespace

CameraParams camera_preset(std::string_view name, std::string_view option) {
  std::string names;
  for (const Preset& p : kPresets) {
    if (p.name == name) {
      CameraParams c;
      c.distance_m = p.distance_m;
      c.azimuth_deg = p.azimuth_deg;
      c.elevation_deg = p.elevation_deg;
      return c;
    }
    names += (names.empty() ? "" : ", ") + std::string(p.name);
  }
  throw InputError(fmt::format("{} {}: unknown view; valid: {}", option, name, names));
}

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
