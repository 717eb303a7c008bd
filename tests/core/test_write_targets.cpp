/// What an atomic write does to what is already at its path: a regular file is replaced, a link
/// to a regular file is written through (the link stays), anything else is refused and left as
/// it was. Only FIFOs and links made in a scratch folder are used (never a real device node).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "../support/input_error.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"

namespace neurohex {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / "neurohex_write_targets" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string message_of(const fs::path& path) {
  return test::input_error_of([&] { write_file_atomically(path, "x"); }, "(written)");
}

TEST(WriteTargets, FifoIsRefusedAndStaysAFifo) {
  const auto dir = scratch("fifo");
  const auto fifo = dir / "out.txt";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_NE(message_of(fifo).find("exists and is a FIFO"), std::string::npos) << message_of(fifo);
  EXPECT_THROW(require_writable(fifo), InputError);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(WriteTargets, LinkToAFifoOrToNothingIsRefusedAndStaysALink) {
  const auto dir = scratch("links");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0644), 0);
  fs::create_symlink("pipe", dir / "to_pipe");
  fs::create_symlink("missing/file", dir / "dangling");
  EXPECT_NE(message_of(dir / "to_pipe").find("a symbolic link to a FIFO"), std::string::npos);
  EXPECT_NE(message_of(dir / "dangling").find("a symbolic link to nothing"), std::string::npos);
  EXPECT_TRUE(fs::is_symlink(dir / "to_pipe"));
  EXPECT_TRUE(fs::is_fifo(dir / "pipe"));
  EXPECT_TRUE(fs::is_symlink(dir / "dangling"));
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST(WriteTargets, FolderIsRefused) {
  const auto dir = scratch("folder");
  fs::create_directories(dir / "sub");
  EXPECT_NE(message_of(dir / "sub").find("is a folder"), std::string::npos);
  EXPECT_TRUE(fs::is_directory(dir / "sub"));
}

TEST(WriteTargets, LinkToARegularFileIsWrittenThroughAndStaysALink) {
  const auto dir = scratch("through");
  fs::create_directories(dir / "real");
  write_file_atomically(dir / "real" / "data.txt", "old");
  fs::create_symlink("real/data.txt", dir / "latest.txt");
  write_file_atomically(dir / "latest.txt", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "latest.txt"));
  EXPECT_EQ(read_text_file(dir / "real" / "data.txt"), "new");
  EXPECT_EQ(write_destination(dir / "latest.txt"), fs::canonical(dir / "real" / "data.txt"));
  int files = 0;  // the temporary went to the target's folder and was renamed away
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "real")) ++files;
  EXPECT_EQ(files, 1);
}

TEST(WriteTargets, AbsentAndRegularTargetsAreThemselves) {
  const auto dir = scratch("plain");
  EXPECT_EQ(write_destination(dir / "new.txt"), dir / "new.txt");
  write_file_atomically(dir / "f.txt", "a");
  EXPECT_EQ(write_destination(dir / "f.txt"), dir / "f.txt");
}

}  // namespace
}  // namespace neurohex
