// `neurohex fm` through the real executable: success paths and every bad input of.
// (exit code 2 and one message naming the file, line or key and the allowed range).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code;
  std::string out;  // stdout and stderr together
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(NEUROHEX_CLI) + " " + args + " 2>&1";
  CliRun r{-1, ""};
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) r.out += buf;
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class FmCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("neurohex_fm_cli_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::string in, tg;
    for (int t = 0; t < 600; ++t) {
      const double u = (t % 60) < 10 ? -1.0 + 0.2 * (t % 60) : -1.0;
      in += std::to_string(u) + "\r\n";
      tg += std::to_string(std::sin(0.1 * t)) + "\n";
    }
    write("in.txt", in);
    write("tg.txt", tg.substr(0, tg.size() - 1));  // no final newline
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return path(name);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string eval_args(const std::string& extra = "") const {
    return "fm eval --input " + path("in.txt") + " --target " + path("tg.txt") + " " + extra;
  }

  void expect_bad(const std::string& args, std::initializer_list<std::string> needles) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    for (const auto& n : needles) EXPECT_NE(r.out.find(n), std::string::npos) << n << "\n" << r.out;
    EXPECT_EQ(r.out.find("terminate"), std::string::npos) << r.out;
  }

  fs::path dir_;
};

TEST_F(FmCli, EvalJsonSaveAndPredict) {
  const CliRun r = run(eval_args("--seeds 3 --seed 5 --json --save " + path("m.json")));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["nrmse"].size(), 3u);
  EXPECT_GE(j["max_nrmse"].get<double>(), j["median_nrmse"].get<double>());
  EXPECT_GT(j["us_per_step"].get<double>(), 0.0);
  ASSERT_TRUE(fs::exists(path("m.json")));

  const CliRun p = run("fm predict --model " + path("m.json") + " --input " + path("in.txt") +
                       " --out " + path("pred.txt"));
  ASSERT_EQ(p.code, 0) << p.out;
  std::ifstream pred(path("pred.txt"));
  int lines = 0;
  for (std::string line; std::getline(pred, line); ++lines) {
    EXPECT_TRUE(std::isfinite(std::stod(line)));
  }
  EXPECT_EQ(lines, 600);
}

TEST_F(FmCli, BadSeriesFiles) {
  expect_bad("fm eval --input " + path("nope.txt") + " --target " + path("tg.txt"),
             {"nope.txt", "not found"});
  expect_bad("fm eval --input " + dir_.string() + " --target " + path("tg.txt"), {"folder"});
  write("word.txt", "1\n2\nabc\n4");
  expect_bad("fm eval --input " + path("word.txt") + " --target " + path("tg.txt"),
             {"word.txt:3", "abc"});
  write("nan.txt", "1\nnan\n");
  expect_bad("fm eval --input " + path("nan.txt") + " --target " + path("tg.txt"),
             {"nan.txt:2", "not finite"});
  write("inf.txt", "1\n2\ninf\n");
  expect_bad("fm eval --input " + path("inf.txt") + " --target " + path("tg.txt"), {"inf.txt:3"});
  write("empty.txt", "");
  expect_bad("fm eval --input " + path("empty.txt") + " --target " + path("tg.txt"),
             {"empty.txt", "no values"});
  write("short.txt", "1\n2\n3\n");
  expect_bad("fm eval --input " + path("short.txt") + " --target " + path("tg.txt"),
             {"short.txt", "3", "600", "equally long"});
}

TEST_F(FmCli, BadOptionsAndConfigValues) {
  expect_bad(eval_args("--train-fraction 1"), {"--train-fraction", "(0, 1)"});
  expect_bad(eval_args("--train-fraction 0"), {"--train-fraction", "(0, 1)"});
  expect_bad(eval_args("--train-fraction -0.5"), {"--train-fraction", "(0, 1)"});
  expect_bad(eval_args("--seeds 0"), {"--seeds"});
  const std::pair<std::string, std::string> cases[] = {
      {"reservoir: {size: 0}", "[1, 5000]"},       {"reservoir: {size: -4}", "[1, 5000]"},
      {"reservoir: {spectral_radius: 0}", "(0, "}, {"reservoir: {spectral_radius: -1}", "(0, "},
      {"reservoir: {leak: 0}", "(0, 1]"},          {"reservoir: {leak: 1.2}", "(0, 1]"},
      {"reservoir: {density: 0}", "(0, 1]"},       {"reservoir: {density: 1.5}", "(0, 1]"},
      {"rls: {forgetting: 0}", "[0.5, 1]"},        {"rls: {forgetting: 1.1}", "[0.5, 1]"},
  };
  for (const auto& [yaml, range] : cases) {
    const std::string key =
        yaml.substr(yaml.find('{') + 1, yaml.find(':', yaml.find('{')) - yaml.find('{') - 1);
    write("c.yaml", yaml);
    expect_bad(eval_args("--config " + path("c.yaml")), {"c.yaml", key, range});
  }
  write("c.yaml", "reservoir: {leak_convention: eq1}");
  expect_bad(eval_args("--config " + path("c.yaml")), {"leak_convention", "paper_eq1"});
}

TEST_F(FmCli, BadModelFiles) {
  ASSERT_EQ(run(eval_args("--save " + path("m.json"))).code, 0);
  std::ifstream in(path("m.json"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto predict = [&](const std::string& model) {
    return "fm predict --model " + path(model) + " --input " + path("in.txt");
  };
  write("trunc.json", text.substr(0, text.size() / 3));
  expect_bad(predict("trunc.json"), {"trunc.json", "truncated or corrupted"});
  write("garbage.json", "\x01\x02 not json");
  expect_bad(predict("garbage.json"), {"garbage.json"});
  auto doc = nlohmann::json::parse(text);
  doc["version"] = 7;
  write("v7.json", doc.dump());
  expect_bad(predict("v7.json"), {"v7.json", "version", "7"});
  doc = nlohmann::json::parse(text);
  doc["weights"]["covariance"][0].erase(0);
  write("shape.json", doc.dump());
  expect_bad(predict("shape.json"), {"shape.json", "weights.covariance[0]", "rows, expected 30"});
  expect_bad(predict("missing.json"), {"missing.json", "not found"});
}

}  // namespace
