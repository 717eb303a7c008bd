#include "neurohex/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"

namespace neurohex {
namespace {

TEST(AtomicFile, ReplacesContentAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "neurohex_atomic_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "out.txt";
  write_file_atomically(path, "first");
  write_file_atomically(path, "second");
  EXPECT_EQ(read_text_file(path), "second");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, RemovesTemporariesOfDeadWritersOnly) {
  const auto dir = std::filesystem::temp_directory_path() / "neurohex_atomic_stale_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Left by a writer killed mid-write (no process has a pid above Linux's pid_max limit).
  constexpr long kDeadPid = (1L << 22) + 1;
  const auto dead = dir / (".out.txt.tmp." + std::to_string(kDeadPid));
  const auto alive = dir / (".out.txt.tmp." + std::to_string(::getppid()));
  const auto other = dir / (".other.txt.tmp." + std::to_string(kDeadPid));
  for (const auto& p : {dead, alive, other}) write_file_atomically(p, "partial");
  write_file_atomically(dir / "out.txt", "complete");
  EXPECT_FALSE(std::filesystem::exists(dead));
  EXPECT_TRUE(std::filesystem::exists(alive));  // a live writer's file is not touched
  EXPECT_TRUE(std::filesystem::exists(other));  // nor another file's
  EXPECT_EQ(read_text_file(dir / "out.txt"), "complete");
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, UnwritableFolderIsAnInputError) {
  EXPECT_THROW(write_file_atomically("/nonexistent/dir/out.txt", "x"), InputError);
  EXPECT_THROW(require_writable("/nonexistent/dir/out.txt"), InputError);
}

}  // namespace
}  // namespace neurohex
