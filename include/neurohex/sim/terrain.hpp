#pragma once
/// @file terrain.hpp
/// The five scenarios' terrains (model.md §6): parameters, the geometry they produce, and the MJCF.
///
/// World frame: x forward (the walking direction), z up. Every feature starts at world x = 0
/// (the robot starts behind it, see start.hpp), spans `feature_width_m` across the path
/// (centred on y = 0) and is built from boxes (and, for `uneven`, one height field):
///  - **flat**: an infinite plane at z = 0.
///  - **gap**: a near platform ending at x = 0 and a far platform starting at x = gap width,
///    tops at z = 0, over a floor at z = −`gap_floor_depth_m`.
///  - **obstacle**: a box `obstacle_height_m` high and `obstacle_depth_m` deep from x = 0 on
///    the plane.
///  - **stairs**: `stairs_steps` risers of `stairs_rise_m`, the i-th (i = 0…n−1) at
///    x = i·tread; after the last riser the top continues for `stairs_landing_m`.
///  - **uneven**: a height field from x = 0 to `uneven_length_m` with cells of
///    `uneven_cell_m`, heights within ±`uneven_relief_m` (seeded, smoothed, faded to 0 at the
///    patch border), then flat ground at z = 0 again.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "neurohex/core/fields.hpp"

namespace neurohex::sim {

/// The scenarios of model.md §6.
enum class TerrainKind { Flat, Gap, Obstacle, Stairs, Uneven, Course };

/// Names used by configs and the CLI: "flat", "gap", "obstacle", "stairs", "uneven", "course"
/// (a sequence of sections, course.hpp).
std::span<const std::pair<TerrainKind, std::string_view>> enum_names(TerrainKind);
/// The name of a kind.
std::string_view terrain_name(TerrainKind kind);
/// The kind with that name; throws InputError listing the valid names otherwise.
TerrainKind parse_terrain(std::string_view name);

/// Every size of every terrain (defaults = model.md §6).
struct TerrainParams {
  TerrainKind kind = TerrainKind::Flat;
  double feature_width_m = 1.0;  ///< model.md §6: every feature spans 1.0 m across the path
  double ground_friction = 1.0;  ///< MuJoCo uses the larger of the two geoms' μ
  // gap
  double gap_width_m = 0.15;       ///< model.md §6; allowed [0, 1]
  double gap_floor_depth_m = 0.3;  ///< floor 0.3 m below the platform tops
  double platform_length_m = 3.0;  ///< length of each platform [choose]
  // obstacle
  double obstacle_height_m = 0.15;  ///< model.md §6; allowed (0, 0.5]
  double obstacle_depth_m = 0.3;    ///< model.md §6
  // stairs
  int stairs_steps = 4;           ///< model.md §6; allowed 1…20
  double stairs_rise_m = 0.06;    ///< model.md §6
  double stairs_tread_m = 0.25;   ///< model.md §6
  double stairs_landing_m = 1.0;  ///< model.md §6
  // uneven
  double uneven_relief_m = 0.03;  ///< model.md §6: heights within ±relief
  double uneven_length_m = 2.0;   ///< model.md §6: a 2 m patch
  double uneven_cell_m = 0.05;    ///< model.md §6: cell size
  /// model.md §6: smoothed over ≈ 0.1 m. A box filter of radius r = round(w / (2·cell)) cells, so
  /// with 5 cm cells 0 ≤ w < 0.05 is no smoothing and 0.05 ≤ w < 0.15 all give r = 1 (3 cells).
  double uneven_smoothing_m = 0.1;
  double uneven_fade_m = 0.1;  ///< heights fade to 0 within this distance of the border
  double uneven_base_m = 0.1;  ///< thickness of the ground boxes around the patch
  /// course scenario only: a preset name or a course YAML file (course.hpp); "" otherwise
  std::string course;

  /// Limits of the uneven height field, checked by validate() before anything is built:
  /// - cells at least 1 mm: finer than that is far below the foot's radius (it cannot feel
  ///   the difference) and below the precision MuJoCo stores height-field data with (float);
  /// - at most 10⁶ cells (rows × cols): a 1000 × 1000 grid, 8 MB of heights here and 4 MB in
  ///   MuJoCo; the 2 m × 1 m default has 41 × 21;
  /// - at most 10⁹ additions in the smoothing box filter (rows × cols × (2r + 1)²): about
  ///   1 s of work (the default needs 7749; 3e-4 m cells needed 10¹², hours).
  static constexpr double kMinUnevenCellM = 1e-3;
  static constexpr double kMaxUnevenCells = 1e6;
  static constexpr double kMaxUnevenFilterWork = 1e9;

  /// Throws InputError naming the key and its allowed range.
  void validate(std::string_view where) const;
  /// The cell and filter-work limits above (part of validate()).
  void validate_uneven_work(std::string_view where) const;

  NEUROHEX_FIELDS(kind, feature_width_m, ground_friction, gap_width_m, gap_floor_depth_m,
                  platform_length_m, obstacle_height_m, obstacle_depth_m, stairs_steps,
                  stairs_rise_m, stairs_tread_m, stairs_landing_m, uneven_relief_m, uneven_length_m,
                  uneven_cell_m, uneven_smoothing_m, uneven_fade_m, uneven_base_m, course)
};

/// Where the feature is: what the success criteria and the summary need.
struct TerrainLayout {
  double feature_start_x_m = 0.0;  ///< first x of the feature (0 by construction)
  /// Far end of the feature: gap far edge, obstacle far face, last stair riser, patch end;
  /// 0 for flat.
  double feature_end_x_m = 0.0;
  double top_z_m = 0.0;           ///< obstacle top, landing height, max patch height; 0 else
  double success_margin_m = 0.0;  ///< the rear CoM must pass feature_end + this (model.md §6)
  double time_limit_s = 30.0;     ///< model.md §6 time limit of the scenario
};

/// The layout of a terrain (pure function of the params).
TerrainLayout terrain_layout(const TerrainParams& params);

/// A height field: `rows` × `cols` heights in metres (row-major, row = y, col = x as MuJoCo
/// stores it: row 0 at −y, column 0 at −x).
struct HeightField {
  int rows = 0;
  int cols = 0;
  std::vector<double> height_m;
  double at(int row, int col) const { return height_m[static_cast<std::size_t>(row * cols + col)]; }
};

/// The seeded, smoothed, border-faded height field of the `uneven` patch (model.md §6).
/// Same seed → identical field; every height lies within ±uneven_relief_m and the maximum
/// |height| equals it.
HeightField make_uneven_field(const TerrainParams& params, std::uint64_t seed);

/// Grid dimensions of the uneven patch (rows across y, cols along x).
int uneven_rows(const TerrainParams& params);
int uneven_cols(const TerrainParams& params);

/// The MJCF fragment (assets and world-body geoms) of the terrain. Terrain geoms have
/// contype 1 / conaffinity 2 and live in the world body (robot bodies come first).
struct TerrainMjcf {
  std::string assets;  ///< goes inside <asset>
  std::string geoms;   ///< goes inside <worldbody>
};
TerrainMjcf terrain_mjcf(const TerrainParams& params);

/// One terrain box geom spanning [x0, x1] × [y0, y1] × [z0, z1] (what every terrain is built of).
std::string terrain_box(std::string_view name, double x0, double x1, double y0, double y1,
                        double z0, double z1, double friction,
                        std::string_view material = "terrain");

/// Name of the height-field asset of the uneven terrain ("uneven_patch").
inline constexpr std::string_view kUnevenHfieldName = "uneven_patch";

}  // namespace neurohex::sim
