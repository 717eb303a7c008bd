#pragma once
/// @file course.hpp
/// Courses: a sequence of terrain sections along x, built as one MuJoCo scene.
///
/// A course starts at world x = 0 (the robot starts behind it on flat ground at z = 0, drawn
/// from the seed as in every scenario, start.hpp) and lays its sections one after the other;
/// each section starts at the height the previous one ended at:
///  - `flat` (length_m): level ground.
///  - `uneven` (length_m, relief_m, smoothing_m): a seeded height field within ±relief around
///    the current height (the `uneven` scenario's field, terrain.hpp).
///  - `gap` (width_m): no ground for width_m, a floor `kCourseFloorDepthM` below.
///  - `obstacle` (height_m, depth_m): a box height_m high and depth_m deep on the ground.
///  - `stairs` (steps, rise_m, tread_m, down): `steps` risers of rise_m, tread_m apart, the
///    section ending tread_m after the last one; with `down: true` as many steps down follow,
///    so the section ends at the height it started at.
///  - `slope` (angle_deg, length_m): a ramp of length_m along x (+ = up, − = down).
/// After the last section `kCourseRunOutM` of flat ground follow.
///
/// **Success** (the scenarios' rule applied to the last section): the rear segment's CoM x
/// passes the last section's end plus that kind's margin (gap 0.3 m, obstacle 0.2 m, stairs
/// 0.2 m, uneven 0.3 m, flat and slope 0 m), its z is above the ground height there (for
/// stairs: above the landing, as in the stairs scenario), it never flipped, within
///     time limit = kCourseBaseTimeS + kCourseTimePerMetreS · (end of the last section, m).
///
/// **File format** (YAML; keys may grow, these stay):
/// @code
///   sections:
///     - {kind: flat, length_m: 1.0}
///     - {kind: uneven, length_m: 1.5, relief_m: 0.03}      # smoothing_m: 0.1
///     - {kind: gap, width_m: 0.15}
///     - {kind: obstacle, height_m: 0.12, depth_m: 0.3}
///     - {kind: stairs, steps: 3, rise_m: 0.05, tread_m: 0.25}   # down: false
///     - {kind: slope, angle_deg: 8, length_m: 1.0}
/// @endcode
/// At most kMaxCourseSections sections and kMaxCourseLengthM of course. Every size is
/// required and positive; a bad file throws InputError naming the file, line, key and range.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "neurohex/sim/terrain.hpp"

struct mjModel_;

namespace neurohex::sim {

/// Kinds of course section.
enum class SectionKind { Flat, Uneven, Gap, Obstacle, Stairs, Slope };
std::span<const std::pair<SectionKind, std::string_view>> enum_names(SectionKind);
std::string_view section_name(SectionKind kind);

inline constexpr int kMaxCourseSections = 40;      ///< [choose] longest course accepted
inline constexpr double kMaxCourseLengthM = 30.0;  ///< [choose] sum of the section lengths
inline constexpr double kCourseRunOutM = 1.5;      ///< flat ground after the last section
inline constexpr double kCourseLeadInM = 3.0;      ///< flat ground before x = 0 (start area)
inline constexpr double kCourseFloorDepthM = 0.3;  ///< gap floor below the ground (model.md §6)
/// Width of every section [choose: wider than the scenarios' 1 m: a start heading of up to 5°
/// (start.hpp) carries the robot 0.6 m sideways over 7 m of course; at 1 m it walked off the
/// side of `mixed` (seed 1, 0.53 m drift at x = 3.2 m)].
inline constexpr double kCourseWidthM = 3.0;
/// Time limit = base + per metre × course end [choose: the slowest gait, wave, walks ≈ 2 cm/s
/// on rough sections; 60 s/m leaves it 1.2× that, plus the time to walk onto the course].
inline constexpr double kCourseBaseTimeS = 30.0;
inline constexpr double kCourseTimePerMetreS = 60.0;

/// One section (only the keys of its kind are meaningful).
struct CourseSection {
  SectionKind kind = SectionKind::Flat;
  double length_m = 0.0;     ///< flat, uneven, slope (along x)
  double relief_m = 0.0;     ///< uneven
  double smoothing_m = 0.1;  ///< uneven (as the uneven scenario)
  double width_m = 0.0;      ///< gap
  double height_m = 0.0;     ///< obstacle
  double depth_m = 0.0;      ///< obstacle
  int steps = 0;             ///< stairs
  double rise_m = 0.0;       ///< stairs
  double tread_m = 0.0;      ///< stairs
  bool down = false;         ///< stairs: up, then as many steps down
  double angle_deg = 0.0;    ///< slope
  int line = 0;              ///< line in the source file (0 = preset)
};

/// A course: its name (preset name or file path) and sections.
struct Course {
  std::string name;
  std::vector<CourseSection> sections;
};

/// Where a section lies once built.
struct SectionExtent {
  SectionKind kind = SectionKind::Flat;
  double start_x_m = 0.0;
  double end_x_m = 0.0;
  double start_z_m = 0.0;  ///< ground height where it starts
  double end_z_m = 0.0;    ///< ground height where it ends
};

/// Extent of every section (pure function of the course).
std::vector<SectionExtent> course_extents(const Course& course);

/// The ground height under x for the oracle and tests (section tops; gaps give the floor;
/// uneven sections their base height; obstacles their top).
double course_ground_z(const Course& course, double x_m);
/// The section under x (index), or −1 before the course, sections().size() after it.
int course_section_at(const Course& course, double x_m);

/// Names of the presets ("mixed", "reverse").
std::span<const std::string_view> course_presets();
/// A preset by name, or the course of a YAML file (any other name is read as a path).
/// Throws InputError (file, line, key, range) for a bad file or an unknown preset-like name.
Course load_course(const std::string& name_or_path);
/// Parses course YAML text; `source` names it in messages.
Course parse_course(std::string_view text, const std::string& source);
/// Checks counts, sizes and the total length (InputError naming source, line and key).
void validate_course(const Course& course);

/// The layout the success judge uses (feature_end = last section's end, margin of its kind,
/// top_z = ground height there, time limit growing with the course end).
TerrainLayout course_layout(const Course& course);
/// The MJCF of the whole course (one height-field asset per uneven section).
TerrainMjcf course_mjcf(const Course& course, const TerrainParams& params);
/// Name of the height field of uneven section `index`.
std::string course_hfield_name(int index);
/// The seeded height field of uneven section `index` (same seed → same field).
HeightField course_uneven_field(const CourseSection& section, const TerrainParams& params,
                                std::uint64_t seed, int index);

/// Records when the rear segment's CoM first passed each section's end (summary "sections").
class CoursePassTracker {
 public:
  explicit CoursePassTracker(const Course& course);
  void observe(double rear_com_x_m, double time_s);
  const std::vector<SectionExtent>& extents() const { return extents_; }
  /// Time each section's end was passed; a negative value = not passed.
  const std::vector<double>& passed_at_s() const { return passed_at_s_; }

 private:
  std::vector<SectionExtent> extents_;
  std::vector<double> passed_at_s_;
};

/// Writes every uneven section's seeded height field into the compiled model (World::reset).
void write_course_height_fields(mjModel_* model, const TerrainParams& params, std::uint64_t seed);

/// Refuses a course name with another scenario and a course scenario without a course.
void validate_course_choice(const TerrainParams& params, std::string_view where);

}  // namespace neurohex::sim
