// The report's tools without a simulation: the parallel loop, the weight log's text form, the
// median, the plot call (an argv, no shell) and the Markdown tables.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "../support/cli_test.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/parallel.hpp"
#include "neurohex/experiment/weight_log.hpp"
#include "neurohex/report/figures.hpp"
#include "neurohex/report/format.hpp"
#include "neurohex/report/markdown.hpp"

namespace {

namespace fs = std::filesystem;
using namespace neurohex;

TEST(ParallelFor, VisitsEveryIndexOnceAndRethrows) {
  std::vector<std::atomic<int>> seen(37);
  experiment::parallel_for(seen.size(), 2, [&](std::size_t i) { ++seen[i]; });
  for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
  EXPECT_THROW(experiment::parallel_for(5, 2,
                                        [](std::size_t i) {
                                          if (i == 3) throw InputError("x");
                                        }),
               InputError);
}

TEST(ParallelFor, StopsHandingOutIndicesOnceStopIsSet) {
  std::atomic<bool> stop{false};
  std::atomic<int> ran{0};
  experiment::parallel_for(
      100, 1,
      [&](std::size_t i) {
        ++ran;
        if (i == 4) stop = true;
      },
      &stop);
  EXPECT_EQ(ran.load(), 5);
}

TEST(WeightLog, CsvRoundTripsAndBadCellsNameTheLine) {
  experiment::WeightLog log;
  log.size = 2;
  log.samples = {{10, cpg::Gait::Wave, 0, {0.5, -1.25}}, {20, cpg::Gait::Caterpillar, 2, {3, 4}}};
  const std::string csv = experiment::weight_log_csv(log);
  EXPECT_EQ(csv, "step,gait,output,w0,w1\n10,wave,0,0.5,-1.25\n20,caterpillar,2,3,4\n");
  const auto back = experiment::parse_weight_log(csv, "w.csv");
  ASSERT_EQ(back.samples.size(), 2u);
  EXPECT_EQ(back.size, 2);
  EXPECT_EQ(back.samples[1].gait, cpg::Gait::Caterpillar);
  EXPECT_EQ(back.samples[1].w, (std::vector<double>{3, 4}));
  EXPECT_EQ(experiment::weight_log_csv(back), csv);
  try {
    (void)experiment::parse_weight_log("step,gait,output,w0\n10,wave,0,x\n", "w.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("w.csv: line 2: 'x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)experiment::parse_weight_log("step,gait,output,w0\n10,run,0,1\n", "w.csv"),
               InputError);
}

TEST(ReportFormat, MedianIgnoresNaN) {
  EXPECT_DOUBLE_EQ(report::median({3.0, 1.0, NAN, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(report::median({4.0, 1.0}), 2.5);
  EXPECT_TRUE(std::isnan(report::median({})));
}

// Paths with a space and a quote reach the script unchanged (std::system with hand-made quoting
// broke on the quote).
TEST(RunPlot, PassesPathsAsArgvAndKeepsTheLogOfAFailure) {
  const fs::path dir = test::scratch_dir("test_report_tools", true) / "it's a dir";
  fs::create_directories(dir);
  std::ofstream(dir / "copy.py") << "import shutil, sys\nshutil.copy(sys.argv[1], sys.argv[2])\n";
  std::ofstream(dir / "fail.py") << "import sys\nprint('no plot here')\nsys.exit(3)\n";
  std::ofstream(dir / "data.csv") << "a\n1\n";
  const report::PlotTool tool{"/usr/bin/python3", dir};
  EXPECT_TRUE(report::run_plot(tool, "copy", dir / "data.csv", dir / "out.png"));
  EXPECT_EQ(test::slurp(dir / "out.png"), "a\n1\n");
  EXPECT_FALSE(fs::exists(dir / "out.png.log"));
  EXPECT_FALSE(report::run_plot(tool, "fail", dir / "data.csv", dir / "bad.png"));
  EXPECT_NE(test::slurp(dir / "bad.png.log").find("no plot here"), std::string::npos);
  const report::PlotTool missing{"/nonexistent/python3", dir};
  EXPECT_FALSE(report::run_plot(missing, "copy", dir / "data.csv", dir / "none.png"));
  EXPECT_NE(test::slurp(dir / "none.png.log").find("cannot start"), std::string::npos);
}

TEST(ReportMarkdown, TablesCountSuccessesPerCell) {
  report::Results r;
  report::RunRow row;
  row.scenario = sim::TerrainKind::Gap;
  row.ablation = report::AblationKind::Template;
  row.success = true;
  row.time_s = 12.0;
  row.distance_m = 1.5;
  r.table = {row};
  row.success = false;
  row.time_s.reset();
  row.distance_m = 0.5;
  r.table.push_back(row);
  const std::string t = report::ablation_table(r);
  EXPECT_NE(t.find("| gap | template | 1/2 | 12.0 | 1.00 |"), std::string::npos) << t;
  EXPECT_NE(t.find("| uneven | full | 0/0 | – | – |"), std::string::npos) << t;
  EXPECT_EQ(report::limits_table(r), "*Limits not searched in this mode.*\n");
}

}  // namespace

namespace {

TEST(ReportMarkdown, SettingsSectionNamesEachFiguresSettingAndTheThresholds) {
  const auto s = report::ReproduceSettings::for_mode(report::ReproduceMode::Quick);
  report::ClaimThresholds t;
  std::string text = report::settings_section(s, t);
  for (const char* part :
       {"| Fig. 3a", "N 30, leak 0.9", "σ 0.05, η 0.002", "first 50 % of the training part",
        "| Fig. 3b", "leak 0.3 (the robot's forward models)", "| Fig. 4",
        "RLS forgetting λ 1, ρ(0) = I/β with β 1e-08", "spread by ≤ 0.05", "NRMSE(N = 100) + 0.02",
        "by ≤ 10 % of its total", "worst NRMSE ≤ 0.25"})
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
  t.flat_spread = 0.07;  // the text follows the thresholds
  text = report::settings_section(s, t);
  EXPECT_NE(text.find("spread by ≤ 0.07"), std::string::npos);
}

}  // namespace
