#pragma once
/// @file model_file.hpp
/// Saving and loading a trained Esn as a versioned JSON document holding every parameter,
/// weight and the state, so a loaded model continues exactly where the saved one stopped.
///
/// Layout (version 1):
/// @code
///   { "format": "neurohex-esn", "version": 1, "seed": 1, "inputs": 1, "outputs": 1,
///     "params": { "reservoir": {...}, "ip": {...}, "rls": {...}, "readout": {...} },
///     "weights": { "input_weights": [[..]], "weights": [[..]], "gain": [..], "bias": [..],
///                  "readout": [[..]], "covariance": [[..]] },
///     "state": { "x": [..], "learning": false, "learning_steps": 3200 } }
/// @endcode
/// Matrices are lists of rows. Loading checks the format name, the version, every key, every
/// shape and that every number is finite, and throws InputError saying exactly what is wrong
/// (e.g. "model.json: weights.readout: row 0: has 29 values, expected 30").
#include <filesystem>
#include <string>
#include <string_view>

#include "neurohex/reservoir/esn.hpp"

namespace neurohex::reservoir {

inline constexpr std::string_view kModelFormat = "neurohex-esn";
inline constexpr int kModelVersion = 1;

/// The model as JSON text.
std::string model_to_json(const Esn& model);

/// Parses a model; `source` names the file in error messages.
Esn model_from_json(std::string_view text, std::string_view source);

/// Writes the model atomically (core/atomic_file.hpp).
void save_model(const std::filesystem::path& path, const Esn& model);

/// Reads a model; throws InputError for a missing, unreadable, truncated, corrupted,
/// wrong-version or wrong-shape file.
Esn load_model(const std::filesystem::path& path);

}  // namespace neurohex::reservoir
