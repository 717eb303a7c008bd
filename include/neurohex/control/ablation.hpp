#pragma once
/// @file ablation.hpp
/// The ablations of the controller by name: one list for the CLI (`run --ablation`,
/// `limits --ablation`), the reproduce report and the run summary (model.md §7).
///
/// A preset is a setting of `ControllerParams::ablation` and `forward_model.predictor`:
///
/// | name          | adaptation | reflexes | backbone | predictor |
/// |---------------|------------|----------|----------|-----------|
/// | `full`        | on         | on       | on       | reservoir |
/// | `pure_cpg`    | off        | –        | –        | reservoir |
/// | `no_reflexes` | on         | off      | on       | reservoir |
/// | `no_backbone` | on         | on       | off      | reservoir |
/// | `template`    | on         | on       | on       | template  |
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "neurohex/control/controller.hpp"

namespace neurohex::control {

enum class AblationPreset { Full, PureCpg, NoReflexes, NoBackbone, Template };
std::span<const std::pair<AblationPreset, std::string_view>> enum_names(AblationPreset);

/// The preset's name (`full`, `pure_cpg`, …).
std::string_view ablation_preset_name(AblationPreset preset);
/// The preset called `name`; InputError naming `where` and the valid names otherwise.
AblationPreset parse_ablation_preset(std::string_view name, std::string_view where);
/// "full, pure_cpg, no_reflexes, no_backbone, template".
std::string ablation_preset_list();

/// Switches the preset's parts off in `params` (on top of what is already off).
void apply(AblationPreset preset, ControllerParams& params);
/// The preset `params` is, or nothing for a combination that is no preset (e.g. reflexes and
/// backbone both off with adaptation on).
std::optional<AblationPreset> preset_of(const ControllerParams& params);
/// The name the run summary records: the preset's name, or for a combination the names of its
/// parts joined by '+' (`no_reflexes+no_backbone`, `pure_cpg+template`).
std::string ablation_label(const ControllerParams& params);

}  // namespace neurohex::control
