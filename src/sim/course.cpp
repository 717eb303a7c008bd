#include "neurohex/sim/course.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/core/validate.hpp"
#include "neurohex/sim/start.hpp"

namespace neurohex::sim {

namespace {

constexpr std::array<std::pair<SectionKind, std::string_view>, 6> kSectionNames = {{
    {SectionKind::Flat, "flat"},
    {SectionKind::Uneven, "uneven"},
    {SectionKind::Gap, "gap"},
    {SectionKind::Obstacle, "obstacle"},
    {SectionKind::Stairs, "stairs"},
    {SectionKind::Slope, "slope"},
}};

constexpr std::array<std::string_view, 2> kPresets = {"mixed", "hills"};

// Allowed sizes (the scenarios' bounds, terrain.cpp, where they exist).
constexpr double kMaxLengthM = 10.0;
constexpr double kMaxGapWidthM = 1.0;
constexpr double kMaxObstacleHeightM = 0.5;
constexpr double kMaxObstacleDepthM = 5.0;
constexpr int kMaxSteps = 20;
constexpr double kMaxRiseM = 0.3;
constexpr double kMaxTreadM = 2.0;
constexpr double kMaxReliefM = 0.2;
constexpr double kMaxSlopeDeg = 25.0;
constexpr double kRampThicknessM = 0.1;  // visual/solid thickness of a slope's ramp box
// Success margins of the scenarios (terrain.cpp), applied to the last section.
constexpr double kGapMarginM = 0.3;
constexpr double kClimbMarginM = 0.2;
constexpr double kUnevenMarginM = 0.3;
constexpr std::uint64_t kCourseFieldStream = 20;  // + section index (world.cpp uses 1…3)

double deg_to_rad_local(double deg) {
  return deg * std::numbers::pi / 180.0;
}

double section_length(const CourseSection& s) {
  switch (s.kind) {
    case SectionKind::Flat:
    case SectionKind::Uneven:
    case SectionKind::Slope:
      return s.length_m;
    case SectionKind::Gap:
      return s.width_m;
    case SectionKind::Obstacle:
      return s.depth_m;
    case SectionKind::Stairs:
      return (s.down ? 2 * s.steps - 1 : s.steps) * s.tread_m;
  }
  return 0.0;
}

double section_rise(const CourseSection& s) {
  if (s.kind == SectionKind::Stairs && !s.down) return s.steps * s.rise_m;
  if (s.kind == SectionKind::Slope) return s.length_m * std::tan(deg_to_rad_local(s.angle_deg));
  return 0.0;
}

double margin_of(SectionKind kind) {
  switch (kind) {
    case SectionKind::Gap:
      return kGapMarginM;
    case SectionKind::Obstacle:
    case SectionKind::Stairs:
      return kClimbMarginM;
    case SectionKind::Uneven:
      return kUnevenMarginM;
    case SectionKind::Flat:
    case SectionKind::Slope:
      break;
  }
  return 0.0;
}

std::string where_of(const Course& c, const CourseSection& s, std::size_t i) {
  return s.line > 0
             ? fmt::format("{}:{}: sections[{}] ({})", c.name, s.line, i, section_name(s.kind))
             : fmt::format("course {}: sections[{}] ({})", c.name, i, section_name(s.kind));
}

// The keys each kind needs (required) and may have (optional).
struct KindKeys {
  std::vector<std::string_view> required;
  std::vector<std::string_view> optional;
};

KindKeys keys_of(SectionKind kind) {
  switch (kind) {
    case SectionKind::Flat:
      return {{"length_m"}, {}};
    case SectionKind::Uneven:
      return {{"length_m", "relief_m"}, {"smoothing_m"}};
    case SectionKind::Gap:
      return {{"width_m"}, {}};
    case SectionKind::Obstacle:
      return {{"height_m", "depth_m"}, {}};
    case SectionKind::Stairs:
      return {{"steps", "rise_m", "tread_m"}, {"down"}};
    case SectionKind::Slope:
      return {{"angle_deg", "length_m"}, {}};
  }
  return {};
}

template <class T>
T read_value(const YAML::Node& node, const std::string& where, std::string_view key) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(fmt::format("{}: {} = '{}' is not a {}", where, key,
                                 printable(node.IsScalar() ? node.Scalar() : "<not a scalar>"),
                                 std::is_same_v<T, bool>  ? "true/false"
                                 : std::is_same_v<T, int> ? "whole number"
                                                          : "number"));
  }
}

