#pragma once
/// @file world_state.hpp
/// A saved World: everything its future depends on, so that restoring it makes the next
/// steps bit-identical to those after the save.
///
/// That is the whole mjData (mj_copyData), the height field drawn at reset, and the World's
/// own state: sensor-noise generator, servo targets, foot-force sums, warning counters,
/// energy, step count, failure, fault injector, start pose, and which body, sensor and ground
/// changes are in force (the model is put back into them). A state belongs to one scene: it
/// carries a fingerprint of the MJCF text and of the MuJoCo version, and restore_state()
/// refuses a state of another scene (InputError naming both).
///
/// to_bytes()/from_bytes() serialise it (for pickle). The bytes hold the integration state of
/// mjData (time, qpos, qvel, act, qacc_warmstart, ctrl, applied forces, mocap) and what the
/// World reads between steps (sensordata, body poses); restoring runs mj_forward and then
/// writes those back, so the next steps are again bit-identical (python tests check both).
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "neurohex/sim/world.hpp"

namespace neurohex::sim {

/// Version of the WorldState byte format (bump on any change).
inline constexpr std::uint32_t kWorldStateVersion = 2;

struct WorldState {
  std::uint64_t scene_fingerprint = 0;  ///< FNV-1a of the MJCF text and the MuJoCo version
  std::shared_ptr<const mjData> data;   ///< full copy of the MuJoCo data
  std::vector<float> hfield;            ///< the model's height-field data
  StartPose start;
  std::mt19937_64 noise_rng;
  std::normal_distribution<double> noise{0.0, 1.0};
  std::array<double, kJointCount> servo_target{};
  std::array<double, kLegCount> foot_force_sum{};
  int foot_force_count = 0;
  std::array<int, mjNWARNING> warnings_seen{};
  double energy_j = 0.0;
  double time_origin_s = 0.0;
  /// The time of the last application of the body, sensor and ground changes (changes.hpp):
  /// restoring puts the model back into the changes in force then.
  double changes_time_s = 0.0;
  long steps = 0;
  std::string failure;
  FaultInjector faults;
};

/// FNV-1a 64 of the scene text and the MuJoCo version string: what a state must match.
std::uint64_t scene_fingerprint(const World& world);

/// The state as bytes (format kWorldStateVersion) and back. from_bytes needs the World the
/// state is for (its model gives the array sizes) and throws InputError for bytes of another
/// version, another scene or a truncated buffer.
std::string world_state_to_bytes(const World& world, const WorldState& state);
WorldState world_state_from_bytes(const World& world, const std::string& bytes);

}  // namespace neurohex::sim
