// The exported scene (sim/scene_export.hpp) compiles in MuJoCo and moves exactly like the
// in-memory model; a saved world state (sim/world_state.hpp) continues bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "neurohex/sim/scene_export.hpp"
#include "neurohex/sim/world.hpp"
#include "neurohex/sim/world_state.hpp"

namespace neurohex::sim {
namespace {

constexpr int kPhysicsSteps = 100;

std::vector<mjtNum> run_physics(const mjModel* m, mjData* d) {
  std::vector<mjtNum> trace;
  for (int k = 0; k < kPhysicsSteps; ++k) {
    mj_step(m, d);
    trace.insert(trace.end(), d->qpos, d->qpos + m->nq);
    trace.insert(trace.end(), d->qvel, d->qvel + m->nv);
  }
  return trace;
}

/// The ground height (m) of every height-field sample: geom z + elevation · data.
std::vector<double> hfield_heights(const mjModel* m) {
  const int h = mj_name2id(m, mjOBJ_HFIELD, std::string(kUnevenHfieldName).c_str());
  const int g = mj_name2id(m, mjOBJ_GEOM, "patch");
  std::vector<double> z;
  for (int k = 0; k < m->hfield_nrow[h] * m->hfield_ncol[h]; ++k) {
    z.push_back(m->geom_pos[3 * g + 2] +
                m->hfield_size[4 * h + 2] * m->hfield_data[m->hfield_adr[h] + k]);
  }
  return z;
}

void expect_same_heights(const mjModel* a, const mjModel* b) {
  const auto za = hfield_heights(a), zb = hfield_heights(b);
  ASSERT_EQ(za.size(), zb.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < za.size(); ++k) worst = std::max(worst, std::abs(za[k] - zb[k]));
  EXPECT_LT(worst, 1e-7);  // float rounding of MuJoCo's rescaling, ≪ the 1 mm of a height
}

class SceneExport : public ::testing::TestWithParam<TerrainKind> {};

TEST_P(SceneExport, CompiledFileGivesTheSameFirstPhysicsSteps) {
  WorldParams p;
  p.terrain.kind = GetParam();
  World world(p);
  world.reset(3);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("neurohex_scene_export_" + std::string(terrain_name(p.terrain.kind)));
  std::filesystem::create_directories(dir);
  const auto xml = (dir / "scene.xml").string();
  write_scene(world, xml);
  char error[1000] = "";
  mjModel* loaded = mj_loadXML(xml.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(loaded, nullptr) << error;
  const mjModel* m = world.model();
  ASSERT_EQ(loaded->nq, m->nq);
  ASSERT_EQ(loaded->nbody, m->nbody);
  ASSERT_EQ(loaded->nkey, 1);
  if (p.terrain.kind == TerrainKind::Uneven) expect_same_heights(m, loaded);
  // the in-memory world's state vs the file's keyframe "start" (+ the solver's warm start)
  mjData* a = mj_copyData(nullptr, m, world.data());
  mjData* b = mj_makeData(loaded);
  mj_resetDataKeyframe(loaded, b, 0);
  mju_copy(b->qacc_warmstart, a->qacc_warmstart, m->nv);
  const auto ta = run_physics(m, a), tb = run_physics(loaded, b);
  EXPECT_EQ(ta, tb);  // bit for bit
  mj_deleteData(a);
  mj_deleteData(b);
  mj_deleteModel(loaded);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(AllTerrains, SceneExport,
                         ::testing::Values(TerrainKind::Flat, TerrainKind::Gap,
                                           TerrainKind::Obstacle, TerrainKind::Stairs,
                                           TerrainKind::Uneven));

std::vector<double> walk(World& w, int steps) {
  std::vector<double> trace;
  MotorCommand c = w.stand_command();
  for (int t = 0; t < steps; ++t) {
    c.target_rad[1] = 0.3 * std::sin(0.2 * t);  // R1.CTr swings
    const SensorFrame f = w.step(c);
    trace.insert(trace.end(), f.joint_angle_rad.begin(), f.joint_angle_rad.end());
    trace.insert(trace.end(), f.foot_contact.begin(), f.foot_contact.end());
  }
  return trace;
}

TEST(WorldState, RestoreAndBytesContinueBitForBit) {
  WorldParams p;
  p.terrain.kind = TerrainKind::Uneven;
  World world(p);
  world.reset(5);
  walk(world, 20);
  const WorldState saved = world.save_state();
  const std::string bytes = world_state_to_bytes(world, saved);
  const auto expected = walk(world, 30);
  world.restore_state(saved);
  EXPECT_EQ(walk(world, 30), expected);
  World other(p);
  other.reset(9);  // another height field and noise
  other.restore_state(world_state_from_bytes(other, bytes));
  EXPECT_EQ(walk(other, 30), expected);
  WorldParams flat;
  World elsewhere(flat);
  EXPECT_THROW(elsewhere.restore_state(saved), InputError);
  EXPECT_THROW(world_state_from_bytes(elsewhere, bytes), InputError);
  EXPECT_THROW(world_state_from_bytes(world, bytes.substr(0, 100)), InputError);
}

}  // namespace
}  // namespace neurohex::sim
