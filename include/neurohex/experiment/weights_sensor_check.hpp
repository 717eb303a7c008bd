#pragma once
/// @file weights_sensor_check.hpp
/// Forward models learn the foot signal of the sensor they were trained with. `neurohex train`
/// records `foot_force_mean` (sim/sensors.hpp) in the weights file's meta; a run whose sensor
/// reads the force differently gets a warning, since its predictions would be off (the default
/// changed from the instantaneous force to the mean over the control period).
#include <filesystem>
#include <optional>
#include <string>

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

}  // namespace neurohex::experiment
