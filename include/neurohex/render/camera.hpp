#pragma once
/// @file camera.hpp
/// Where the renderer looks from: a camera that follows a body, or one fixed in the world.
///
/// Both are MuJoCo "free" cameras (mjvCamera with type mjCAMERA_FREE) described by a look-at
/// point and spherical coordinates around it:
///   - distance   from the camera to the look-at point (m),
///   - azimuth    of the view direction around the world z axis (deg),
///   - elevation  of the view direction (deg; negative looks down).
/// MuJoCo's convention (mjv_updateCamera): the view direction is f = (cos el·cos az,
/// cos el·sin az, sin el) and the camera sits at lookat − distance·f. So azimuth 0 looks along
/// +x (from behind a robot walking along +x), azimuth 90 looks along +y (a side view with +x to
/// the right of the image), and elevation −25 looks slightly down.
///
/// Tracking mode recomputes the look-at point every frame as the centre of mass of the tracked
/// body's subtree (mjData::subtree_com, i.e. the whole robot when the root body is tracked) plus
/// `lookat_offset`; the orientation stays fixed in the world so the ground does not swing.
/// Fixed mode uses `lookat` as given.
#include <array>
#include <span>
#include <string_view>
#include <utility>

#include "neurohex/core/fields.hpp"

namespace neurohex::render {

/// How the look-at point is chosen.
enum class CameraMode {
  Tracking,  ///< Follows the subtree centre of mass of body `track_body`, plus `lookat_offset`.
  Fixed,     ///< Looks at the world point `lookat`.
};

/// Names for the config files ("tracking", "fixed").
std::span<const std::pair<CameraMode, std::string_view>> enum_names(CameraMode);

/// A camera description; the defaults give a three-quarter view from behind and to the right of
/// a robot about 0.5 m long walking along +x.
struct CameraParams {
  CameraMode mode = CameraMode::Tracking;
  int track_body = 1;       ///< Body id followed in Tracking mode (1 = first body after the world).
  double distance_m = 1.6;  ///< Camera to look-at point (m), > 0.
  double azimuth_deg = 60.0;     ///< Around world z (deg), any value.
  double elevation_deg = -25.0;  ///< Of the view direction (deg), in [−90, 90].
  /// Tracking: added to the tracked point (world frame, m); Fixed: ignored.
  std::array<double, 3> lookat_offset{0.0, 0.0, 0.0};
  /// Fixed: the world point looked at (m); Tracking: ignored.
  std::array<double, 3> lookat{0.0, 0.0, 0.0};

  /// Throws InputError naming the key and range for a bad value. `body_count` = mjModel::nbody,
  /// so that track_body can be checked (pass 0 to skip that check).
  void validate(std::string_view where, int body_count = 0) const;

  NEUROHEX_FIELDS(mode, track_body, distance_m, azimuth_deg, elevation_deg, lookat_offset, lookat)
};

/// Named views for `neurohex run --view`: "three_quarter" (the default CameraParams), "side"
/// (from the robot's right, level: shows leg heights, body sag and the backbone), "front"
/// (from ahead), "top" (from above). Throws InputError naming `option` and the valid names.
CameraParams camera_preset(std::string_view name, std::string_view option);

}  // namespace neurohex::render
