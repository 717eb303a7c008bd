#pragma once
/// @file error_integrator.hpp
/// The per-leg accumulators of model.md §4 that turn the filtered forward-model error ē into
/// reflex drives:
/// - **Stance** (the leg's CTr signal is falling): while |ē| > θ_s the leg has lost ground;
///   I += |ē|, D = ē(t) − ē(t−1), A = min(A_max, Kp·|ē| + Ki·I + Kd·D); else A = 0.
///   Kp = Kp0 + exp(g·MI), Ki = Kd = Ki0 + exp(g·MI).
/// - **Swing**: at the start of swing A_prev = the last A of the finished stance and A, I, D are
///   reset. The elevation accumulator E grows by |ē| while the error says "hit something" and is
///   reset otherwise; E is reset to 0 in stance.
/// - **Warm-up**: nothing accumulates during the first `warmup_steps` steps, so the start-up
///   transients (filters charging, the robot settling, delay lines filling) cannot trigger a
///   reflex.
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "neurohex/core/fields.hpp"

namespace neurohex::control {

/// Which errors feed the elevation accumulator E during swing.
enum class ElevationRule {
  /// [ref] E += |ē| while ē < θ_e (also accumulates small positive errors).
  Reference,
  /// The 2013 rule: only a negative error (the swinging foot met resistance) accumulates.
  NegativeOnly,
};
std::span<const std::pair<ElevationRule, std::string_view>> enum_names(ElevationRule);

/// Constants of model.md §4 (defaults are the [ref] values).
struct ErrorIntegratorParams {
  double search_threshold = 0.45;     ///< θ_s on |ē| in stance [ref]
  double drive_max = 500.0;           ///< A_max, cap of the stance drive A [ref]
  double kp_base = 10.0;              ///< Kp0 in Kp = Kp0 + exp(g·MI) [ref]
  double ki_base = 0.5;               ///< Ki0 = Kd0 in Ki = Kd = Ki0 + exp(g·MI) [ref]
  double gain_mi_exponent = 11.0;     ///< g [ref]
  double elevation_threshold = 0.35;  ///< θ_e of the Reference rule [ref]
  ElevationRule elevation_rule = ElevationRule::NegativeOnly;  ///< chosen by measurement
  /// E accumulates only once the foot signal d has risen above `unload_level` in this swing: a
  /// leg still carrying load at swing onset has not hit anything yet. Off = the [ref] rule. At
  /// the gap most elevations fire in the first 1–3 swing steps of a middle leg that still bears
  /// the body (the stance's error, carried by the slow filter ē, passes the trigger) [choose,
  /// measured in docs/results.md; off by default until the lead decides].
  bool elevation_after_unload = false;
  double unload_level = 0.0;  ///< d above this = unloaded (d: −1 loaded, +1 free) [choose]
  int warmup_steps = 300;  ///< ≈ 11 s at 27 Hz, several gait periods [choose; ref 1000 at 10 Hz]

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(search_threshold, drive_max, kp_base, ki_base, gain_mi_exponent,
                  elevation_threshold, elevation_rule, elevation_after_unload, unload_level,
                  warmup_steps)
};

/// Memory of one leg's integrator. The public fields are also its outputs.
struct ErrorIntegratorState {
  double drive = 0.0;       ///< A: stance drive of the searching reflex
  double drive_prev = 0.0;  ///< A_prev: the last A of the previous stance
  double integral = 0.0;    ///< I
  double derivative = 0.0;  ///< D
  double elevation = 0.0;   ///< E: swing accumulator of the elevation reflex
  double last_error = 0.0;  ///< ē(t−1)
  bool was_stance = true;   ///< stance flag of the previous step
  bool unloaded = false;    ///< the foot has unloaded in this swing (elevation_after_unload)
  int steps = 0;            ///< steps seen, for the warm-up
};

/// True once the warm-up is over.
bool warmed_up(const ErrorIntegratorParams& params, const ErrorIntegratorState& state);

/// What one leg's integrator reads each step.
struct ErrorIntegratorIn {
  bool stance = true;           ///< the CPG's stance flag
  double filtered_error = 0.0;  ///< ē(t)
  double mi = 0.0;              ///< the CPG's effective MI
  double target = -1.0;         ///< d(t), the preprocessed foot signal (−1 loaded)
};

/// Advances one leg by one control step.
void error_integrator_step(const ErrorIntegratorParams& params, ErrorIntegratorState& state,
                           const ErrorIntegratorIn& in);

}  // namespace neurohex::control