void read_key(CourseSection& s, const YAML::Node& v, const std::string& where,
              std::string_view key) {
  if (key == "length_m") s.length_m = read_value<double>(v, where, key);
  if (key == "relief_m") s.relief_m = read_value<double>(v, where, key);
  if (key == "smoothing_m") s.smoothing_m = read_value<double>(v, where, key);
  if (key == "width_m") s.width_m = read_value<double>(v, where, key);
  if (key == "height_m") s.height_m = read_value<double>(v, where, key);
  if (key == "depth_m") s.depth_m = read_value<double>(v, where, key);
  if (key == "steps") s.steps = read_value<int>(v, where, key);
  if (key == "rise_m") s.rise_m = read_value<double>(v, where, key);
  if (key == "tread_m") s.tread_m = read_value<double>(v, where, key);
  if (key == "down") s.down = read_value<bool>(v, where, key);
  if (key == "angle_deg") s.angle_deg = read_value<double>(v, where, key);
}

SectionKind parse_kind(const YAML::Node& item, const std::string& where) {
  const YAML::Node k = item["kind"];
  if (!k) throw InputError(where + ": missing key 'kind'");
  const std::string name = k.IsScalar() ? k.Scalar() : "";
  std::string valid;
  for (const auto& [kind, text] : kSectionNames) {
    if (text == name) return kind;
    valid += (valid.empty() ? "" : ", ") + std::string(text);
  }
  throw InputError(fmt::format("{}: kind = '{}' is not a section kind; valid: {}", where,
                               printable(name), valid));
}

CourseSection parse_section(const YAML::Node& item, const std::string& source, std::size_t i) {
  const int line = item.Mark().line + 1;
  const std::string where = fmt::format("{}:{}: sections[{}]", source, line, i);
  if (!item.IsMap())
    throw InputError(where + ": must be a mapping such as {kind: flat, length_m: 1}");
  CourseSection s;
  s.line = line;
  s.kind = parse_kind(item, where);
  const KindKeys keys = keys_of(s.kind);
  for (const auto& kv : item) {
    const std::string key = mapping_key(kv.first, where);
    if (key == "kind") continue;
    const bool known = std::ranges::find(keys.required, key) != keys.required.end() ||
                       std::ranges::find(keys.optional, key) != keys.optional.end();
    if (!known) {
      std::string allowed = "kind";
      for (const auto k : keys.required) allowed += ", " + std::string(k);
      for (const auto k : keys.optional) allowed += ", " + std::string(k);
      throw InputError(fmt::format("{}: unknown key '{}' for a {} section; allowed: {}", where,
                                   printable(key), section_name(s.kind), allowed));
    }
    read_key(s, kv.second, where, key);
  }
  for (const auto k : keys.required) {
    if (!item[std::string(k)]) {
      throw InputError(fmt::format("{}: a {} section needs '{}'", where, section_name(s.kind), k));
    }
  }
  return s;
}

Course preset(std::string_view name) {
  using K = SectionKind;
  auto flat = [](double l) { return CourseSection{.kind = K::Flat, .length_m = l}; };
  Course c;
  c.name = std::string(name);
  if (name == "mixed") {
    c.sections = {
        flat(1.0), CourseSection{.kind = K::Uneven, .length_m = 1.5, .relief_m = 0.03},
        flat(0.8), CourseSection{.kind = K::Gap, .width_m = 0.15},
        flat(1.0), CourseSection{.kind = K::Obstacle, .height_m = 0.12, .depth_m = 0.3},
        flat(1.0), CourseSection{.kind = K::Stairs, .steps = 3, .rise_m = 0.05, .tread_m = 0.25}};
  } else {  // "hills": another order and other sizes, ending on uneven ground
    c.sections = {
        flat(0.8),
        CourseSection{.kind = K::Stairs, .steps = 2, .rise_m = 0.06, .tread_m = 0.3, .down = true},
        flat(1.0),
        CourseSection{.kind = K::Obstacle, .height_m = 0.10, .depth_m = 0.4},
        flat(1.0),
        CourseSection{.kind = K::Gap, .width_m = 0.12},
        flat(1.0),
        CourseSection{.kind = K::Uneven, .length_m = 1.2, .relief_m = 0.04}};
  }
  return c;
}

// Geometry helpers.
std::string ramp(std::string_view name, double x0, double z0, double length, double angle_rad,
                 double half_width, double friction) {
  const double slant = length / std::cos(angle_rad);
  const double xc = x0 + length / 2 + std::sin(angle_rad) * kRampThicknessM / 2;
  const double zc =
      z0 + length * std::tan(angle_rad) / 2 - std::cos(angle_rad) * kRampThicknessM / 2;
  // Rotation about y by −angle maps the box's x axis onto (cos a, 0, sin a).
  return fmt::format(
      "    <geom name=\"{}\" type=\"box\" pos=\"{:.6f} 0 {:.6f}\" quat=\"{:.9f} 0 {:.9f} 0\" "
      "size=\"{:.6f} {:.6f} {:.6f}\" friction=\"{} 0.005 0.0001\" material=\"terrain\" "
      "contype=\"1\" conaffinity=\"2\"/>\n",
      name, xc, zc, std::cos(-angle_rad / 2), std::sin(-angle_rad / 2), slant / 2, half_width,
      kRampThicknessM / 2, friction);
}

