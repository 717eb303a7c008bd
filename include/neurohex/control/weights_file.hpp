#pragma once
/// @file weights_file.hpp
/// The six trained forward models of one robot in one versioned JSON file (`neurohex train`
/// writes it, `neurohex run --weights` reads it). The format is recognised by its content:
/// @code
///   { "format": "neurohex-forward-models", "version": 1,
///     "gaits": ["wave", "tetrapod", "caterpillar", "tripod"],  // output order
///     "meta": { ... free-form: protocol, seed, steps ... },
///     "legs": { "R1": <neurohex-esn model, reservoir/model_file.hpp>, ..., "L3": ... } }
/// @endcode
/// Loading checks the format, the version, the gait list (it must equal kTrainedGaits: a file
/// of an older build, trained before tripod was, is refused with the advice to rerun
/// `neurohex train`), that all six legs are present with
/// one input and one output per gait, that no other key or leg is there, that the controller
/// params recorded in meta.controller_yaml (when present) read and validate like a config, and
/// everything reservoir/model_file.hpp checks; every error names the file and the part that is
/// wrong.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "neurohex/control/forward_model.hpp"
#include "neurohex/reservoir/esn.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::control {

struct ControllerParams;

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

/// Config keys under ControllerParams that define the networks a weights file holds.
inline constexpr std::string_view kNetworkPrefix = "forward_model.esn.";
/// Config keys a run may set differently from its training without a warning (what a run
/// switches off is its own choice).
inline constexpr std::string_view kRunOnlyPrefix = "ablation.";

/// Compares the controller params a run uses with those the weights at `path` were trained
/// under. Throws InputError when the networks' own params (forward_model.esn.*: size, leak,
/// readout, …) differ from the run's config, naming each key with both values (the run would
/// use the file's networks while its saved config.yaml claimed others). Returns one
/// "agent.KEY: trained A, this run B" line per other differing key (CPG constants, reflexes,
/// …: the run uses its own values; the caller prints them as warnings); empty when the file
/// records no controller params (made before they were recorded).
std::vector<std::string> check_weights_controller(const std::filesystem::path& path,
                                                  const ControllerParams& used);

/// The "meta" object of a weights file as JSON text.
std::string weights_meta(const std::filesystem::path& path);

}  // namespace neurohex::control
