// `neurohex reproduce`: the report's structure on the hidden --smoke settings (figures with
// their CSVs, the claims table), its helpers, and bad input (exit 2).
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
#include "neurohex/experiment/reproduce.hpp"
#include "neurohex/experiment/reproduce_util.hpp"

namespace {

namespace fs = std::filesystem;
namespace repro = neurohex::experiment::repro;

using neurohex::test::slurp;

fs::path scratch() {
  return neurohex::test::scratch_dir("test_reproduce", /*fresh=*/true);
}

int cli(const std::string& args, const fs::path& dir) {
  return neurohex::test::run_neurohex(args, dir).code;
}

TEST(ReproduceUtil, CsvColumnsPicksNamedColumnsAndNamesMissingOnes) {
  const std::string csv = "a,b,c\n1,2,3\n4,5,6\n";
  const auto m = repro::csv_columns(csv, {"c", "a"});
  ASSERT_EQ(m.at("c").size(), 2u);
  EXPECT_DOUBLE_EQ(m.at("c")[1], 6.0);
  EXPECT_DOUBLE_EQ(m.at("a")[0], 1.0);
  EXPECT_THROW(repro::csv_columns(csv, {"zz"}), neurohex::NumericalError);
}

TEST(ReproduceUtil, ParallelForVisitsEveryIndexOnceAndRethrows) {
  std::vector<std::atomic<int>> seen(37);
  repro::parallel_for(seen.size(), 2, [&](std::size_t i) { ++seen[i]; });
  for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
  EXPECT_THROW(repro::parallel_for(5, 2,
                                   [](std::size_t i) {
                                     if (i == 3) throw neurohex::InputError("x");
                                   }),
               neurohex::InputError);
}

TEST(ReproduceUtil, MedianIgnoresNaN) {
  EXPECT_DOUBLE_EQ(repro::median({3.0, 1.0, NAN, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(repro::median({4.0, 1.0}), 2.5);
  EXPECT_TRUE(std::isnan(repro::median({})));
}

TEST(CliReproduce, SmokeReportHasFiguresWithCsvsAndTheClaimsTable) {
  const fs::path dir = scratch();
  const fs::path out = dir / "report";
  ASSERT_EQ(cli("reproduce --smoke --out " + out.string(), dir), 0) << slurp(dir / "stderr.txt");
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("| claim | paper | measured | holds |"), std::string::npos);
  const std::regex image(R"(!\[[^\]]*\]\(([^)]+\.png)\))");
  std::set<std::string> pngs;
  for (auto it = std::sregex_iterator(report.begin(), report.end(), image);
       it != std::sregex_iterator(); ++it)
    pngs.insert((*it)[1].str());
  EXPECT_GE(pngs.size(), 6u) << report;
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
