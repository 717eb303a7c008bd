#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "neurohex/core/error.hpp"
#include "neurohex/render/snapshot.hpp"
#include "temp_dir.hpp"

namespace neurohex::render {
namespace {

TEST(SnapshotRequest, ParsesStepAndFile) {
  testing::TempDir dir("snapshot");
  const auto file = dir.path() / "a.png";
  const SnapshotRequest request = parse_snapshot_request("120:" + file.string());
  EXPECT_EQ(request.step, 120);
  EXPECT_EQ(request.file, file);
  EXPECT_EQ(parse_snapshot_request("0:" + file.string()).step, 0);
}

TEST(SnapshotRequest, RejectsMalformedText) {
  testing::TempDir dir("snapshot_bad");
  const std::string file = (dir.path() / "a.png").string();
  const std::vector<std::string> bad{"120",
                                     ":" + file,
                                     "-1:" + file,
                                     "1x:" + file,
                                     "12:",
                                     "12:" + (dir.path() / "a.jpg").string(),
                                     "5:/nonexistent_folder_neurohex/a.png"};
  for (const std::string& text : bad) {
    EXPECT_THROW(std::ignore = parse_snapshot_request(text), InputError) << text;
  }
  try {
    std::ignore = parse_snapshot_request("x:a.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--snapshot"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace neurohex::render
