// The exported scene (sim/scene_export.hpp) compiles in MuJoCo and moves exactly like the
// in-memory model; a saved world state (sim/world_state.hpp) continues bit for bit.
#include <gtest/gtest.h>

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
  walk(world, 40);
  const WorldState saved = world.save_state();
  const std::string bytes = world_state_to_bytes(world, saved);
  const auto expected = walk(world, 60);
  world.restore_state(saved);
  EXPECT_EQ(walk(world, 60), expected);
  World other(p);
  other.reset(9);  // another height field and noise
  other.restore_state(world_state_from_bytes(other, bytes));
  EXPECT_EQ(walk(other, 60), expected);
  WorldParams flat;
  World elsewhere(flat);
  EXPECT_THROW(elsewhere.restore_state(saved), InputError);
  EXPECT_THROW(world_state_from_bytes(elsewhere, bytes), InputError);
  EXPECT_THROW(world_state_from_bytes(world, bytes.substr(0, 100)), InputError);
}

}  // namespace
}  // namespace neurohex::sim
