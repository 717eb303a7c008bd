#include "neurohex/experiment/weights_sensor_check.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "neurohex/control/weights_file.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::experiment {

namespace {
const char* reading(bool mean) {
  return mean ? "the mean foot force over the control period"
              : "the instantaneous foot force (last physics substep)";
}
}  // namespace

std::optional<std::string> weights_sensor_mismatch(const std::filesystem::path& path,
                                                   const sim::SensorParams& sensors) {
  std::string meta_text;
  try {
    meta_text = control::weights_meta(path);
  } catch (const InputError&) {
    return std::nullopt;  // the run reports a missing or broken file itself, with its message
  }
  const auto meta = nlohmann::json::parse(meta_text, nullptr, false);
  const bool recorded =
      meta.is_object() && meta.contains(kFootForceMeanKey) && meta[kFootForceMeanKey].is_boolean();
  // A file that does not say comes from a version whose only reading was the instantaneous one.
  const bool trained_mean = recorded && meta[kFootForceMeanKey].get<bool>();
  if (trained_mean == sensors.foot_force_mean) return std::nullopt;
  const std::string learned =
      recorded ? fmt::format("learned {}", reading(trained_mean))
               : fmt::format(
                     "do not say which foot-force reading they learned (written by an older "
                     "neurohex, whose default was {})",
                     reading(false));
  return fmt::format(
      "{}: these forward models {}, but this run reads {} "
      "(world.sensors.foot_force_mean): retrain with `neurohex train --out {}`",
      path.string(), learned, reading(sensors.foot_force_mean), path.string());
}

void warn_on_weights_sensor_mismatch(const std::filesystem::path& path,
                                     const sim::SensorParams& sensors) {
  if (path.empty()) return;
  if (const auto w = weights_sensor_mismatch(path, sensors))
    fmt::print(stderr, "warning: {}\n", *w);
}

void warn_on_weights_mismatch(const std::filesystem::path& path, const sim::SensorParams& sensors,
                              const control::ControllerParams& agent) {
  if (path.empty()) return;
  warn_on_weights_sensor_mismatch(path, sensors);
  for (const auto& d : control::check_weights_controller(path, agent))
    fmt::print(stderr, "warning: {} was trained under other controller params: {}\n", path.string(),
               d);
}

}  // namespace neurohex::experiment
