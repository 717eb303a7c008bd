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
  const std::string retrain = fmt::format("retrain with `neurohex train --out {}`", path.string());
  if (!recorded) {
    return fmt::format(
        "{}: these forward models do not say which foot-force reading they learned (written by an "
        "older neurohex, whose default was {}); this run reads {}: {}",
        path.string(), reading(false), reading(sensors.foot_force_mean), retrain);
  }
  const bool trained_mean = meta[kFootForceMeanKey].get<bool>();
  if (trained_mean == sensors.foot_force_mean) return std::nullopt;
  return fmt::format(
      "{}: these forward models learned {}, but this run reads {} "
      "(world.sensors.foot_force_mean): {}",
      path.string(), reading(trained_mean), reading(sensors.foot_force_mean), retrain);
}

void warn_on_weights_sensor_mismatch(const std::filesystem::path& path,
                                     const sim::SensorParams& sensors) {
  if (path.empty()) return;
  if (const auto w = weights_sensor_mismatch(path, sensors))
    fmt::print(stderr, "warning: {}\n", *w);
}

}  // namespace neurohex::experiment
