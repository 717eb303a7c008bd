// Runs `neurohex gait` as a user would: exit codes, messages, JSON and CSV.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

struct CliRun {
  int code = -1;
  std::string out;  // stdout and stderr
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(NEUROHEX_CLI) + " gait " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe) != nullptr) r.out += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(CliGait, JsonHasTheMetricsOfTheIssue) {
  const CliRun r = run("--gait caterpillar --steps 2000 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["period_steps"].get<double>(), 47.4, 1.0);
  EXPECT_NEAR(j["frequency_hz"].get<double>(), 27.0 / j["period_steps"].get<double>(), 1e-9);
  for (const char* leg : {"R1", "R2", "R3", "L1", "L2", "L3"}) {
    const double duty = j["duty_factor"][leg].get<double>();
    const double phase = j["phase"][leg].get<double>();
    EXPECT_GT(duty, 0.5) << leg;
    EXPECT_LT(duty, 1.0) << leg;
    EXPECT_GE(phase, 0.0) << leg;
    EXPECT_LT(phase, 1.0) << leg;
  }
  EXPECT_EQ(j["phase"]["R1"].get<double>(), 0.0);
  EXPECT_GE(j["max_swing_legs"].get<int>(), 1);
  EXPECT_EQ(j["footfall_order"].size(), 6u);
  EXPECT_EQ(j["footfall_order"][0], "R1");
}

TEST(CliGait, MiGivenDirectlyAndCsvOneRowPerStep) {
  const auto path = std::filesystem::temp_directory_path() / "neurohex_cli_gait_test.csv";
  const CliRun r = run("--mi 0.07 --steps 50 --csv " + path.string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("step,o1,o2,R1.TC,R1.CTr,R1.FTi,", 0), 0u) << header;
  EXPECT_NE(header.find(",L3.FTi,BJ,R1.stance,"), std::string::npos) << header;
  EXPECT_NE(header.find("L3.stance"), std::string::npos);
  int rows = 0;
  std::string line;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 50);
  std::filesystem::remove(path);
}

TEST(CliGait, BadInputExitsWithTwoAndSaysWhy) {
  const CliRun unknown = run("--gait gallop");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("wave, tetrapod, caterpillar, tripod"), std::string::npos)
      << unknown.out;
  const CliRun high = run("--mi 0.6");
  EXPECT_EQ(high.code, 2);
  EXPECT_NE(high.out.find("--mi"), std::string::npos) << high.out;
  EXPECT_NE(high.out.find("[0, 0.5]"), std::string::npos) << high.out;
  EXPECT_EQ(run("--mi -0.1").code, 2);
  const CliRun steps = run("--gait wave --steps 0");
  EXPECT_EQ(steps.code, 2);
  EXPECT_NE(steps.out.find("--steps"), std::string::npos) << steps.out;
  EXPECT_EQ(run("--gait wave --steps -5").code, 2);
  const CliRun csv = run("--gait wave --csv /nonexistent_dir_xyz/out.csv");
  EXPECT_EQ(csv.code, 2);
  EXPECT_NE(csv.out.find("nonexistent_dir_xyz"), std::string::npos) << csv.out;
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("--gait wave --mi 0.1").code, 2);
}

}  // namespace