TerrainParams uneven_params(const CourseSection& s, const TerrainParams& base) {
  TerrainParams p = base;
  p.kind = TerrainKind::Uneven;
  p.uneven_length_m = s.length_m;
  p.uneven_relief_m = s.relief_m;
  p.uneven_smoothing_m = s.smoothing_m;
  p.feature_width_m = kCourseWidthM;
  return p;
}

double lowest_ground(const std::vector<SectionExtent>& ext) {
  double z = 0.0;
  for (const auto& e : ext) z = std::min({z, e.start_z_m, e.end_z_m});
  return z;
}

std::string section_geoms(const CourseSection& s, const SectionExtent& e, int i, double floor_z,
                          const TerrainParams& p) {
  const double w = kCourseWidthM / 2, mu = p.ground_friction, x = e.start_x_m, z = e.start_z_m;
  std::string out;
  switch (s.kind) {
    case SectionKind::Flat:
      return terrain_box(fmt::format("c{}_flat", i), x, e.end_x_m, -w, w, floor_z, z, mu);
    case SectionKind::Gap:
      return {};
    case SectionKind::Obstacle:
      return terrain_box(fmt::format("c{}_obstacle", i), x, e.end_x_m, -w, w, floor_z,
                         z + s.height_m, mu);
    case SectionKind::Stairs: {
      const int treads = s.down ? 2 * s.steps - 1 : s.steps;
      for (int k = 0; k < treads; ++k) {
        const int level = k < s.steps ? k + 1 : 2 * s.steps - 1 - k;
        out += terrain_box(fmt::format("c{}_stair{}", i, k), x + k * s.tread_m,
                           x + (k + 1) * s.tread_m, -w, w, floor_z, z + level * s.rise_m, mu);
      }
      return out;
    }
    case SectionKind::Slope:
      return ramp(fmt::format("c{}_slope", i), x, z, s.length_m, deg_to_rad_local(s.angle_deg), w,
                  mu);
    case SectionKind::Uneven: {
      const TerrainParams up = uneven_params(s, p);
      const double relief = std::max(s.relief_m, 1e-4 / 2);
      out += fmt::format(
          "    <geom name=\"c{}_uneven\" type=\"hfield\" hfield=\"{}\" pos=\"{:.6f} 0 {:.6f}\" "
          "friction=\"{} 0.005 0.0001\" material=\"terrain\" contype=\"1\" conaffinity=\"2\"/>\n",
          i, course_hfield_name(i), x + s.length_m / 2, z - relief, mu);
      (void)up;
      return out;
    }
  }
  return out;
}

}  // namespace

std::span<const std::pair<SectionKind, std::string_view>> enum_names(SectionKind) {
  return kSectionNames;
}

std::string_view section_name(SectionKind kind) {
  for (const auto& [k, n] : kSectionNames) {
    if (k == kind) return n;
  }
  return "?";
}

std::span<const std::string_view> course_presets() {
  return kPresets;
}

std::vector<SectionExtent> course_extents(const Course& course) {
  std::vector<SectionExtent> out;
  double x = 0.0, z = 0.0;
  for (const auto& s : course.sections) {
    SectionExtent e{s.kind, x, x + section_length(s), z, z + section_rise(s)};
    out.push_back(e);
    x = e.end_x_m;
    z = e.end_z_m;
  }
  return out;
}

int course_section_at(const Course& course, double x_m) {
  if (x_m < 0.0) return -1;
  const auto ext = course_extents(course);
  for (std::size_t i = 0; i < ext.size(); ++i) {
    if (x_m < ext[i].end_x_m) return static_cast<int>(i);
  }
  return static_cast<int>(ext.size());
}

