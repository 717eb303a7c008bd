#include "neurohex/sweep/spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/core/yaml_keys.hpp"
#include "spec_conflicts.hpp"
#include "spec_paths.hpp"

namespace neurohex::sweep {

namespace {
const std::vector<std::string> kTopKeys = {"scenario", "gait",       "steps", "config",
                                           "args",     "parameters", "seeds"};
/// Relative tolerance when a range's end is reached by repeated steps.
constexpr double kRangeTolerance = 1e-9;

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw InputError(fmt::format("{}: key '{}' {}", source, key, what));
}

template <class T>
T scalar(const YAML::Node& node, const std::string& source, const std::string& key,
         const char* kind) {
  if (!node.IsScalar()) fail(source, key, fmt::format("must be {}", kind));
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    fail(source, key, fmt::format("must be {}, got '{}'", kind, printable(node.Scalar())));
  }
}

std::string format_number(double v) {
  return fmt::format("{:.12g}", v);
}

std::vector<std::string> range_values(const YAML::Node& n, const std::string& source,
                                      const std::string& key) {
  for (const auto& item : n) {
    const auto k = mapping_key(item.first, source + ": " + key);
    if (k != "from" && k != "to" && k != "step") {
      fail(source, key, fmt::format("has unknown range key '{}'; valid: from, to, step", k));
    }
  }
  if (!n["from"] || !n["to"] || !n["step"]) fail(source, key, "range needs from, to and step");
  const double from = scalar<double>(n["from"], source, key + ".from", "a number");
  const double to = scalar<double>(n["to"], source, key + ".to", "a number");
  const double step = scalar<double>(n["step"], source, key + ".step", "a number");
  if (!(step > 0.0) || !std::isfinite(from) || !std::isfinite(to) || to < from) {
    fail(source, key,
         fmt::format("range from {} to {} step {} is empty or invalid "
                     "(need from ≤ to and step > 0)",
                     from, to, step));
  }
  const double count = std::floor((to - from) / step * (1.0 + kRangeTolerance)) + 1.0;
  if (count > static_cast<double>(kMaxGridSize)) fail(source, key, "range has too many values");
  std::vector<std::string> values;
  for (long i = 0; i < static_cast<long>(count); ++i) {
    values.push_back(format_number(from + static_cast<double>(i) * step));
  }
  return values;
}

Parameter parse_parameter(const std::string& key, const YAML::Node& n, const std::string& source) {
  Parameter p{key, {}};
  const std::string where = "parameters." + key;
  if (key.empty() || key.front() == '.' || key.back() == '.' ||
      key.find("..") != std::string::npos) {
    fail(source, where, "is not a dotted config key like terrain.gap_width");
  }
  if (n.IsSequence()) {
    for (const auto& v : n) p.values.push_back(scalar<std::string>(v, source, where, "a value"));
  } else if (n.IsMap()) {
    p.values = range_values(n, source, where);
  } else {
    fail(source, where, "must be a list of values or a range {from, to, step}");
  }
  if (p.values.empty()) fail(source, where, "has no values");
  for (const auto& v : p.values) {  // point_config() reads each value back as YAML
    try {
      YAML::Load(v);
    } catch (const YAML::ParserException&) {
      fail(source, where, fmt::format("value '{}' is not a valid YAML value", v));
    }
  }
  return p;
}

std::vector<std::uint64_t> parse_seeds(const YAML::Node& n, const std::string& source) {
  std::vector<std::uint64_t> seeds;
  if (!n) return {1};
  if (n.IsSequence()) {
    for (const auto& s : n) {
      const auto v = scalar<long long>(s, source, "seeds", "a list of integers ≥ 0");
      if (v < 0) fail(source, "seeds", "must be integers ≥ 0");
      seeds.push_back(static_cast<std::uint64_t>(v));
    }
  } else if (n.IsMap() && n["from"] && n["count"] && n.size() == 2) {
    const auto from = scalar<long long>(n["from"], source, "seeds.from", "an integer ≥ 0");
    const auto count = scalar<long long>(n["count"], source, "seeds.count", "an integer ≥ 1");
    if (from < 0 || count < 1 || count > static_cast<long long>(kMaxGridSize) ||
        from > std::numeric_limits<long long>::max() - (count - 1)) {
      fail(source, "seeds", fmt::format("needs from ≥ 0 and 1 ≤ count ≤ {}", kMaxGridSize));
    }
    for (long long i = 0; i < count; ++i) seeds.push_back(static_cast<std::uint64_t>(from + i));
  } else {
    fail(source, "seeds", "must be a list of integers or {from: S, count: K}");
  }
  if (seeds.empty()) fail(source, "seeds", "has no seeds");
  return seeds;
}

void check_keys(const YAML::Node& root, const std::string& source) {
  for (const auto& item : root) {
    const auto key = mapping_key(item.first, source);
    if (std::find(kTopKeys.begin(), kTopKeys.end(), key) == kTopKeys.end()) {
      throw InputError(fmt::format("{}: unknown key '{}'; valid keys: {}", source, key,
                                   config_detail::join_names(kTopKeys)));
    }
  }
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

/// Appends one field as "<length>:<text>", so no two different field lists give the same key
/// (plain separators would: values may contain any character).
void append_field(std::string& key, std::string_view field) {
  key += std::to_string(field.size());
  key += ':';
  key += field;
}

std::string point_id(const SweepSpec& spec, const std::vector<std::string>& values,
                     std::uint64_t seed) {
  std::string key;
  append_field(key, spec.scenario);
  append_field(key, spec.gait);
  append_field(key, std::to_string(spec.steps));
  append_field(key, spec.config_as_written);
  append_field(key, std::to_string(spec.args_as_written.size()));
  for (const auto& a : spec.args_as_written) append_field(key, a);
  for (std::size_t i = 0; i < values.size(); ++i) {
    append_field(key, spec.parameters[i].key);
    append_field(key, values[i]);
  }
  append_field(key, std::to_string(seed));
  return fmt::format("p{:016x}", fnv1a(key));
}

void set_dotted(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
                const YAML::Node& value) {
  if (i + 1 == parts.size()) {
    node[parts[i]] = value;
    return;
  }
  if (!node[parts[i]] || !node[parts[i]].IsMap()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
  set_dotted(node[parts[i]], parts, i + 1, value);
}

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}
}  // namespace

