#include "neurohex/core/series_io.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "neurohex/core/error.hpp"

namespace neurohex {
namespace {

TEST(SeriesIo, AcceptsCrlfAndMissingFinalNewline) {
  const auto v = parse_series("1.5\r\n-2\r\n3e-1", "x.txt");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v[0], 1.5);
  EXPECT_DOUBLE_EQ(v[1], -2.0);
  EXPECT_DOUBLE_EQ(v[2], 0.3);
}

TEST(SeriesIo, AcceptsTrailingEmptyLines) {
  EXPECT_EQ(parse_series("1\n2\n\n\n", "x.txt").size(), 2u);
}

void expect_error_containing(std::string_view text, const std::string& needle) {
  try {
    parse_series(text, "bad.txt");
    FAIL() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(SeriesIo, RejectsBadInputWithLineNumbers) {
  expect_error_containing("", "holds no values");
  expect_error_containing("1\nabc\n", "bad.txt:2: not a number");
  expect_error_containing("1\n2\nnan\n", "bad.txt:3");
  expect_error_containing("inf\n", "not finite");
  expect_error_containing("1\n\n2\n", "bad.txt:2: empty line");
  expect_error_containing("1.0x\n", "not a number");
}

TEST(SeriesIo, MissingFileIsAnInputError) {
  EXPECT_THROW(read_series("/nonexistent/file.txt"), InputError);
}

TEST(SeriesIo, DevicesAndFifosAreRefusedNotRead) {
  // /dev/zero would never end and a FIFO would block: both must be refused at once.
  try {
    read_text_file("/dev/zero");
    FAIL() << "/dev/zero was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  const auto fifo =
      std::filesystem::temp_directory_path() / ("neurohex_fifo_" + std::to_string(::getpid()));
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(read_text_file(fifo), InputError);
  std::filesystem::remove(fifo);
}

TEST(SeriesIo, WriteThenReadIsExact) {
  const auto path = std::filesystem::temp_directory_path() / "neurohex_series_test.txt";
  const std::vector<double> v = {0.1, -1.0 / 3.0, 1e-300, 12345.678};
  write_series(path, v);
  EXPECT_EQ(read_series(path), v);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace neurohex
