/// One live writer per folder: a second lock on the same folder is refused at once and names
/// the holder; the lock is gone when its holder is.
#include "neurohex/core/folder_lock.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>

#include "neurohex/core/error.hpp"

namespace neurohex {
namespace {

namespace fs = std::filesystem;

TEST(FolderLock, SecondHolderIsRefusedWithTheFirstOnesPid) {
  const auto dir = fs::temp_directory_path() / "neurohex_folder_lock";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::optional<FolderLock> first;
  first.emplace(dir, "--out d");
  try {
    FolderLock second(dir, "--out d");
    FAIL() << "a second lock was granted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--out d: the folder is in use by another neurohex (pid " +
                        std::to_string(::getpid()) + " on host "),
              std::string::npos)
        << what;
  }
  first.reset();
  EXPECT_NO_THROW(FolderLock again(dir, "--out d"));
  EXPECT_TRUE(fs::exists(dir / kFolderLockName));
}

TEST(FolderLock, MissingFolderIsAnInputError) {
  EXPECT_THROW(FolderLock(fs::path("/nonexistent/dir"), "--out x"), InputError);
}

}  // namespace
}  // namespace neurohex