double course_ground_z(const Course& course, double x_m) {
  const auto ext = course_extents(course);
  const int i = course_section_at(course, x_m);
  if (i < 0) return 0.0;
  if (i >= static_cast<int>(ext.size())) return ext.empty() ? 0.0 : ext.back().end_z_m;
  const auto& s = course.sections[static_cast<std::size_t>(i)];
  const auto& e = ext[static_cast<std::size_t>(i)];
  switch (s.kind) {
    case SectionKind::Gap:
      return lowest_ground(ext) - kCourseFloorDepthM;
    case SectionKind::Obstacle:
      return e.start_z_m + s.height_m;
    case SectionKind::Stairs: {
      const int k = static_cast<int>((x_m - e.start_x_m) / s.tread_m);
      const int level = k < s.steps ? k + 1 : 2 * s.steps - 1 - k;
      return e.start_z_m + level * s.rise_m;
    }
    case SectionKind::Slope:
      return e.start_z_m + (x_m - e.start_x_m) * std::tan(deg_to_rad_local(s.angle_deg));
    case SectionKind::Flat:
    case SectionKind::Uneven:
      break;
  }
  return e.start_z_m;
}

Course parse_course(std::string_view text, const std::string& source) {
  const YAML::Node root = parse_yaml(text, source);
  if (!root.IsMap()) throw InputError(source + ": a course file is a mapping with 'sections:'");
  for (const auto& kv : root) {
    const std::string key = mapping_key(kv.first, source);
    if (key != "sections") {
      throw InputError(fmt::format("{}:{}: unknown key '{}'; allowed: sections", source,
                                   kv.first.Mark().line + 1, printable(key)));
    }
  }
  const YAML::Node list = root["sections"];
  if (!list || !list.IsSequence() || list.size() == 0) {
    throw InputError(source + ": 'sections' must be a list of at least one section");
  }
  if (list.size() > static_cast<std::size_t>(kMaxCourseSections)) {
    throw InputError(fmt::format("{}: {} sections; a course has at most {}", source, list.size(),
                                 kMaxCourseSections));
  }
  Course c;
  c.name = source;
  for (std::size_t i = 0; i < list.size(); ++i)
    c.sections.push_back(parse_section(list[i], source, i));
  validate_course(c);
  return c;
}

void validate_course(const Course& c) {
  if (c.sections.empty()) throw InputError("course " + c.name + ": no sections");
  if (c.sections.size() > static_cast<std::size_t>(kMaxCourseSections)) {
    throw InputError(fmt::format("course {}: {} sections; at most {}", c.name, c.sections.size(),
                                 kMaxCourseSections));
  }
  double total = 0.0;
  for (std::size_t i = 0; i < c.sections.size(); ++i) {
    const auto& s = c.sections[i];
    const std::string w = where_of(c, s, i);
    switch (s.kind) {
      case SectionKind::Flat:
        require_in(w, "length_m", s.length_m, 0.0, kMaxLengthM, Bounds::OpenLow);
        break;
      case SectionKind::Uneven:
        require_in(w, "length_m", s.length_m, 0.2, kMaxLengthM);
        require_in(w, "relief_m", s.relief_m, 0.0, kMaxReliefM, Bounds::OpenLow);
        require_in(w, "smoothing_m", s.smoothing_m, 0.0, s.length_m);
        break;
      case SectionKind::Gap:
        require_in(w, "width_m", s.width_m, 0.0, kMaxGapWidthM, Bounds::OpenLow);
        break;
      case SectionKind::Obstacle:
        require_in(w, "height_m", s.height_m, 0.0, kMaxObstacleHeightM, Bounds::OpenLow);
        require_in(w, "depth_m", s.depth_m, 0.0, kMaxObstacleDepthM, Bounds::OpenLow);
        break;
      case SectionKind::Stairs:
        require_in(w, "steps", s.steps, 1, kMaxSteps);
        require_in(w, "rise_m", s.rise_m, 0.0, kMaxRiseM, Bounds::OpenLow);
        require_in(w, "tread_m", s.tread_m, 0.0, kMaxTreadM, Bounds::OpenLow);
        break;
      case SectionKind::Slope:
        require_in(w, "angle_deg", s.angle_deg, -kMaxSlopeDeg, kMaxSlopeDeg);
        require_in(w, "length_m", s.length_m, 0.0, kMaxLengthM, Bounds::OpenLow);
        break;
    }
    total += section_length(s);
  }
  require_in("course " + c.name, "total length (m)", total, 0.0, kMaxCourseLengthM);
}

Course load_course(const std::string& name_or_path) {
  if (std::ranges::find(kPresets, name_or_path) != kPresets.end()) {
    Course c = preset(name_or_path);
    validate_course(c);
    return c;
  }
  if (name_or_path.find('.') == std::string::npos && name_or_path.find('/') == std::string::npos) {
    throw InputError(fmt::format("course '{}' is neither a preset ({}) nor a .yaml file",
                                 printable(name_or_path), fmt::join(kPresets, ", ")));
  }
  return parse_course(read_text_file(name_or_path), name_or_path);
}

