#include "neurohex/control/ablation.hpp"

#include <array>

#include "neurohex/core/error.hpp"

namespace neurohex::control {
namespace {

constexpr std::array<std::pair<AblationPreset, std::string_view>, 5> kPresetNames = {{
    {AblationPreset::Full, "full"},
    {AblationPreset::PureCpg, "pure_cpg"},
    {AblationPreset::NoReflexes, "no_reflexes"},
    {AblationPreset::NoBackbone, "no_backbone"},
    {AblationPreset::Template, "template"},
}};

bool uses_template(const ControllerParams& p) {
  return p.forward_model.predictor == Predictor::Template;
}

}  // namespace

std::span<const std::pair<AblationPreset, std::string_view>> enum_names(AblationPreset) {
  return kPresetNames;
}

std::string_view ablation_preset_name(AblationPreset preset) {
  for (const auto& [p, name] : kPresetNames) {
    if (p == preset) return name;
  }
  return "full";
}

std::string ablation_preset_list() {
  std::string list;
  for (const auto& [p, name] : kPresetNames) {
    if (!list.empty()) list += ", ";
    list += name;
  }
  return list;
}

AblationPreset parse_ablation_preset(std::string_view name, std::string_view where) {
  for (const auto& [p, n] : kPresetNames) {
    if (n == name) return p;
  }
  throw InputError(std::string(where) + " " + std::string(name) +
                   ": unknown ablation; valid: " + ablation_preset_list());
}

void apply(AblationPreset preset, ControllerParams& params) {
  switch (preset) {
    case AblationPreset::Full:
      return;
    case AblationPreset::PureCpg:
      params.ablation.adaptation = false;
      return;
    case AblationPreset::NoReflexes:
      params.ablation.reflexes = false;
      return;
    case AblationPreset::NoBackbone:
      params.ablation.backbone = false;
      return;
    case AblationPreset::Template:
      params.forward_model.predictor = Predictor::Template;
      return;
  }
}

std::optional<AblationPreset> preset_of(const ControllerParams& p) {
  const Ablation& a = p.ablation;
  const bool templ = uses_template(p);
  if (!a.adaptation) return templ ? std::nullopt : std::optional(AblationPreset::PureCpg);
  if (a.reflexes && a.backbone) return templ ? AblationPreset::Template : AblationPreset::Full;
  if (templ || a.reflexes == a.backbone) return std::nullopt;
  return a.reflexes ? AblationPreset::NoBackbone : AblationPreset::NoReflexes;
}

std::string ablation_label(const ControllerParams& p) {
  if (const auto preset = preset_of(p)) return std::string(ablation_preset_name(*preset));
  std::string name;
  const auto add = [&name](AblationPreset part) {
    if (!name.empty()) name += '+';
    name += ablation_preset_name(part);
  };
  if (!p.ablation.adaptation) add(AblationPreset::PureCpg);
  if (p.ablation.adaptation && !p.ablation.reflexes) add(AblationPreset::NoReflexes);
  if (p.ablation.adaptation && !p.ablation.backbone) add(AblationPreset::NoBackbone);
  if (uses_template(p)) add(AblationPreset::Template);
  return name;
}

}  // namespace neurohex::control
