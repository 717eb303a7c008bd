#include "neurohex/experiment/run_folder.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>

#include "neurohex/control/ablation.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/folder_lock.hpp"

namespace neurohex::experiment {
namespace {

namespace fs = std::filesystem;

// FNV-1a, 64 bit: a stable, platform-independent short name for a config text.
constexpr std::uint64_t kFnvOffset = 14695981039346656037ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;
constexpr int kHashHexDigits = 8;

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = kFnvOffset;
  for (const char ch : text) {
    h ^= static_cast<unsigned char>(ch);
    h *= kFnvPrime;
  }
  return h;
}

/// The config the folder name alone describes: defaults plus scenario, gait, ablation,
/// learning, seed and weights.
RunConfig named_part(const RunConfig& c) {
  RunConfig r;
  r.scenario = c.scenario;
  r.gait = c.gait;
  r.seed = c.seed;
  r.learn_online = c.learn_online;
  r.weights = c.weights;
  r.agent.ablation = c.agent.ablation;
  r.agent.forward_model.predictor = c.agent.forward_model.predictor;
  return r;
}

std::optional<std::string> read_text(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;  // never block on a device or FIFO
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The outermost folder of `dir` that does not exist yet (empty when `dir` exists).
fs::path first_missing(const fs::path& dir) {
  fs::path missing;
  for (fs::path p = dir; !p.empty() && !fs::exists(p); p = p.parent_path()) {
    missing = p;
    if (p == p.parent_path()) break;
  }
  return missing;
}

void empty_folder(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    fs::remove_all(entry.path(), ec);
    if (ec) break;
  }
  if (ec)
    throw InputError(fmt::format("{} {}: cannot empty the folder for --overwrite: {}", option,
                                 dir.string(), ec.message()));
}

}  // namespace

fs::path default_run_folder(const RunConfig& c) {
  std::string name =
      fmt::format("{}-{}-{}", sim::terrain_name(c.scenario), cpg::gait_name(c.resolved_gait()),
                  control::ablation_label(c.agent));
  if (c.learn_online) name += "-learn";
  name += fmt::format("-seed{}", c.seed);
  const std::string text = resolved_config_yaml(c);
  if (text != resolved_config_yaml(named_part(c)))
    name += fmt::format("-{:0{}x}", fnv1a(text) >> (64 - 4 * kHashHexDigits), kHashHexDigits);
  return fs::path("runs") / name;
}

RunFolder::RunFolder(fs::path dir, const RunConfig& config, bool overwrite, std::string option)
    : dir_(std::move(dir)) {
  const auto old = read_text(dir_ / "config.yaml");
  if (old && *old != resolved_config_yaml(config)) {
    if (!overwrite) {
      throw InputError(fmt::format(
          "{} {}: the folder holds another run (its config.yaml differs from this run's); "
          "choose another folder, or add --overwrite to empty it first",
          option, dir_.string()));
    }
    empty_folder(dir_, option);
  }
  first_created_ = first_missing(dir_);
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec)
    throw InputError(
        fmt::format("{} {}: cannot create the folder: {}", option, dir_.string(), ec.message()));
  require_writable(dir_ / "summary.json");
}

RunFolder::~RunFolder() {
  if (keep_ || first_created_.empty()) return;
  std::error_code ec;
  // A folder this run created holds at most the lock file of the run that failed in it.
  fs::remove(dir_ / kFolderLockName, ec);
  for (fs::path p = dir_; !p.empty(); p = p.parent_path()) {
    if (!fs::is_empty(p, ec) || ec) return;
    fs::remove(p, ec);
    if (ec || p == first_created_) return;
  }
}

}  // namespace neurohex::experiment
