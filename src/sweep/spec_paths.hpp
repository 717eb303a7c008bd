#pragma once
/// Paths in a sweep spec follow one rule: a relative path is relative to the file that names
/// it. `config:`, the path values of `args:` (--weights, --course FILE, --video, --snapshot
/// STEP:FILE) and the path keys set by `parameters:` are relative to the spec file; the path
/// keys of the base config (weights, world.terrain.course) to the base config. Every run gets
/// them resolved (absolute), so a sweep gives the same runs from whatever folder it starts.
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace neurohex::sweep {

/// `value` made absolute against `base` when it is relative; "" stays "".
std::string resolve_path(const std::filesystem::path& base, const std::string& value);

/// `args` with the value of every path-taking `neurohex run` option resolved against `base`
/// (both `--weights W` and `--weights=W`; every file of `--snapshot S:F …`).
std::vector<std::string> resolve_arg_paths(const std::filesystem::path& base,
                                           const std::vector<std::string>& args);

/// True for the dotted run-config keys that hold a path (weights, world.terrain.course).
bool is_path_key(const std::string& dotted_key);

/// Resolves the path keys of a run-config mapping against `base` in place.
void resolve_config_paths(const std::filesystem::path& base, YAML::Node root);

/// A path value of `key` resolved against `base`; other keys' values unchanged.
std::string resolve_value(const std::filesystem::path& base, const std::string& key,
                          const std::string& value);

}  // namespace neurohex::sweep
