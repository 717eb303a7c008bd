#include "neurohex/sim/terrain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"
#include "neurohex/sim/course.hpp"

namespace neurohex::sim {

namespace {

constexpr std::array<std::pair<TerrainKind, std::string_view>, 6> kTerrainNames = {{
    {TerrainKind::Flat, "flat"},
    {TerrainKind::Gap, "gap"},
    {TerrainKind::Obstacle, "obstacle"},
    {TerrainKind::Stairs, "stairs"},
    {TerrainKind::Uneven, "uneven"},
    {TerrainKind::Course, "course"},
}};

// model.md §6 time limits and success margins.
constexpr double kFlatTimeLimitS = 30.0;  // the 810-step flat walk
constexpr double kGapTimeLimitS = 60.0;
constexpr double kClimbTimeLimitS = 120.0;
constexpr double kGapMarginM = 0.3;
constexpr double kObstacleMarginM = 0.2;
constexpr double kStairsMarginM = 0.2;
constexpr double kUnevenMarginM = 0.3;

// Bad-input bounds (gap width in [0, 1] m, obstacle height > 0, stairs ≥ 1 step).
constexpr double kMaxGapWidthM = 1.0;
constexpr double kMaxObstacleHeightM = 0.5;
constexpr int kMaxStairsSteps = 20;
constexpr double kMaxRiseM = 0.3;
constexpr double kMaxReliefM = 0.2;
constexpr double kMaxSizeM = 20.0;
// The smallest size of a terrain box: MuJoCo's compiler refuses boxes, planes and height
// fields of (near) zero size with its own text about the generated MJCF, so the bound is
// checked here first. 1 mm is far below any size that changes what the robot meets.
constexpr double kMinSizeM = 1e-3;
// Visual and safety constants of the MJCF.
constexpr double kSideGroundM = 2.0;     // ground beside the uneven patch
constexpr double kMinElevationM = 1e-4;  // MuJoCo needs a positive hfield elevation
constexpr double kFloorBelowM = 0.05;    // catch-all floor below the uneven patch
constexpr const char* kTerrainClass = "contype=\"1\" conaffinity=\"2\"";

std::string box(std::string_view name, double x0, double x1, double y0, double y1, double z0,
                double z1, double friction, std::string_view material = "terrain") {
  return fmt::format(
      "    <geom name=\"{}\" type=\"box\" pos=\"{:.6f} {:.6f} {:.6f}\" size=\"{:.6f} {:.6f} "
      "{:.6f}\" friction=\"{} 0.005 0.0001\" material=\"{}\" {}/>\n",
      name, (x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2, (x1 - x0) / 2, (y1 - y0) / 2,
      (z1 - z0) / 2, friction, material, kTerrainClass);
}

std::string plane(std::string_view name, double z, double friction) {
  return fmt::format(
      "    <geom name=\"{}\" type=\"plane\" pos=\"0 0 {:.6f}\" size=\"0 0 0.05\" friction=\"{} "
      "0.005 0.0001\" contype=\"1\" conaffinity=\"2\" material=\"floor\"/>\n",
      name, z, friction);
}

std::string gap_geoms(const TerrainParams& p) {
  const double w = p.feature_width_m / 2, mu = p.ground_friction;
  const double lp = p.platform_length_m, depth = p.gap_floor_depth_m;
  return plane("floor", -depth, mu) + box("near_platform", -lp, 0.0, -w, w, -depth, 0.0, mu) +
         box("far_platform", p.gap_width_m, p.gap_width_m + lp, -w, w, -depth, 0.0, mu);
}

std::string obstacle_geoms(const TerrainParams& p) {
  const double w = p.feature_width_m / 2;
  return plane("floor", 0.0, p.ground_friction) + box("obstacle", 0.0, p.obstacle_depth_m, -w, w,
                                                      0.0, p.obstacle_height_m, p.ground_friction);
}

std::string stairs_geoms(const TerrainParams& p) {
  const double w = p.feature_width_m / 2;
  const double end = (p.stairs_steps - 1) * p.stairs_tread_m + p.stairs_landing_m;
  std::string out = plane("floor", 0.0, p.ground_friction);
  for (int i = 0; i < p.stairs_steps; ++i) {
    out += box(fmt::format("stair{}", i), i * p.stairs_tread_m, end, -w, w, i * p.stairs_rise_m,
               (i + 1) * p.stairs_rise_m, p.ground_friction);
  }
  return out;
}

std::string uneven_geoms(const TerrainParams& p) {
  const double w = p.feature_width_m / 2, mu = p.ground_friction, len = p.uneven_length_m;
  const double lp = p.platform_length_m, base = p.uneven_base_m, side = w + kSideGroundM;
  const double relief = std::max(p.uneven_relief_m, kMinElevationM / 2);
  std::string out = plane("floor", -relief - base - kFloorBelowM, mu);
  out += box("ground_before", -lp, 0.0, -side, side, -base, 0.0, mu, "floor");
  out += box("ground_after", len, len + lp, -side, side, -base, 0.0, mu, "floor");
  out += box("ground_left", 0.0, len, w, side, -base, 0.0, mu, "floor");
  out += box("ground_right", 0.0, len, -side, -w, -base, 0.0, mu, "floor");
  out += fmt::format(
      "    <geom name=\"patch\" type=\"hfield\" hfield=\"{}\" pos=\"{:.6f} 0 {:.6f}\" "
      "friction=\"{} 0.005 0.0001\" material=\"terrain\" {}/>\n",
      kUnevenHfieldName, len / 2, -relief, mu, kTerrainClass);
  return out;
}

std::string uneven_asset(const TerrainParams& p) {
  const double relief = std::max(p.uneven_relief_m, kMinElevationM / 2);
  return fmt::format(
      "    <hfield name=\"{}\" nrow=\"{}\" ncol=\"{}\" size=\"{:.6f} {:.6f} {:.6f} {:.6f}\"/>\n",
      kUnevenHfieldName, uneven_rows(p), uneven_cols(p), p.uneven_length_m / 2,
      p.feature_width_m / 2, 2 * relief, p.uneven_base_m);
}

// Box filter of half-width r cells, clamped at the border.
std::vector<double> box_filter(const std::vector<double>& in, int rows, int cols, int r) {
  std::vector<double> out(in.size(), 0.0);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      double sum = 0.0;
      int n = 0;
      for (int di = -r; di <= r; ++di) {
        for (int dj = -r; dj <= r; ++dj) {
          const int ii = i + di, jj = j + dj;
          if (ii < 0 || jj < 0 || ii >= rows || jj >= cols) continue;
          sum += in[static_cast<std::size_t>(ii * cols + jj)];
          ++n;
        }
      }
      out[static_cast<std::size_t>(i * cols + j)] = sum / n;
    }
  }
  return out;
}

// 0 at the border, 1 beyond `fade` from it (smoothstep).
double fade_factor(double distance, double fade) {
  if (fade <= 0.0) return 1.0;
  const double t = std::clamp(distance / fade, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

std::string terrain_box(std::string_view name, double x0, double x1, double y0, double y1,
                        double z0, double z1, double friction, std::string_view material) {
  return box(name, x0, x1, y0, y1, z0, z1, friction, material);
}

std::span<const std::pair<TerrainKind, std::string_view>> enum_names(TerrainKind) {
  return kTerrainNames;
}

std::string_view terrain_name(TerrainKind kind) {
  for (const auto& [k, name] : kTerrainNames) {
    if (k == kind) return name;
  }
  return "?";
}

TerrainKind parse_terrain(std::string_view name) {
  std::string valid;
  for (const auto& [k, n] : kTerrainNames) {
    if (n == name) return k;
    valid += (valid.empty() ? "" : ", ") + std::string(n);
  }
  throw InputError(fmt::format("unknown scenario '{}'; valid: {}", name, valid));
}

void TerrainParams::validate(std::string_view where) const {
  require_in(where, "feature_width_m", feature_width_m, kMinSizeM, kMaxSizeM);
  require_in(where, "ground_friction", ground_friction, 0.0, 1.0, Bounds::OpenLow);
  require_in(where, "gap_width_m", gap_width_m, 0.0, kMaxGapWidthM);
  require_in(where, "gap_floor_depth_m", gap_floor_depth_m, kMinSizeM, kMaxSizeM);
  require_in(where, "platform_length_m", platform_length_m, 1.0, kMaxSizeM);
  require_in(where, "obstacle_height_m", obstacle_height_m, kMinSizeM, kMaxObstacleHeightM);
  require_in(where, "obstacle_depth_m", obstacle_depth_m, kMinSizeM, kMaxSizeM);
  require_in(where, "stairs_steps", stairs_steps, 1, kMaxStairsSteps);
  require_in(where, "stairs_rise_m", stairs_rise_m, kMinSizeM, kMaxRiseM);
  require_in(where, "stairs_tread_m", stairs_tread_m, kMinSizeM, kMaxSizeM);
  require_in(where, "stairs_landing_m", stairs_landing_m, kMinSizeM, kMaxSizeM);
  require_in(where, "uneven_relief_m", uneven_relief_m, 0.0, kMaxReliefM);
  require_in(where, "uneven_length_m", uneven_length_m, 2 * kMinUnevenCellM, kMaxSizeM);
  require_in(where, "uneven_cell_m", uneven_cell_m, kMinUnevenCellM, uneven_length_m / 2);
  require_in(where, "uneven_smoothing_m", uneven_smoothing_m, 0.0, uneven_length_m);
  validate_uneven_work(where);
  require_in(where, "uneven_fade_m", uneven_fade_m, 0.0, uneven_length_m / 2);
  require_in(where, "uneven_base_m", uneven_base_m, kMinSizeM, kMaxSizeM);
  validate_course_choice(*this, where);
}

void TerrainParams::validate_uneven_work(std::string_view where) const {
  // In double: the counts of absurd sizes overflow int long before they are refused.
  const double rows = std::round(feature_width_m / uneven_cell_m) + 1;
  const double cols = std::round(uneven_length_m / uneven_cell_m) + 1;
  const double cells = rows * cols;
  if (cells > kMaxUnevenCells) {
    throw InputError(fmt::format(
        "{}: uneven_cell_m = {} makes a {:.0f} x {:.0f} height field ({:.3g} cells); at "
        "most {:.0g} cells: a cell of at least {:.3g} m for this feature_width_m and "
        "uneven_length_m",
        where, uneven_cell_m, rows, cols, cells, kMaxUnevenCells,
        std::sqrt(feature_width_m * uneven_length_m / kMaxUnevenCells)));
  }
  const double side = 2 * std::round(uneven_smoothing_m / (2 * uneven_cell_m)) + 1;
  const double work = cells * side * side;
  if (work > kMaxUnevenFilterWork) {
    throw InputError(fmt::format(
        "{}: uneven_smoothing_m = {} over cells of {} m is a {:.0f}-cell box filter on {:.3g} "
        "cells ({:.3g} additions); at most {:.0g}: smooth less or use larger cells",
        where, uneven_smoothing_m, uneven_cell_m, side, cells, work, kMaxUnevenFilterWork));
  }
}

TerrainLayout terrain_layout(const TerrainParams& p) {
  TerrainLayout l;
  switch (p.kind) {
    case TerrainKind::Flat:
      l.time_limit_s = kFlatTimeLimitS;
      break;
    case TerrainKind::Gap:
      l.feature_end_x_m = p.gap_width_m;
      l.success_margin_m = kGapMarginM;
      l.time_limit_s = kGapTimeLimitS;
      break;
    case TerrainKind::Obstacle:
      l.feature_end_x_m = p.obstacle_depth_m;
      l.top_z_m = p.obstacle_height_m;
      l.success_margin_m = kObstacleMarginM;
      l.time_limit_s = kClimbTimeLimitS;
      break;
    case TerrainKind::Stairs:
      l.feature_end_x_m = (p.stairs_steps - 1) * p.stairs_tread_m;
      l.top_z_m = p.stairs_steps * p.stairs_rise_m;
      l.success_margin_m = kStairsMarginM;
      l.time_limit_s = kClimbTimeLimitS;
      break;
    case TerrainKind::Uneven:
      l.feature_end_x_m = p.uneven_length_m;
      l.top_z_m = p.uneven_relief_m;
      l.success_margin_m = kUnevenMarginM;
      l.time_limit_s = kClimbTimeLimitS;
      break;
    case TerrainKind::Course:
      return course_layout(load_course(p.course));
  }
  return l;
}

int uneven_rows(const TerrainParams& p) {
  return static_cast<int>(std::lround(p.feature_width_m / p.uneven_cell_m)) + 1;
}
int uneven_cols(const TerrainParams& p) {
  return static_cast<int>(std::lround(p.uneven_length_m / p.uneven_cell_m)) + 1;
}

HeightField make_uneven_field(const TerrainParams& p, std::uint64_t seed) {
  HeightField f;
  f.rows = uneven_rows(p);
  f.cols = uneven_cols(p);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> noise(static_cast<std::size_t>(f.rows * f.cols));
  for (auto& v : noise) v = uniform(rng);
  const int radius = static_cast<int>(std::lround(p.uneven_smoothing_m / (2 * p.uneven_cell_m)));
  f.height_m = box_filter(noise, f.rows, f.cols, radius);
  double peak = 0.0;
  for (int i = 0; i < f.rows; ++i) {
    for (int j = 0; j < f.cols; ++j) {
      const double dy = std::min(i, f.rows - 1 - i) * p.uneven_cell_m;
      const double dx = std::min(j, f.cols - 1 - j) * p.uneven_cell_m;
      auto& h = f.height_m[static_cast<std::size_t>(i * f.cols + j)];
      h *= fade_factor(std::min(dx, dy), p.uneven_fade_m);
      peak = std::max(peak, std::abs(h));
    }
  }
  const double scale = peak > 0.0 ? p.uneven_relief_m / peak : 0.0;
  for (auto& h : f.height_m) h *= scale;
  return f;
}

TerrainMjcf terrain_mjcf(const TerrainParams& p) {
  TerrainMjcf out;
  switch (p.kind) {
    case TerrainKind::Flat:
      out.geoms = plane("floor", 0.0, p.ground_friction);
      break;
    case TerrainKind::Gap:
      out.geoms = gap_geoms(p);
      break;
    case TerrainKind::Obstacle:
      out.geoms = obstacle_geoms(p);
      break;
    case TerrainKind::Stairs:
      out.geoms = stairs_geoms(p);
      break;
    case TerrainKind::Uneven:
      out.assets = uneven_asset(p);
      out.geoms = uneven_geoms(p);
      break;
    case TerrainKind::Course:
      return course_mjcf(load_course(p.course), p);
  }
  return out;
}

}  // namespace neurohex::sim
