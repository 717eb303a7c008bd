// Courses: presets, extents, the layout the success judge uses, the YAML format's bad inputs,
// and the MuJoCo scene they build.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <string>
#include <vector>

#include "neurohex/core/error.hpp"
#include "neurohex/sim/course.hpp"
#include "neurohex/sim/course_contact_filter.hpp"
#include "neurohex/sim/success.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::sim {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_course(yaml, "c.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Course, MixedPresetIsTheIssuesSequence) {
  const Course c = load_course("mixed");
  const auto e = course_extents(c);
  ASSERT_EQ(e.size(), 8u);
  const SectionKind kinds[] = {SectionKind::Flat, SectionKind::Uneven, SectionKind::Flat,
                               SectionKind::Gap,  SectionKind::Flat,   SectionKind::Obstacle,
                               SectionKind::Flat, SectionKind::Stairs};
  const double ends[] = {1.0, 2.5, 3.3, 3.45, 4.45, 4.75, 5.75, 6.5};
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_EQ(e[i].kind, kinds[i]) << i;
    EXPECT_NEAR(e[i].end_x_m, ends[i], 1e-12) << i;
  }
  EXPECT_NEAR(c.sections[1].relief_m, 0.03, 1e-12);
  EXPECT_NEAR(c.sections[5].height_m, 0.12, 1e-12);
  EXPECT_EQ(c.sections[7].steps, 3);
  EXPECT_FALSE(c.sections[7].down);
  EXPECT_NEAR(e.back().end_z_m, 0.15, 1e-12);
  const TerrainLayout l = course_layout(c);
  EXPECT_NEAR(l.feature_end_x_m, 6.5, 1e-12);
  EXPECT_NEAR(l.success_margin_m, 0.2, 1e-12) << "stairs margin";
  EXPECT_NEAR(l.time_limit_s, kCourseBaseTimeS + kCourseTimePerMetreS * 6.5, 1e-9);
  EXPECT_NEAR(course_ground_z(c, 3.4), -kCourseFloorDepthM, 1e-12) << "gap";
  EXPECT_NEAR(course_ground_z(c, 4.6), 0.12, 1e-12) << "obstacle top";
  EXPECT_NEAR(course_ground_z(c, 6.3), 0.15, 1e-12) << "top step";
}

TEST(Course, HillsStairsGoUpAndDown) {
  const Course c = load_course("hills");
  const auto e = course_extents(c);
  EXPECT_EQ(e[1].kind, SectionKind::Stairs);
  EXPECT_NEAR(e[1].end_x_m - e[1].start_x_m, 3 * 0.3, 1e-12);
  EXPECT_NEAR(e[1].end_z_m, 0.0, 1e-12) << "down again";
  EXPECT_NEAR(course_ground_z(c, e[1].start_x_m + 0.45), 0.12, 1e-12) << "the top tread";
}

TEST(Course, SuccessNeedsThePastEndAndTheGroundHeight) {
  const TerrainLayout l = course_layout(load_course("mixed"));
  BodyPose pose;
  pose.com_m = {6.75, 0.0, 0.2};
  EXPECT_TRUE(goal_reached(TerrainKind::Course, l, pose));
  pose.com_m = {6.65, 0.0, 0.2};
  EXPECT_FALSE(goal_reached(TerrainKind::Course, l, pose)) << "within the margin";
  pose.com_m = {6.75, 0.0, 0.1};
  EXPECT_FALSE(goal_reached(TerrainKind::Course, l, pose)) << "below the landing";
}

