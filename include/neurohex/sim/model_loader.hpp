#pragma once
/// @file model_loader.hpp
/// Loading an MJCF string into MuJoCo 2.2.2 through an in-memory virtual file system, with
/// owning handles for mjModel and mjData.
#include <mujoco/mujoco.h>

#include <memory>
#include <string_view>

namespace neurohex::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles an MJCF document held in memory (the mjVFS is heap-allocated: it is ~2 MB).
/// Throws InputError with MuJoCo's message when the model does not compile.
ModelPtr load_model_from_string(std::string_view mjcf);

/// Installs the project's MuJoCo handlers (idempotent, process-wide; World, the CLI and the
/// Python module all call it). Warnings go into a per-thread buffer instead of stdout and
/// MUJOCO_LOG.TXT (World reports them through its own error state). A fatal MuJoCo error
/// (`mju_error`: an allocation that fails, a broken contact frame) throws NumericalError
/// "MuJoCo: …" instead of printing to stdout, writing MUJOCO_LOG.TXT, waiting for Enter and
/// exiting; while a model is being built it becomes an InputError. Never returns to MuJoCo.
void install_mujoco_handlers();
/// The last MuJoCo warning text seen on this thread ("" if none), and clears it.
std::string take_last_warning();

}  // namespace neurohex::sim
