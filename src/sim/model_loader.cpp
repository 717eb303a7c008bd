#include "neurohex/sim/model_loader.hpp"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <mutex>
#include <string>

#include "neurohex/core/error.hpp"
#include "neurohex/core/escape.hpp"

namespace neurohex::sim {

namespace {
constexpr const char* kVirtualFile = "scene.xml";
constexpr std::size_t kErrorLength = 1000;

thread_local std::string g_last_warning;

void record_warning(const char* message) {
  g_last_warning = message ? message : "";
}

/// MuJoCo calls this on a fatal error and must not get control back: its default prints to
/// stdout, appends to ./MUJOCO_LOG.TXT, waits for Enter and exits the process.
[[noreturn]] void throw_mujoco_error(const char* message) {
  throw NumericalError(fmt::format("MuJoCo: {}", escaped(message ? message : "")));
}
}  // namespace

ModelPtr load_model_from_string(std::string_view mjcf) {
  install_mujoco_handlers();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kVirtualFile, static_cast<int>(mjcf.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw InputError("MuJoCo virtual file system: cannot allocate the scene file");
  }
  const int slot = mj_findFileVFS(vfs.get(), kVirtualFile);
  std::memcpy(vfs->filedata[slot], mjcf.data(), mjcf.size());
  std::array<char, kErrorLength> error{};
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(kVirtualFile, vfs.get(), error.data(), static_cast<int>(error.size()));
  } catch (const NumericalError& e) {
    mj_deleteVFS(vfs.get());
    throw InputError(fmt::format("MuJoCo cannot build this model: {}", e.what()));
  }
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw InputError(fmt::format("MuJoCo model: {}", error.data()));
  return ModelPtr(m);
}

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mju_user_warning == nullptr) mju_user_warning = record_warning;
    if (mju_user_error == nullptr) mju_user_error = throw_mujoco_error;
  });
}

std::string take_last_warning() {
  std::string w;
  w.swap(g_last_warning);
  return w;
}

}  // namespace neurohex::sim
