#include "neurohex/control/weights_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "neurohex/control/controller.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/escape.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/reservoir/model_file.hpp"

namespace neurohex::control {

namespace {
using nlohmann::json;

[[noreturn]] void fail(std::string_view source, std::string_view what) {
  throw InputError(fmt::format("{}: {}", source, what));
}

json gait_names() {
  json names = json::array();
  for (const auto g : kTrainedGaits) names.push_back(std::string(cpg::gait_name(g)));
  return names;
}

json parse_document(std::string_view text, std::string_view source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 1e999
    fail(source,
         fmt::format("not valid JSON (truncated or corrupt?): {}", escaped(untagged(e.what()))));
  }
  if (!doc.is_object()) fail(source, "must be a JSON object");
  return doc;
}

/// The keys of a weights file and of its `legs` object; anything else (an extra leg "R7", a
/// misspelt section) is refused rather than ignored.
void check_known_keys(const json& doc, std::string_view source) {
  constexpr std::array<std::string_view, 5> kTopKeys = {"format", "version", "gaits", "meta",
                                                        "legs"};
  for (const auto& [key, value] : doc.items()) {
    if (std::find(kTopKeys.begin(), kTopKeys.end(), key) == kTopKeys.end()) {
      fail(source, fmt::format("unknown key '{}'; valid keys: format, version, gaits, meta, legs",
                               printable(key)));
    }
  }
  for (const auto& item : doc["legs"].items()) {
    // A named local, not a structured binding: clang 14 (the fuzz build) cannot capture one.
    const std::string& key = item.key();
    const bool is_leg = std::any_of(kAllLegs.begin(), kAllLegs.end(),
                                    [&](Leg leg) { return leg_name(leg) == key; });
    if (!is_leg) {
      fail(source, fmt::format("legs: unknown leg '{}'; the legs are R1, R2, R3, L1, L2, L3",
                               printable(key)));
    }
  }
}

/// The controller params recorded in meta.controller_yaml (by `neurohex train`), read and
/// validated like a config file; nullopt for a file without the record.
std::optional<ControllerParams> recorded_controller(const json& doc, std::string_view source) {
  if (!doc.contains("meta") || !doc["meta"].is_object()) return std::nullopt;
  const json& meta = doc["meta"];
  if (!meta.contains("controller_yaml")) return std::nullopt;
  const std::string where = fmt::format("{}: meta.controller_yaml", source);
  if (!meta["controller_yaml"].is_string()) fail(where, "must be text (a YAML mapping)");
  ControllerParams params;
  load_params(parse_yaml(meta["controller_yaml"].get<std::string>(), where), where, params);
  params.validate(where);
  return params;
}

void check_header(const json& doc, std::string_view source) {
  if (doc.contains("format") && !doc["format"].is_string()) {
    fail(source, fmt::format("key 'format' must be text (\"{}\"), not {}", kWeightsFormat,
                             printable(doc["format"].dump())));
  }
  const auto format = doc.value("format", std::string());
  if (format == reservoir::kModelFormat) {
    fail(source,
         "this is a single reservoir model (from 'neurohex fm eval --save'), not forward-model "
         "weights; make weights with 'neurohex train --out FILE'");
  }
  if (format != kWeightsFormat) {
    fail(source, fmt::format("not a neurohex weights file (format '{}', expected '{}')", format,
                             kWeightsFormat));
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer() ||
      doc["version"].get<int>() != kWeightsVersion) {
    fail(source, fmt::format("unsupported version {} (this build reads version {})",
                             doc.contains("version") ? doc["version"].dump() : "(missing)",
                             kWeightsVersion));
  }
  if (!doc.contains("gaits") || doc["gaits"] != gait_names()) {
    // A file of an older build (wave, tetrapod, caterpillar: before tripod was trained) would
    // leave flat ground's default gait without an output; retraining takes seconds.
    fail(source, fmt::format("gaits {} do not match the gaits {} this build trains (a file from "
                             "an older neurohex?); make new weights with 'neurohex train --out "
                             "FILE'",
                             doc.contains("gaits") ? printable(doc["gaits"].dump()) : "(missing)",
                             gait_names().dump()));
  }
  if (!doc.contains("legs") || !doc["legs"].is_object()) fail(source, "missing object 'legs'");
  check_known_keys(doc, source);
}

reservoir::Esn load_leg(const json& legs, Leg leg, std::string_view source) {
  const std::string name(leg_name(leg));
  if (!legs.contains(name)) fail(source, fmt::format("legs: missing leg '{}'", name));
  const std::string where = fmt::format("{}: legs.{}", source, name);
  auto net = reservoir::model_from_json(legs[name].dump(), where);
  const auto outputs = static_cast<int>(kTrainedGaits.size());
  if (net.inputs() != 1 || net.outputs() != outputs) {
    fail(where, fmt::format("has {} inputs and {} outputs, expected 1 and {}", net.inputs(),
                            net.outputs(), outputs));
  }
  return net;
}

template <std::size_t... I>
std::array<LegForwardModel, kLegCount> wrap_all(const ForwardModelParams& params,
                                                LegNetworks& networks, std::index_sequence<I...>) {
  return {LegForwardModel(params, std::move(networks[I]))...};
}

template <std::size_t... I>
LegNetworks load_all(const json& legs, std::string_view source, std::index_sequence<I...>) {
  return {load_leg(legs, static_cast<Leg>(I), source)...};
}
}  // namespace

