#pragma once
/// @file cli_test.hpp
/// What the CLI tests share: a scratch folder per test (CTest runs the tests of one file in
/// parallel processes), reading a file, and running the built `neurohex` (NEUROHEX_CLI, set by
/// neurohex_add_test) with its exit code, stdout and stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace neurohex::test {

struct CliResult {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// temp/neurohex_<suite>/<test name>/, created; emptied first when `fresh`.
inline std::filesystem::path scratch_dir(const std::string& suite, bool fresh = false) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto d = std::filesystem::temp_directory_path() / ("neurohex_" + suite) / info->name();
  if (fresh) std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// scratch_dir(suite), emptied at the test's first call: what an earlier run of the same test
/// (another build, another config) left there cannot make a run folder "of another run".
inline std::filesystem::path clean_scratch_dir(const std::string& suite) {
  static std::string emptied_for;  // the test whose folder this process emptied last
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const bool first = emptied_for != name;
  emptied_for = name;
  return scratch_dir(suite, first);
}

/// Runs `neurohex ARGS` (with `env` assignments in front), output captured under `dir`.
inline CliResult run_neurohex(const std::string& args, const std::filesystem::path& dir,
                              const std::string& env = "") {
  const auto out = dir / "stdout.txt";
  const auto err = dir / "stderr.txt";
  const std::string cmd = env + " " + NEUROHEX_CLI + std::string(" ") + args + " >" + out.string() +
                          " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace neurohex::test
