// Each terrain's geometry matches its parameters (probed with vertical rays in the compiled
// model), and bad sizes are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../support/input_error.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::sim {
namespace {

// Height of the terrain at (x, y): a ray cast straight down from z = 2 m, robot excluded.
double ground_z(const World& world, double x, double y) {
  const double start[3] = {x, y, 2.0};
  const double down[3] = {0.0, 0.0, -1.0};
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 1, 1, 1};
  int geom = -1;
  // Terrain geoms belong to the world body; exclude the robot by casting with flg_static only
  // after moving the robot far away.
  const double dist = mj_ray(world.model(), world.data(), start, down, groups, 1, -1, &geom);
  return dist < 0 ? -1e9 : 2.0 - dist;
}

World make_world(const TerrainParams& t) {
  WorldParams p;
  p.terrain = t;
  return World(p);
}

// Moves the robot out of the way of the rays.
void park_robot(World& world) {
  world.reset(1);
  world.data()->qpos[0] = -50.0;
  mj_forward(world.model(), world.data());
}

TEST(Terrain, GapHasPlatformsAtZeroAndFloorBelow) {
  TerrainParams t;
  t.kind = TerrainKind::Gap;
  t.gap_width_m = 0.22;
  World w = make_world(t);
  park_robot(w);
  EXPECT_NEAR(ground_z(w, -0.01, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(ground_z(w, 0.01, 0.0), -0.3, 1e-9);
  EXPECT_NEAR(ground_z(w, 0.21, 0.0), -0.3, 1e-9);
  EXPECT_NEAR(ground_z(w, 0.23, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(ground_z(w, 0.5, 0.49), 0.0, 1e-9);
  EXPECT_NEAR(ground_z(w, 0.5, 0.51), -0.3, 1e-9) << "platforms are 1 m wide";
  EXPECT_DOUBLE_EQ(w.layout().feature_end_x_m, 0.22);
}

TEST(Terrain, ObstacleBoxHasItsHeightAndDepth) {
  TerrainParams t;
  t.kind = TerrainKind::Obstacle;
  t.obstacle_height_m = 0.11;
  World w = make_world(t);
  park_robot(w);
  EXPECT_NEAR(ground_z(w, -0.01, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(ground_z(w, 0.01, 0.0), 0.11, 1e-9);
  EXPECT_NEAR(ground_z(w, 0.29, 0.0), 0.11, 1e-9);
  EXPECT_NEAR(ground_z(w, 0.31, 0.0), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.layout().top_z_m, 0.11);
  EXPECT_DOUBLE_EQ(w.layout().feature_end_x_m, 0.3);
}

TEST(Terrain, StairsHaveTheirRisersTreadsAndLanding) {
  TerrainParams t;
  t.kind = TerrainKind::Stairs;
  t.stairs_steps = 3;
  t.stairs_rise_m = 0.05;
  t.stairs_tread_m = 0.2;
  World w = make_world(t);
  park_robot(w);
  EXPECT_NEAR(ground_z(w, -0.01, 0.0), 0.0, 1e-9);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ground_z(w, i * 0.2 + 0.01, 0.0), (i + 1) * 0.05, 1e-9) << "step " << i;
  }
  const double landing_end = 2 * 0.2 + 1.0;
  EXPECT_NEAR(ground_z(w, landing_end - 0.01, 0.0), 0.15, 1e-9);
  EXPECT_NEAR(ground_z(w, landing_end + 0.01, 0.0), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.layout().feature_end_x_m, 0.4);
  EXPECT_DOUBLE_EQ(w.layout().top_z_m, 0.15);
}

TEST(Terrain, UnevenPatchFollowsTheSeededFieldThenFlat) {
  TerrainParams t;
  t.kind = TerrainKind::Uneven;
  t.uneven_relief_m = 0.04;
  World w = make_world(t);
  park_robot(w);  // reset(1) wrote the field of seed 1
  const HeightField f = make_uneven_field(t, derive_seed(1, 2));
  ASSERT_EQ(f.cols, 41);
  ASSERT_EQ(f.rows, 21);
  double peak = 0.0;
  for (double h : f.height_m) peak = std::max(peak, std::abs(h));
  EXPECT_NEAR(peak, 0.04, 1e-12);
  double max_err = 0.0;
  for (int r = 1; r < f.rows - 1; r += 3) {
    for (int c = 1; c < f.cols - 1; c += 3) {
      const double x = c * t.uneven_cell_m, y = -0.5 + r * t.uneven_cell_m;
      max_err = std::max(max_err, std::abs(ground_z(w, x, y) - f.at(r, c)));
    }
  }
  EXPECT_LT(max_err, 1e-4);
  EXPECT_NEAR(ground_z(w, 2.05, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(ground_z(w, -0.05, 0.0), 0.0, 1e-9);
  const HeightField other = make_uneven_field(t, 99);
  EXPECT_NE(other.height_m, f.height_m) << "another seed, another field";
}

TEST(Terrain, BadSizesAreRefusedWithTheirName) {
  auto message = [](TerrainParams t) {
    return test::input_error_of([&] { t.validate("terrain"); });
  };
  TerrainParams t;
  t.gap_width_m = 1.5;
  EXPECT_NE(message(t).find("gap_width_m"), std::string::npos);
  t = {};
  t.gap_width_m = -0.1;
  EXPECT_NE(message(t).find("gap_width_m"), std::string::npos);
  t = {};
  t.obstacle_height_m = 0.0;
  EXPECT_NE(message(t).find("obstacle_height_m"), std::string::npos);
  t = {};
  t.stairs_steps = 0;
  EXPECT_NE(message(t).find("stairs_steps"), std::string::npos);
  t = {};
  EXPECT_EQ(message(t), "");
  EXPECT_THROW(parse_terrain("moon"), InputError);
  EXPECT_EQ(parse_terrain("stairs"), TerrainKind::Stairs);
}

}  // namespace
}  // namespace neurohex::sim
