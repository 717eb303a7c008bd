#include "neurohex/control/weights_file.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "neurohex/control/controller.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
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
    fail(source, fmt::format("not valid JSON (truncated or corrupt?): {}", untagged(e.what())));
  }
  if (!doc.is_object()) fail(source, "must be a JSON object");
  return doc;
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
    fail(source, fmt::format("gaits {} do not match the trained gaits {} of this build",
                             doc.contains("gaits") ? doc["gaits"].dump() : "(missing)",
                             gait_names().dump()));
  }
  if (!doc.contains("legs") || !doc["legs"].is_object()) fail(source, "missing object 'legs'");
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
    return load_all(doc["legs"], source, std::make_index_sequence<kLegCount>{});
  } catch (const json::exception& e) {  // e.g. a "format" that is not text
    fail(source, fmt::format("malformed weights file: {}", untagged(e.what())));
  }
}

LegNetworks load_weights(const std::filesystem::path& path) {
  return weights_from_json(read_text_file(path), path.string());
}

std::array<LegForwardModel, kLegCount> forward_models(const ForwardModelParams& params,
                                                      LegNetworks networks) {
  return wrap_all(params, networks, std::make_index_sequence<kLegCount>{});
}

std::string weights_meta(const std::filesystem::path& path) {
  const json doc = parse_document(read_text_file(path), path.string());
  return doc.value("meta", json::object()).dump();
}

}  // namespace neurohex::control
