// The folders `neurohex reproduce` reads: plot scripts and real recordings.
#include <cstdlib>
#include <filesystem>

#include "neurohex/report/reproduce.hpp"

// Set by src/report/CMakeLists.txt.
#ifndef NEUROHEX_REPORT_SOURCE_PLOTS_DIR
#define NEUROHEX_REPORT_SOURCE_PLOTS_DIR "scripts/plots"
#endif
#ifndef NEUROHEX_REPORT_INSTALLED_PLOTS_DIR
#define NEUROHEX_REPORT_INSTALLED_PLOTS_DIR "/usr/local/share/neurohex/plots"
#endif
#ifndef NEUROHEX_REPORT_DATA_DIR
#define NEUROHEX_REPORT_DATA_DIR "data"
#endif

namespace neurohex::report {

namespace fs = std::filesystem;

namespace {
fs::path given_or_env(const fs::path& given, const char* env) {
  if (!given.empty()) return given;
  if (const char* e = std::getenv(env); e && *e) return e;
  return {};
}
}  // namespace

fs::path resolve_plots_dir(const ReproduceOptions& o) {
  if (auto p = given_or_env(o.plots_dir, "NEUROHEX_PLOTS_DIR"); !p.empty()) return p;
  const fs::path source = NEUROHEX_REPORT_SOURCE_PLOTS_DIR;
  std::error_code ec;
  if (fs::is_directory(source, ec)) return source;
  return NEUROHEX_REPORT_INSTALLED_PLOTS_DIR;
}

fs::path resolve_data_dir(const ReproduceOptions& o) {
  if (auto p = given_or_env(o.data_dir, "NEUROHEX_DATA_DIR"); !p.empty()) return p;
  return NEUROHEX_REPORT_DATA_DIR;
}

}  // namespace neurohex::report