std::string weights_to_json(const std::array<const reservoir::Esn*, kLegCount>& legs,
                            std::string_view meta_json) {
  json doc;
  doc["format"] = kWeightsFormat;
  doc["version"] = kWeightsVersion;
  doc["gaits"] = gait_names();
  doc["meta"] = json::parse(meta_json);
  json out = json::object();
  for (const Leg leg : kAllLegs) {
    out[std::string(leg_name(leg))] =
        json::parse(reservoir::model_to_json(*legs[static_cast<std::size_t>(leg_index(leg))]));
  }
  doc["legs"] = std::move(out);
  return doc.dump();
}

void save_weights(const std::filesystem::path& path,
                  const std::array<const reservoir::Esn*, kLegCount>& legs,
                  std::string_view meta_json) {
  write_file_atomically(path, weights_to_json(legs, meta_json));
}

LegNetworks weights_from_json(std::string_view text, std::string_view source) {
  const json doc = parse_document(text, source);
  try {
    check_header(doc, source);
    recorded_controller(doc, source);
    return load_all(doc["legs"], source, std::make_index_sequence<kLegCount>{});
  } catch (const json::exception& e) {  // e.g. a "format" that is not text
    fail(source, fmt::format("malformed weights file: {}", escaped(untagged(e.what()))));
  }
}

LegNetworks load_weights(const std::filesystem::path& path) {
  return weights_from_json(read_text_file(path), path.string());
}

std::array<LegForwardModel, kLegCount> forward_models(const ForwardModelParams& params,
                                                      LegNetworks networks) {
  return wrap_all(params, networks, std::make_index_sequence<kLegCount>{});
}

namespace {
/// Every leaf of a params mapping as "dotted.key" → its YAML text.
void flatten(const YAML::Node& node, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  if (node.IsMap()) {
    for (const auto& item : node) {
      flatten(item.second,
              prefix.empty() ? item.first.as<std::string>()
                             : prefix + "." + item.first.as<std::string>(),
              out);
    }
    return;
  }
  if (node.IsScalar()) {  // numbers in their shortest form: "1.4", not "1.3999999999999999"
    double number = 0.0;
    if (YAML::convert<double>::decode(node, number)) {
      out[prefix] = fmt::format("{}", number);
      return;
    }
  }
  YAML::Emitter e;
  e << YAML::Flow << node;
  out[prefix] = e.c_str();
}

std::map<std::string, std::string> flat(const ControllerParams& p) {
  std::map<std::string, std::string> out;
  flatten(params_to_yaml(p), "", out);
  return out;
}

bool starts_with(const std::string& s, std::string_view prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

/// "key: trained A, this run B" for every leaf under `prefix` (or outside it) that differs.
std::vector<std::string> differences(const std::map<std::string, std::string>& trained,
                                     const std::map<std::string, std::string>& used,
                                     std::string_view prefix, bool inside) {
  std::vector<std::string> out;
  for (const auto& [key, value] : used) {
    if (starts_with(key, prefix) != inside || starts_with(key, kRunOnlyPrefix)) continue;
    const auto it = trained.find(key);
    if (it != trained.end() && it->second != value) {
      out.push_back(fmt::format("agent.{}: trained {}, this run {}", key, it->second, value));
    }
  }
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : "; ") + i;
  return out;
}
}  // namespace

std::vector<std::string> check_weights_controller(const std::filesystem::path& path,
                                                  const ControllerParams& used) {
  const std::string text = read_text_file(path);
  const LegNetworks networks = weights_from_json(text, path.string());  // every check first
  const json doc = parse_document(text, path.string());
  ControllerParams network_params = used;
  network_params.forward_model.esn = networks[0].params();
  const auto network = differences(flat(network_params), flat(used), kNetworkPrefix, true);
  if (!network.empty()) {
    fail(path.string(),
         fmt::format("its networks differ from this run's config ({}): the run would use the "
                     "file's networks while its config.yaml names others; set these keys to the "
                     "trained values or retrain",
                     joined(network)));
  }
  const auto trained = recorded_controller(doc, path.string());
  if (!trained) return {};
  return differences(flat(*trained), flat(used), kNetworkPrefix, false);
}

std::string weights_meta(const std::filesystem::path& path) {
  const json doc = parse_document(read_text_file(path), path.string());
  return doc.value("meta", json::object()).dump();
}

}  // namespace neurohex::control
