#pragma once
/// @file entry_points.hpp
/// The code each libFuzzer target runs on one input, shared with the GoogleTest that replays
/// the regression inputs and the seed corpora under the normal build
/// (tests/fuzz_regressions/). Every entry point feeds the text to one parser of the project and
/// then checks what a successful parse must guarantee.
///
/// Contract: the only acceptable outcomes are success or neurohex::InputError (a clear message
/// about bad input). A broken guarantee throws FuzzBug; any other exception, a crash, a
/// sanitizer report or a hang is a bug too.
#include <stdexcept>
#include <string_view>

namespace neurohex::fuzz {

/// A successful parse that broke one of its guarantees (e.g. a NaN got through).
class FuzzBug : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// neurohex::parse_series: every value finite, at most one value per line.
void fuzz_series(std::string_view text);

/// YAML text → neurohex::parse_yaml → load_params into cpg::CpgParams → validate; a valid
/// config must survive params_to_yaml → load_params unchanged and drive 20 CPG steps with
/// finite joint targets.
void fuzz_config(std::string_view text);

/// reservoir::model_from_json; a loaded model must save and load back to the same text and
/// give finite states and predictions for a few steps with learning off.
void fuzz_model(std::string_view text);

/// control::weights_from_json; six networks with 1 input and 3 outputs each that give finite
/// predictions for a few steps.
void fuzz_weights(std::string_view text);

/// sweep::parse_spec (base folder /tmp) and, for grids of at most kSmallGrid points,
/// expand_grid (size = product of the value counts, unique ids) and point_config.
void fuzz_sweep_spec(std::string_view text);

/// Largest grid the sweep target expands (bigger ones are only parsed, to keep runs fast).
inline constexpr double kSmallGrid = 4096;

}  // namespace neurohex::fuzz
