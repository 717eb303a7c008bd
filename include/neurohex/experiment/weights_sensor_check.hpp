#pragma once
/// @file weights_sensor_check.hpp
/// Forward models learn the foot signal of the sensor they were trained with. `neurohex train`
/// records `foot_force_mean` (sim/sensors.hpp) in the weights file's meta; a run whose sensor
/// reads the force differently gets a warning, since its predictions would be off (the default
/// changed from the instantaneous force to the mean over the control period).
#include <filesystem>
#include <optional>
#include <string>

#include "neurohex/control/controller.hpp"
#include "neurohex/sim/sensors.hpp"

namespace neurohex::experiment {

/// The meta key the training writes.
inline constexpr const char* kFootForceMeanKey = "foot_force_mean";

/// A warning (no trailing newline) when the weights at `path` were trained with another
/// foot-force reading than `sensors` uses (a file that does not record it counts as the
/// instantaneous reading, the only one of the versions before); else empty.
/// Empty too for a missing or unreadable file: loading it reports that.
std::optional<std::string> weights_sensor_mismatch(const std::filesystem::path& path,
                                                   const sim::SensorParams& sensors);

/// Prints the warning above, if any, to stderr as "warning: …". Nothing for an empty path.
void warn_on_weights_sensor_mismatch(const std::filesystem::path& path,
                                     const sim::SensorParams& sensors);

/// Every warning a run with the weights at `path` should print before it starts: the sensor
/// check above, and one line per controller key whose trained value differs from the run's
/// (control::check_weights_controller). Nothing for an empty path. Every command that runs
/// the controller with a weights file calls it.
void warn_on_weights_mismatch(const std::filesystem::path& path, const sim::SensorParams& sensors,
                              const control::ControllerParams& agent);

}  // namespace neurohex::experiment