SweepSpec parse_spec(const std::string& text, const std::string& source,
                     const std::filesystem::path& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
    require_unique_keys(text, source);
  } catch (const YAML::ParserException& e) {
    throw InputError(
        fmt::format("{}:{}: YAML syntax error: {}", source, e.mark.line + 1, printable(e.msg)));
  }
  if (!root.IsMap()) throw InputError(source + ": a sweep file must be a mapping");
  check_keys(root, source);
  SweepSpec spec;
  spec.base_dir = std::filesystem::absolute(base_dir.empty() ? "." : base_dir).lexically_normal();
  if (!root["scenario"]) fail(source, "scenario", "is required");
  spec.scenario = scalar<std::string>(root["scenario"], source, "scenario", "a scenario name");
  if (root["gait"]) spec.gait = scalar<std::string>(root["gait"], source, "gait", "a gait name");
  if (root["steps"]) {
    spec.steps = scalar<long long>(root["steps"], source, "steps", "an integer ≥ 1");
    if (spec.steps < 1) fail(source, "steps", "must be at least 1");
  }
  if (root["config"]) {
    spec.config_as_written = scalar<std::string>(root["config"], source, "config", "a path");
    spec.config = resolve_path(spec.base_dir, spec.config_as_written);
    if (!std::filesystem::exists(spec.config)) {
      fail(source, "config", fmt::format("names {}, which does not exist", spec.config.string()));
    }
  }
  if (root["args"]) {
    if (!root["args"].IsSequence()) fail(source, "args", "must be a list of arguments");
    for (const auto& a : root["args"])
      spec.args_as_written.push_back(scalar<std::string>(a, source, "args", "text"));
    spec.args = resolve_arg_paths(spec.base_dir, spec.args_as_written);
  }
  if (root["parameters"]) {
    if (!root["parameters"].IsMap()) fail(source, "parameters", "must be a mapping key: values");
    for (const auto& item : root["parameters"]) {
      spec.parameters.push_back(
          parse_parameter(mapping_key(item.first, source + ": parameters"), item.second, source));
    }
  }
  spec.seeds = parse_seeds(root["seeds"], source);
  double size = static_cast<double>(spec.seeds.size());
  for (const auto& p : spec.parameters) size *= static_cast<double>(p.values.size());
  if (size > static_cast<double>(kMaxGridSize)) {
    throw InputError(fmt::format("{}: the grid has {:g} points, more than the {} allowed", source,
                                 size, kMaxGridSize));
  }
  check_conflicts(spec, source);
  return spec;
}

SweepSpec load_spec(const std::filesystem::path& path) {
  return parse_spec(read_text_file(path), path.string(), path.parent_path());
}

std::vector<RunPoint> expand_grid(const SweepSpec& spec) {
  std::vector<RunPoint> points;
  std::vector<std::size_t> digit(spec.parameters.size(), 0);
  while (true) {
    std::vector<std::string> values;
    for (std::size_t i = 0; i < digit.size(); ++i)
      values.push_back(spec.parameters[i].values[digit[i]]);
    for (const auto seed : spec.seeds) {
      points.push_back({points.size(), point_id(spec, values, seed), values, seed});
    }
    std::size_t i = digit.size();
    while (i > 0 && ++digit[i - 1] == spec.parameters[i - 1].values.size()) digit[--i] = 0;
    if (i == 0) break;
  }
  return points;
}

std::vector<RunPoint> select_shard(const std::vector<RunPoint>& points, int shard, int shards) {
  std::vector<RunPoint> out;
  for (const auto& p : points) {
    if (p.index % static_cast<std::size_t>(shards) == static_cast<std::size_t>(shard))
      out.push_back(p);
  }
  return out;
}

std::pair<int, int> parse_shard(const std::string& text) {
  int k = -1;
  int n = 0;
  char slash = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 ||
      k < 0 || k >= n) {
    throw InputError(fmt::format(
        "--shard {}: expected K/N with 0 ≤ K < N (K zero-based, e.g. 0/4 … 3/4)", text));
  }
  return {k, n};
}

YAML::Node point_config(const SweepSpec& spec, const RunPoint& point) {
  YAML::Node root =
      spec.config.empty() ? YAML::Node(YAML::NodeType::Map) : load_yaml_file(spec.config.string());
  if (!root.IsMap()) throw InputError(spec.config.string() + ": must be a mapping");
  if (!spec.config.empty()) resolve_config_paths(spec.config.parent_path(), root);
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const auto& key = spec.parameters[i].key;
    const YAML::Node value = YAML::Load(point.values[i]);
    set_dotted(root, split_dots(key), 0,
               is_path_key(key) && value.IsScalar()
                   ? YAML::Node(resolve_value(spec.base_dir, key, value.Scalar()))
                   : value);
  }
  return root;
}

}  // namespace neurohex::sweep
