#pragma once
/// @file summary.hpp
/// The outcome fields of a run, named once. summary.json (runner.cpp) and the info dict of the
/// Python Env (python/src/bind_env.cpp) both walk visit_outcome_fields, the way visit_fields
/// names every parameter once, so the two cannot drift apart.
#include <nlohmann/json.hpp>

#include <optional>

#include "neurohex/experiment/metrics.hpp"

namespace neurohex::experiment {

/// A run's outcome: how far it got, the walk metrics and the verdict.
struct RunOutcome {
  long steps = 0;           ///< control steps done
  double sim_time_s = 0.0;  ///< simulated time of those steps
  WalkMetrics metrics;
  bool flipped = false;
  std::optional<bool> success;           ///< nullopt where the scenario has no criterion (flat)
  std::optional<double> success_time_s;  ///< when the success criterion was met
};

/// Calls v(name, value) for each outcome field, in summary.json's names; value is a long, a
/// double, a bool, a std::optional<double> or a std::optional<bool> (nullopt = JSON null).
template <class V>
void visit_outcome_fields(const RunOutcome& o, V& v) {
  const WalkMetrics& m = o.metrics;
  v("steps", o.steps);
  v("sim_time_s", o.sim_time_s);
  v("distance_m", m.distance_m);
  v("lateral_drift_m", m.lateral_drift_m);
  v("heading_change_deg", m.heading_change_deg);
  v("max_roll_deg", m.max_roll_deg);
  v("max_pitch_deg", m.max_pitch_deg);
  v("flipped", o.flipped);
  v("energy_j", m.energy_j);
  v("cost_of_transport", m.cost_of_transport);
  v("success", o.success);
  v("success_time_s", o.success_time_s);
}

namespace summary_detail {
/// Sets summary[name] = value (an empty optional as null).
struct JsonWriter {
  nlohmann::json& out;
  template <class T>
  void operator()(const char* name, const T& value) {
    out[name] = value;
  }
  template <class T>
  void operator()(const char* name, const std::optional<T>& value) {
    out[name] = value ? nlohmann::json(*value) : nlohmann::json(nullptr);
  }
};
}  // namespace summary_detail

/// Writes the outcome fields into a summary object.
inline void add_outcome_fields(const RunOutcome& o, nlohmann::json& summary) {
  summary_detail::JsonWriter writer{summary};
  visit_outcome_fields(o, writer);
}

}  // namespace neurohex::experiment