TEST(Course, FileFormatAndItsBadInputs) {
  const Course c = parse_course(
      "sections:\n  - {kind: flat, length_m: 1.0}\n  - {kind: slope, angle_deg: 8, length_m: 1}\n",
      "c.yaml");
  ASSERT_EQ(c.sections.size(), 2u);
  EXPECT_EQ(c.sections[1].line, 3);
  EXPECT_NE(error_of("sections:\n  - {kind: moon, length_m: 1}\n").find("c.yaml:2"),
            std::string::npos);
  EXPECT_NE(error_of("sections:\n  - {kind: moon}\n").find("valid: flat, uneven"),
            std::string::npos);
  EXPECT_NE(error_of("sections:\n  - {kind: gap}\n").find("needs 'width_m'"), std::string::npos);
  EXPECT_NE(error_of("sections:\n  - {kind: gap, width_m: -0.1}\n").find("width_m"),
            std::string::npos);
  EXPECT_NE(error_of("sections:\n  - {kind: gap, width_m: 0.1, colour: red}\n")
                .find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(error_of("sections: []\n").find("at least one"), std::string::npos);
  EXPECT_NE(error_of("laps: 2\nsections:\n  - {kind: flat, length_m: 1}\n").find("c.yaml:1"),
            std::string::npos);
  std::string many = "sections:\n";
  for (int i = 0; i <= kMaxCourseSections; ++i) many += "  - {kind: flat, length_m: 0.1}\n";
  EXPECT_NE(error_of(many).find("at most"), std::string::npos);
  std::string long_course = "sections:\n";
  for (int i = 0; i < 4; ++i) long_course += "  - {kind: flat, length_m: 8}\n";  // 32 m
  EXPECT_NE(error_of(long_course).find("total length"), std::string::npos);
  EXPECT_THROW(load_course("moon"), InputError);
}

TEST(Course, ScenarioAndCourseGoTogether) {
  TerrainParams t;
  t.kind = TerrainKind::Course;
  EXPECT_THROW(t.validate("t"), InputError);
  t.course = "mixed";
  EXPECT_NO_THROW(t.validate("t"));
  t.kind = TerrainKind::Gap;
  EXPECT_THROW(t.validate("t"), InputError);
}

TEST(Course, BuildsOneSceneWithSeededFields) {
  WorldParams p;
  p.terrain.kind = TerrainKind::Course;
  p.terrain.course = "mixed";
  World a(p), b(p);
  a.reset(4);
  b.reset(4);
  const int id = mj_name2id(a.model(), mjOBJ_HFIELD, course_hfield_name(1).c_str());
  ASSERT_GE(id, 0);
  const int n = a.model()->hfield_nrow[id] * a.model()->hfield_ncol[id];
  const float* fa = a.model()->hfield_data + a.model()->hfield_adr[id];
  const float* fb = b.model()->hfield_data + b.model()->hfield_adr[id];
  bool varied = false;
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(fa[k], fb[k]);
    varied |= fa[k] != fa[0];
  }
  EXPECT_TRUE(varied);
  EXPECT_GE(mj_name2id(a.model(), mjOBJ_GEOM, "c5_obstacle"), 0);
  EXPECT_LT(a.start().x_m, 0.0) << "the robot starts behind the course";
}

}  // namespace
}  // namespace neurohex::sim

namespace neurohex::sim {
namespace {

// The terrain contact filter skips only pairs that cannot touch: a course walked with it gives
// bit-identical states and contacts to one walked without it.
TEST(CourseContactFilter, SkipsOnlyPairsThatCannotTouch) {
  WorldParams p;
  p.terrain.kind = TerrainKind::Course;
  p.terrain.course = "mixed";
  const auto walk = [&](bool filter) {
    World world(p);  // installs the filter
    mjcb_contactfilter = filter ? terrain_contact_filter : nullptr;
    world.reset(3);
    std::vector<double> trace;
    for (int t = 0; t < 400; ++t) {
      MotorCommand c = world.stand_command();
      for (std::size_t j = 0; j + 1 < c.target_rad.size(); ++j) {
        c.target_rad[j] += 0.4 * std::sin(0.3 * t + 1.7 * static_cast<double>(j));
      }
      world.step(c);
      const mjData* d = world.data();
      for (int i = 0; i < world.model()->nq; ++i) trace.push_back(d->qpos[i]);
      trace.push_back(d->ncon);
    }
    mjcb_contactfilter = terrain_contact_filter;
    return trace;
  };
  const auto with = walk(true), without = walk(false);
  ASSERT_EQ(with.size(), without.size());
  EXPECT_EQ(with, without);  // exact: the same contacts in the same order

  // It does skip: the far end of the course cannot touch the robot at the start.
  World world(p);
  world.reset(3);
  const mjModel* m = world.model();
  const int foot = mj_name2id(m, mjOBJ_GEOM, "R1_foot");
  const int far = mj_name2id(m, mjOBJ_GEOM, "c7_stair2");
  const int near = mj_name2id(m, mjOBJ_GEOM, "lead_in");
  ASSERT_GE(foot, 0);
  ASSERT_GE(far, 0);
  ASSERT_GE(near, 0);
  EXPECT_EQ(terrain_contact_filter(m, world.data(), foot, far), 1);
  EXPECT_EQ(terrain_contact_filter(m, world.data(), near, foot), 0);
}

}  // namespace
}  // namespace neurohex::sim