TerrainLayout course_layout(const Course& course) {
  const auto ext = course_extents(course);
  TerrainLayout l;
  l.feature_end_x_m = ext.back().end_x_m;
  l.top_z_m = ext.back().end_z_m;
  l.success_margin_m = margin_of(ext.back().kind);
  l.time_limit_s = kCourseBaseTimeS + kCourseTimePerMetreS * l.feature_end_x_m;
  return l;
}

std::string course_hfield_name(int index) {
  return fmt::format("course_uneven{}", index);
}

HeightField course_uneven_field(const CourseSection& s, const TerrainParams& p, std::uint64_t seed,
                                int index) {
  return make_uneven_field(
      uneven_params(s, p),
      derive_seed(seed, kCourseFieldStream + static_cast<std::uint64_t>(index)));
}

TerrainMjcf course_mjcf(const Course& course, const TerrainParams& p) {
  const auto ext = course_extents(course);
  const double floor_z = lowest_ground(ext) - kCourseFloorDepthM;
  const double w = kCourseWidthM / 2, mu = p.ground_friction;
  TerrainMjcf out;
  out.geoms = fmt::format(
      "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 {:.6f}\" size=\"0 0 0.05\" friction=\"{} "
      "0.005 0.0001\" contype=\"1\" conaffinity=\"2\" material=\"floor\"/>\n",
      floor_z, mu);
  out.geoms += terrain_box("lead_in", -kCourseLeadInM, 0.0, -w, w, floor_z, 0.0, mu, "floor");
  for (std::size_t i = 0; i < course.sections.size(); ++i) {
    const auto& s = course.sections[i];
    const int k = static_cast<int>(i);
    out.geoms += section_geoms(s, ext[i], k, floor_z, p);
    if (s.kind == SectionKind::Uneven) {
      const TerrainParams up = uneven_params(s, p);
      const double relief = std::max(s.relief_m, 1e-4 / 2);
      const double base = ext[i].start_z_m - relief - floor_z;
      out.assets += fmt::format(
          "    <hfield name=\"{}\" nrow=\"{}\" ncol=\"{}\" size=\"{:.6f} {:.6f} {:.6f} "
          "{:.6f}\"/>\n",
          course_hfield_name(k), uneven_rows(up), uneven_cols(up), s.length_m / 2, w, 2 * relief,
          base);
    }
  }
  const double end = ext.back().end_x_m, z = ext.back().end_z_m;
  out.geoms += terrain_box("run_out", end, end + kCourseRunOutM, -w, w, floor_z, z, mu, "floor");
  return out;
}

CoursePassTracker::CoursePassTracker(const Course& course)
    : extents_(course_extents(course)), passed_at_s_(extents_.size(), -1.0) {}

void CoursePassTracker::observe(double x, double time_s) {
  for (std::size_t i = 0; i < extents_.size(); ++i) {
    if (passed_at_s_[i] < 0.0 && x >= extents_[i].end_x_m) passed_at_s_[i] = time_s;
  }
}

void write_course_height_fields(mjModel_* m, const TerrainParams& p, std::uint64_t seed) {
  const Course course = load_course(p.course);
  for (std::size_t i = 0; i < course.sections.size(); ++i) {
    const auto& s = course.sections[i];
    if (s.kind != SectionKind::Uneven) continue;
    const int k = static_cast<int>(i);
    const int id = mj_name2id(m, mjOBJ_HFIELD, course_hfield_name(k).c_str());
    if (id < 0) throw InputError("course model: no height field " + course_hfield_name(k));
    const HeightField field = course_uneven_field(s, p, seed, k);
    const double elevation = m->hfield_size[4 * id + 2];
    float* out = m->hfield_data + m->hfield_adr[id];
    for (std::size_t j = 0; j < field.height_m.size(); ++j) {
      out[j] = static_cast<float>((field.height_m[j] + elevation / 2) / elevation);
    }
  }
}

void validate_course_choice(const TerrainParams& p, std::string_view where) {
  if (p.kind == TerrainKind::Course && p.course.empty()) {
    throw InputError(
        fmt::format("{}: the course scenario needs a course: --course FILE.yaml or a preset ({})",
                    where, fmt::join(kPresets, ", ")));
  }
  if (p.kind == TerrainKind::Course) load_course(p.course);  // file errors before the run
  if (p.kind != TerrainKind::Course && !p.course.empty()) {
    throw InputError(
        fmt::format("{}: course = '{}' is only used by --scenario course (scenario "
                    "here: {})",
                    where, printable(p.course), terrain_name(p.kind)));
  }
}

}  // namespace neurohex::sim
