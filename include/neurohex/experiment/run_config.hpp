#pragma once
/// @file run_config.hpp
/// Everything one scenario run is made of; saved as the resolved config (config.yaml) next to
/// every result, so `neurohex run --config <dir>/config.yaml` repeats the run exactly.
///
/// YAML layout (every key optional; absent keys keep the defaults):
/// @code
///   scenario: gap            # flat | gap | obstacle | stairs | uneven
///   gait: caterpillar        # wave | tetrapod | caterpillar | tripod (default: scenario's)
///   steps: 0                 # control steps; 0 = the scenario's time limit
///   seed: 1
///   weights: weights.json    # trained forward models (neurohex train); needed when adaptive
///   learn_online: false      # true: the forward models learn during the run (no weights needed)
///   contact_threshold: 0.25  # foot signal ≥ this counts as ground contact (agreement metric)
///   world: { robot: {...}, terrain: {...}, sensors: {...}, start: {...}, ... }
///   agent: { cpg: {...}, forward_model: {...}, integrator: {...}, reflexes: {...},
///            gap: {...}, climb: {...}, behaviours: {...},
///            ablation: {adaptation: true, reflexes: true, backbone: true} }
///   gait_selector: { range_enter: 0.3, gap_pitch_deg: 8, ... }   # gait: auto (docs/course.md)
/// @endcode
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "neurohex/control/controller.hpp"
#include "neurohex/control/gait_selector.hpp"
#include "neurohex/core/fields.hpp"
#include "neurohex/cpg/gait.hpp"
#include "neurohex/experiment/cpg_agent.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::experiment {

/// `gait: auto`: the behaviour selector chooses the gait while walking (course_agents.hpp).
inline constexpr std::string_view kAutoGait = "auto";

/// The gait model.md §6 uses for a scenario: flat tripod, gap caterpillar, obstacle and stairs
/// wave, uneven tetrapod.
cpg::Gait default_gait(sim::TerrainKind scenario);

/// The agent-side params (`agent:`) are the adaptive controller's (control/controller.hpp);
/// `agent.ablation.adaptation: false` runs the pure CPG (model.md §7 a).
using AgentConfig = control::ControllerParams;

/// One run.
struct RunConfig {
  sim::TerrainKind scenario = sim::TerrainKind::Flat;
  std::string gait;     ///< "" = default_gait(scenario)
  long long steps = 0;  ///< 0 = the scenario's time limit / control step
  long long seed = 1;   ///< ≥ 0
  std::string weights;  ///< trained forward models; "" = none
  /// The forward models learn online during the run (the paper's mode): from fresh reservoirs
  /// seeded by `seed`, or on from `weights` when given. Needs no weights file.
  bool learn_online = false;
  double contact_threshold = 0.25;  ///< [choose] see contact_agreement.hpp
  sim::WorldParams world;           ///< world.terrain.kind is overwritten by `scenario`
  AgentConfig agent;
  /// `gait: auto` only: the behaviour selector's thresholds (control/gait_selector.hpp).
  control::GaitSelectorParams gait_selector;

  /// The gait actually used.
  cpg::Gait resolved_gait() const;
  /// True when trained reservoir forward models must be loaded (adaptation on, reservoir
  /// predictor, not learning online).
  bool needs_weights() const;
  /// The number of steps actually run.
  long long resolved_steps() const;
  /// Validates everything (InputError naming the key); call before the simulation starts.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(scenario, gait, steps, seed, weights, learn_online, contact_threshold, world,
                  agent, gait_selector)
};

/// Reads a YAML config file into `config` (keys present override; unknown keys → InputError).
void load_run_config(const std::string& path, RunConfig& config);
/// The resolved config as YAML text (scenario, gait and steps filled in).
std::string resolved_config_yaml(const RunConfig& config);

}  // namespace neurohex::experiment
