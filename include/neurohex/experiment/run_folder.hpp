#pragma once
/// @file run_folder.hpp
/// The folder a run writes to (`neurohex run --out DIR`).
///
/// - The default folder names everything that makes the run different:
///   `runs/<scenario>-<gait>-<ablation>[-learn]-seed<S>[-<hash>]`, where the hash (8 hex digits
///   of the resolved config) is added when anything else differs from the defaults (a terrain
///   size, a config file's key, `--steps`). So an ablation never lands in the full system's
///   folder.
/// - A folder that holds another run (its config.yaml differs from this run's) is refused with
///   a message naming `--overwrite`, which empties the folder first: a run never leaves files of
///   another run beside its own. Repeating the same run in its folder is allowed.
/// - Folders created for a run that then stops on an input error are removed again (when
///   empty), so a bad input leaves nothing behind.
#include <filesystem>
#include <string>

#include "neurohex/experiment/run_config.hpp"

namespace neurohex::experiment {

/// `runs/<scenario>-<gait>-<ablation>[-learn]-seed<S>[-<hash>]` (relative to the current folder).
std::filesystem::path default_run_folder(const RunConfig& config);

/// A run's output folder, created on construction. Unless keep() is called, the destructor
/// removes the folders it created, if they are still empty.
class RunFolder {
 public:
  /// `option` names the folder in messages (e.g. "--out"). InputError when the folder cannot be
  /// created or holds another run and `overwrite` is false.
  RunFolder(std::filesystem::path dir, const RunConfig& config, bool overwrite,
            std::string option = "--out");
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  ~RunFolder();

  const std::filesystem::path& path() const { return dir_; }
  /// The run wrote its outputs: keep the folder.
  void keep() { keep_ = true; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path first_created_;  ///< the outermost folder this object created, or empty
  bool keep_ = false;
};

}  // namespace neurohex::experiment
