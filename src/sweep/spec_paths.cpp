#include "spec_paths.hpp"

#include <algorithm>
#include <array>
#include <string_view>

namespace neurohex::sweep {

namespace fs = std::filesystem;

namespace {
constexpr std::string_view kCourseKey = "world.terrain.course";
/// `neurohex run` options whose value is one path.
constexpr std::array<std::string_view, 2> kPathOptions = {"--weights", "--video"};
constexpr std::string_view kCourseOption = "--course";
constexpr std::string_view kSnapshotOption = "--snapshot";  ///< STEP:FILE, several values

/// A course is a preset name unless it names a file (the rule of sim::load_course).
bool names_a_file(const std::string& course) {
  return course.find('.') != std::string::npos || course.find('/') != std::string::npos;
}

std::string resolve_snapshot(const fs::path& base, const std::string& value) {
  const auto colon = value.find(':');
  if (colon == std::string::npos) return value;  // malformed: the run reports it
  return value.substr(0, colon + 1) + resolve_path(base, value.substr(colon + 1));
}

std::string resolve_option_value(const fs::path& base, std::string_view option,
                                 const std::string& value) {
  if (std::find(kPathOptions.begin(), kPathOptions.end(), option) != kPathOptions.end())
    return resolve_path(base, value);
  if (option == kCourseOption) return names_a_file(value) ? resolve_path(base, value) : value;
  if (option == kSnapshotOption) return resolve_snapshot(base, value);
  return value;
}

bool takes_path(std::string_view option) {
  return std::find(kPathOptions.begin(), kPathOptions.end(), option) != kPathOptions.end() ||
         option == kCourseOption || option == kSnapshotOption;
}

bool is_option(const std::string& word) {
  return word.size() > 1 && word[0] == '-';
}
}  // namespace

std::string resolve_path(const fs::path& base, const std::string& value) {
  if (value.empty() || fs::path(value).is_absolute()) return value;
  return fs::absolute(base / value).lexically_normal().string();
}

std::vector<std::string> resolve_arg_paths(const fs::path& base,
                                           const std::vector<std::string>& args) {
  std::vector<std::string> out;
  std::string option;  // the path option whose value(s) follow, or ""
  for (const auto& word : args) {
    if (!is_option(word)) {
      out.push_back(option.empty() ? word : resolve_option_value(base, option, word));
      if (option != kSnapshotOption) option.clear();  // --snapshot takes every value that follows
      continue;
    }
    const auto eq = word.find('=');
    const std::string name = word.substr(0, eq);
    option.clear();
    if (!takes_path(name)) {
      out.push_back(word);
    } else if (eq != std::string::npos) {
      out.push_back(name + "=" + resolve_option_value(base, name, word.substr(eq + 1)));
    } else {
      out.push_back(word);
      option = name;
    }
  }
  return out;
}

bool is_path_key(const std::string& dotted_key) {
  return dotted_key == "weights" || dotted_key == kCourseKey;
}

std::string resolve_value(const fs::path& base, const std::string& key, const std::string& value) {
  if (key == "weights") return resolve_path(base, value);
  if (key == kCourseKey) return names_a_file(value) ? resolve_path(base, value) : value;
  return value;
}

void resolve_config_paths(const fs::path& base, YAML::Node root) {
  if (!root.IsMap()) return;
  if (root["weights"] && root["weights"].IsScalar())
    root["weights"] = resolve_value(base, "weights", root["weights"].Scalar());
  const YAML::Node world = root["world"];
  if (!world || !world.IsMap()) return;
  YAML::Node terrain = world["terrain"];
  if (terrain && terrain.IsMap() && terrain["course"] && terrain["course"].IsScalar()) {
    terrain["course"] = resolve_value(base, std::string(kCourseKey), terrain["course"].Scalar());
  }
}

}  // namespace neurohex::sweep
