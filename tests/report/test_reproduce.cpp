// `neurohex reproduce`: the report's structure on the hidden --smoke settings (figures with
// their CSVs, the claims table), the data folder it reads, and bad input (exit 2).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "../support/cli_test.hpp"
#include "neurohex/core/error.hpp"

namespace {

namespace fs = std::filesystem;

using neurohex::test::slurp;

fs::path scratch() {
  return neurohex::test::scratch_dir("test_reproduce", /*fresh=*/true);
}

int cli(const std::string& args, const fs::path& dir) {
  return neurohex::test::run_neurohex(args, dir).code;
}

// The real recordings are read from $NEUROHEX_DATA_DIR (here a folder of this test that links
// the real data set when the machine has it).
TEST(CliReproduce, SmokeReportHasFiguresWithCsvsAndTheClaimsTable) {
  const fs::path dir = scratch();
  const fs::path out = dir / "report";
  const fs::path data = dir / "data";
  const fs::path real = fs::path(NEUROHEX_DEFAULT_DATA_DIR) / "amos2-tetrapod-ctr-footcontact";
  fs::create_directories(data);
  const bool have_real = fs::exists(real / "InputData_4000.txt");
  if (have_real) fs::create_directory_symlink(real, data / "amos2-tetrapod-ctr-footcontact");
  const auto r = neurohex::test::run_neurohex("reproduce --smoke --out " + out.string(), dir,
                                              "NEUROHEX_DATA_DIR=" + data.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string report = slurp(out / "report.md");
  const std::string from_env = (data / "amos2-tetrapod-ctr-footcontact").string();
  if (have_real) {
    EXPECT_NE(r.err.find("Fig. 3 on the real data " + from_env), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(out / "fig3_real.csv"));
  } else {
    EXPECT_NE(report.find("Fig. 3 on the real data skipped: " + from_env), std::string::npos);
  }
  EXPECT_NE(report.find("| claim | paper | measured | holds |"), std::string::npos);
  const std::regex image(R"(!\[[^\]]*\]\(([^)]+\.png)\))");
  std::set<std::string> pngs;
  for (auto it = std::sregex_iterator(report.begin(), report.end(), image);
       it != std::sregex_iterator(); ++it)
    pngs.insert((*it)[1].str());
  EXPECT_GE(pngs.size(), 6u) << report;
  EXPECT_EQ(pngs.count("adapt_onset.png"), 1u) << "the adaptation figure is missing";
  EXPECT_NE(report.find("| a changed sensor (foot-gain:L1:0.5@1"), std::string::npos);
  EXPECT_NE(report.find("| with foot-gain:L1:0.3 from the start of the mixed course"),
            std::string::npos);
  for (const auto& p : pngs) {
    EXPECT_TRUE(fs::exists(out / p)) << p;
    EXPECT_GT(fs::file_size(out / p), 1000u) << p;
    fs::path csv = out / p;
    csv.replace_extension(".csv");
    EXPECT_TRUE(fs::exists(csv)) << csv;
  }
  // Every claim row has a verdict.
  const std::regex row(R"(\n\| [^|]+ \| [^|]+ \| [^|]+ \| (yes|no|n/a) \|)");
  EXPECT_GE(std::distance(std::sregex_iterator(report.begin(), report.end(), row),
                          std::sregex_iterator()),
            5);
  EXPECT_NE(report.find("## Settings of the figures' experiments"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "fig4_weights.csv"));  // from the report's own Fig. 4 training
  EXPECT_NE(report.find("## Ablations"), std::string::npos);
  EXPECT_NE(report.find("## Gait × scenario"), std::string::npos);
}

TEST(CliReproduce, BadInputExitsWithTwo) {
  const fs::path dir = scratch();
  EXPECT_EQ(cli("reproduce --smoke", dir), 2);  // --out missing
  EXPECT_EQ(cli("reproduce --smoke --out " + (dir / "r").string() + " --weights " +
                    (dir / "missing.json").string(),
                dir),
            2);
  EXPECT_NE(slurp(dir / "stderr.txt").find("neurohex train"), std::string::npos);
  EXPECT_EQ(cli("reproduce --smoke --threads 0 --out " + (dir / "r").string(), dir), 2);
}

}  // namespace
