#include "neurohex/core/atomic_file.hpp"

#include <gtest/gtest.h>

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

TEST(AtomicFile, UnwritableFolderIsAnInputError) {
  EXPECT_THROW(write_file_atomically("/nonexistent/dir/out.txt", "x"), InputError);
  EXPECT_THROW(require_writable("/nonexistent/dir/out.txt"), InputError);
}

}  // namespace
}  // namespace neurohex
