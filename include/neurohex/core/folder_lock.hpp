#pragma once
/// @file folder_lock.hpp
/// One live writer per output folder: `run --out D` and `sweep --out S` hold an exclusive
/// flock(2) on `D/.neurohex.lock` while they write, and a second process that wants the same
/// folder is refused at once (InputError, exit 2) with the holder's pid, host and start time,
/// which the holder writes into the lock file. The lock goes with the process (also when it is
/// killed), so a stale lock file never blocks anyone; the file itself is left in place
/// (removing it would let a third process lock a different file of the same name).
#include <filesystem>
#include <string_view>

namespace neurohex {

class FolderLock {
 public:
  /// Locks `dir` (which must exist); `what` names it in the message ("--out runs/x").
  FolderLock(const std::filesystem::path& dir, std::string_view what);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// The lock file's name inside a locked folder.
inline constexpr std::string_view kFolderLockName = ".neurohex.lock";

}  // namespace neurohex
