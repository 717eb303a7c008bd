#include "neurohex/core/config.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "neurohex/core/series_io.hpp"
#include "neurohex/core/yaml_keys.hpp"

namespace neurohex {
namespace config_detail {

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void fail(std::string_view where, std::string_view key, std::string_view what) {
  throw InputError(fmt::format("{}: key '{}' {}", where, key, what));
}

void Reader::finish() const {
  for (const auto& item : node_) {
    const auto key = mapping_key(item.first, where_);
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) {
      for (const auto& old : retired_) {
        if (old.key == key) {
          throw InputError(
              fmt::format("{}: '{}' is a key of an earlier version; it was replaced by {}", where_,
                          key, old.replacement));
        }
      }
      throw InputError(
          fmt::format("{}: unknown key '{}'; valid keys: {}", where_, key, join_names(known_)));
    }
  }
}

}  // namespace config_detail

std::string mapping_key(const YAML::Node& key, std::string_view where) {
  if (!key.IsScalar() && !key.IsNull()) {
    throw InputError(fmt::format("{}:{}:{}: a key must be plain text, not a list or mapping", where,
                                 key.Mark().line + 1, key.Mark().column + 1));
  }
  return key.as<std::string>();
}

YAML::Node parse_yaml(std::string_view text, std::string_view source) {
  try {
    YAML::Node root = YAML::Load(std::string(text));
    require_unique_keys(text, source);
    return root;
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: {}", source, e.mark.line + 1,
                                 e.mark.column + 1, printable(e.msg)));
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  return parse_yaml(read_text_file(path), path);
}

}  // namespace neurohex
