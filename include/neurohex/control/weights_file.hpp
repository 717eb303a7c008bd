#pragma once
/// @file weights_file.hpp
/// The six trained forward models of one robot in one versioned JSON file (`neurohex train`
/// writes it, `neurohex run --weights` reads it). The format is recognised by its content:
/// @code
///   { "format": "neurohex-forward-models", "version": 1,
///     "gaits": ["wave", "tetrapod", "caterpillar"],          // output order
///     "meta": { ... free-form: protocol, seed, steps ... },
///     "legs": { "R1": <neurohex-esn model, reservoir/model_file.hpp>, ..., "L3": ... } }
/// @endcode
/// Loading checks the format, the version, the gait list, that all six legs are present with
/// one input and one output per gait, and everything reservoir/model_file.hpp checks; every
/// error names the file and the part that is wrong.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "neurohex/control/forward_model.hpp"
#include "neurohex/reservoir/esn.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::control {

inline constexpr std::string_view kWeightsFormat = "neurohex-forward-models";
inline constexpr int kWeightsVersion = 1;

/// Six networks in leg order R1 R2 R3 L1 L2 L3.
using LegNetworks = std::array<reservoir::Esn, kLegCount>;

/// JSON text of six networks; `meta_json` is a JSON object text stored under "meta".
std::string weights_to_json(const std::array<const reservoir::Esn*, kLegCount>& legs,
                            std::string_view meta_json);

/// Writes the weights atomically.
void save_weights(const std::filesystem::path& path,
                  const std::array<const reservoir::Esn*, kLegCount>& legs,
                  std::string_view meta_json = "{}");

/// Parses weights; `source` names the file in messages.
LegNetworks weights_from_json(std::string_view text, std::string_view source);

/// Reads weights; throws InputError for a missing, truncated, corrupt, wrong-version or
/// wrong-shape file, with the file name and what is wrong.
LegNetworks load_weights(const std::filesystem::path& path);

/// Wraps loaded networks into forward models with `params`' foot-signal filters and predictor.
std::array<LegForwardModel, kLegCount> forward_models(const ForwardModelParams& params,
                                                      LegNetworks networks);

/// The "meta" object of a weights file as JSON text.
std::string weights_meta(const std::filesystem::path& path);

}  // namespace neurohex::control
