/// Every bad input of tests/bad_inputs/cases.yaml through the built `neurohex`: it must exit with
/// the catalogue's code (never 1, which means a failed experiment, and never a signal), print
/// the catalogue's message on stderr with no library exception text, and print nothing on
/// stdout. Also checks the catalogue itself (size, every command covered) and that
/// docs/bad-inputs.md (scripts/bad-inputs-doc) names every case.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "../support/cli_test.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kCatalogue = fs::path(NEUROHEX_SOURCE_DIR) / "tests" / "bad_inputs" / "cases.yaml";
const fs::path kDoc = fs::path(NEUROHEX_SOURCE_DIR) / "docs" / "bad-inputs.md";
constexpr std::size_t kMinCases = 40;
/// sh reports a child killed by signal N as exit status 128 + N.
constexpr int kFirstSignalStatus = 128;
/// Text that only a leaked library exception, a crash or MuJoCo's default handlers would put
/// on stderr ("Object name =" is raw MuJoCo compiler text about the generated model).
const std::vector<std::string> kLeaks = {"[json.exception",  "yaml-cpp",      "filesystem error",
                                         "terminate called", "Segmentation",  "Aborted",
                                         "Press Enter",      "Object name =", "MUJOCO_LOG"};
/// The commands (leading words of argv) the catalogue must cover.
const std::vector<std::vector<std::string>> kCommands = {
    {"run"},    {"train"},     {"fm", "eval"}, {"fm", "predict"}, {"gait"},
    {"limits"}, {"reproduce"}, {"sweep"},      {"sweep", "merge"}};
/// The valid weights every case with a {weights: NAME} step copies.
const std::vector<std::string> kTrainArgs = {"train", "--steps-per-gait", "1", "--eval-steps", "1"};

YAML::Node load_cases() {
  return YAML::LoadFile(kCatalogue.string())["cases"];
}

/// The case ids, for the parameterised test (empty if the catalogue does not load: the
/// Catalogue test then fails with the reason).
std::vector<std::string> case_ids() {
  std::vector<std::string> ids;
  try {
    for (const auto& c : load_cases()) ids.push_back(c["id"].as<std::string>());
  } catch (const YAML::Exception&) {
    ids.clear();
  }
  return ids;
}

YAML::Node find_case(const std::string& id) {
  for (const auto& c : load_cases()) {
    if (c["id"].as<std::string>() == id) return c;
  }
  throw std::runtime_error("no case " + id);
}

std::string data_dir() {
  const char* env = std::getenv("NEUROHEX_DATA_DIR");
  const fs::path root = env != nullptr ? fs::path(env) : fs::path(NEUROHEX_DEFAULT_DATA_DIR);
  return (root / "amos2-tetrapod-ctr-footcontact").string();
}

std::string expand(std::string text) {
  const std::string key = "{data}";
  for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
    text.replace(at, key.size(), data_dir());
  }
  return text;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string command_line(const YAML::Node& argv) {
  std::string line;
  for (const auto& a : argv) {
    if (!line.empty()) line += ' ';
    line += shell_quote(expand(a.as<std::string>()));
  }
  return line;
}

/// Runs neurohex with `argv` in `cwd`; stdout and stderr are captured in `capture`.
CliResult run_in(const fs::path& cwd, const std::string& args, const fs::path& capture) {
  fs::create_directories(capture);
  return run_neurohex(args, capture, "cd " + shell_quote(cwd.string()) + " &&");
}

/// One valid weights file per build of neurohex (made under a lock: CTest runs cases at once).
fs::path cached_weights() {
  const auto stamp = fs::last_write_time(NEUROHEX_CLI).time_since_epoch().count();
  const fs::path dir =
      fs::temp_directory_path() / "neurohex_bad_inputs" / ("weights-" + std::to_string(stamp));
  fs::create_directories(dir);
  const fs::path weights = dir / "W.json";
  const int lock = ::open((dir / "lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  ::flock(lock, LOCK_EX);
  if (!fs::exists(weights)) {
    std::string args;
    for (const auto& a : kTrainArgs) args += a + " ";
    const auto r = run_in(dir, args + "--out W.json", dir / "train");
    EXPECT_EQ(r.code, kExitOk) << r.err;
  }
  ::flock(lock, LOCK_UN);
  ::close(lock);
  return weights;
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string from_hex(const std::string& hex) {
  constexpr int kHexBase = 16;
  std::string bytes;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
    bytes += static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, kHexBase));
  }
  return bytes;
}

void edit_json(const YAML::Node& step, const fs::path& cwd) {
  json doc = json::parse(slurp(cwd / step["from"].as<std::string>()));
  const json::json_pointer pointer(step["pointer"].as<std::string>());
  std::string name;
  if (step["json_set"]) {
    doc[pointer] = json::parse(step["value"].as<std::string>());
    name = step["json_set"].as<std::string>();
  } else {
    doc[pointer.parent_pointer()].erase(pointer.back());
    name = step["json_remove"].as<std::string>();
  }
  write_bytes(cwd / name, doc.dump());
}

void run_setup(const YAML::Node& step, const fs::path& cwd, const fs::path& capture) {
  const auto path = [&](const char* key) { return cwd / step[key].as<std::string>(); };
  if (step["write"]) {
    write_bytes(path("write"), step["hex"] ? from_hex(step["hex"].as<std::string>())
                                           : expand(step["text"].as<std::string>()));
  } else if (step["mkdir"]) {
    fs::create_directories(path("mkdir"));
  } else if (step["weights"]) {
    fs::copy_file(cached_weights(), path("weights"));
  } else if (step["neurohex"]) {
    const auto r = run_in(cwd, command_line(step["neurohex"]), capture);
    ASSERT_EQ(r.code, kExitOk) << "setup failed: " << r.err;
  } else if (step["truncate"]) {
    const std::string text = slurp(path("from"));
    write_bytes(path("truncate"), text.substr(0, step["bytes"].as<std::size_t>()));
  } else if (step["json_set"] || step["json_remove"]) {
    edit_json(step, cwd);
  } else if (step["fifo"]) {
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0644), 0) << path("fifo");
  } else if (step["symlink"]) {
    fs::create_symlink(step["to"].as<std::string>(), path("symlink"));
  } else {
    FAIL() << "unknown setup step " << YAML::Dump(step);
  }
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : s.substr(first);
}

bool clean_text(const std::string& s);

class BadInput : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInput, IsRefusedWithItsMessage) {
  const YAML::Node c = find_case(GetParam());
  const fs::path scratch = scratch_dir("bad_inputs", true);
  const fs::path cwd = scratch / "work";
  fs::create_directories(cwd);
  int step_no = 0;
  for (const auto& step : c["setup"]) {
    ASSERT_NO_FATAL_FAILURE(run_setup(step, cwd, scratch / ("setup" + std::to_string(step_no++))));
  }
  const auto r = run_in(cwd, command_line(c["argv"]), scratch);
  const int expected = c["exit"].as<int>();
  ASSERT_GE(r.code, 0) << "not run or killed";
  EXPECT_LT(r.code, kFirstSignalStatus) << "killed by a signal: " << r.err;
  EXPECT_NE(r.code, kExitFailed) << "bad input must not look like a failed experiment: " << r.err;
  EXPECT_EQ(r.code, expected) << r.err;
  EXPECT_NE(r.err.find(c["stderr"].as<std::string>()), std::string::npos)
      << "stderr lacks '" << c["stderr"].as<std::string>() << "':\n"
      << r.err;
  for (const auto& leak : kLeaks) EXPECT_EQ(r.err.find(leak), std::string::npos) << r.err;
  EXPECT_EQ(trimmed(r.out), "") << "a bad input printed a result";
  EXPECT_FALSE(fs::exists(cwd / "MUJOCO_LOG.TXT")) << "MuJoCo's default error handler ran";
  EXPECT_TRUE(clean_text(r.err)) << "raw bytes on stderr: " << r.err;
  for (const auto& step : c["setup"]) {  // a FIFO or a link in the way is never replaced
    if (step["fifo"]) {
      EXPECT_TRUE(fs::is_fifo(cwd / step["fifo"].as<std::string>()));
    }
    if (step["symlink"]) {
      EXPECT_TRUE(fs::is_symlink(cwd / step["symlink"].as<std::string>()));
    }
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(bad_inputs, BadInput, ::testing::ValuesIn(case_ids()), test_name);

bool starts_with(const YAML::Node& argv, const std::vector<std::string>& words) {
  if (!argv.IsSequence() || argv.size() < words.size()) return false;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (argv[i].as<std::string>() != words[i]) return false;
  }
  return true;
}

TEST(Catalogue, bad_inputs_cover_every_command) {
  const YAML::Node cases = load_cases();
  ASSERT_GE(cases.size(), kMinCases);
  std::set<std::string> ids;
  for (const auto& c : cases) {
    const auto id = c["id"].as<std::string>();
    EXPECT_TRUE(ids.insert(id).second) << "duplicate id " << id;
    EXPECT_TRUE(c["argv"].IsSequence() && c["stderr"] && c["about"]) << id;
    EXPECT_EQ(c["exit"].as<int>(), kExitBadInput) << id << ": a bad input exits with 2";
  }
  for (const auto& words : kCommands) {
    const bool covered = std::any_of(cases.begin(), cases.end(), [&](const YAML::Node& c) {
      return starts_with(c["argv"], words);
    });
    EXPECT_TRUE(covered) << "no case for " << words.front()
                         << (words.size() > 1 ? " " + words[1] : "");
  }
}

/// Bad-input cases that need a live process or a redirect, which the catalogue cannot express.
TEST(Hardening, WriteErrorOnStdoutExitsWithOne) {
  const fs::path scratch = scratch_dir("bad_inputs", true);
  for (const std::string args :
       {"gait --gait wave --steps 2000 --json", "run --no-adaptation --steps 2 --json --out out"}) {
    // /dev/full is only written to (every write fails with ENOSPC), never replaced
    run_in(scratch, args + " >/dev/full 2>err.txt; echo $? >code.txt; true", scratch / "c");
    EXPECT_EQ(slurp(scratch / "code.txt"), "1\n") << args;
    EXPECT_NE(slurp(scratch / "err.txt").find("cannot write the output to standard output"),
              std::string::npos)
        << slurp(scratch / "err.txt");
  }
}

TEST(Hardening, SecondWriterOfARunFolderIsRefusedNamingTheHolder) {
  const fs::path scratch = scratch_dir("bad_inputs", true);
  fs::create_directories(scratch / "out");
  const int fd = ::open((scratch / "out" / ".neurohex.lock").c_str(), O_CREAT | O_RDWR, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string holder = "pid 4242 on host test-host, since unix time 0\n";
  ASSERT_EQ(::write(fd, holder.data(), holder.size()), static_cast<ssize_t>(holder.size()));
  const auto r = run_in(scratch, "run --no-adaptation --steps 2 --out out", scratch / "c");
  ::close(fd);
  EXPECT_EQ(r.code, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("--out out: the folder is in use by another neurohex (pid 4242 on host "
                       "test-host"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(scratch / "out" / "summary.json"));
}

TEST(Hardening, WeightsTrainedUnderOtherControllerParamsWarn) {
  const fs::path scratch = scratch_dir("bad_inputs", true);
  fs::copy_file(cached_weights(), scratch / "W.json");
  write_bytes(scratch / "c.yaml", "agent:\n  cpg:\n    oscillator:\n      w_self: 1.6\n");
  const auto r =
      run_in(scratch, "run --scenario gap --weights W.json --config c.yaml --steps 2 --out out",
             scratch / "c");
  EXPECT_NE(r.code, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("warning: W.json was trained under other controller params: "
                       "agent.cpg.oscillator.w_self: trained 1.4, this run 1.6"),
            std::string::npos)
      << r.err;
  const auto same =
      run_in(scratch, "run --scenario gap --weights W.json --steps 2 --out out2", scratch / "d");
  EXPECT_EQ(same.err.find("trained under other controller params"), std::string::npos) << same.err;
}

/// stderr of every case: valid UTF-8 without control bytes (a file's raw bytes are \xNN).
bool clean_text(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    constexpr unsigned char kAsciiEnd = 0x80;
    if (c < kAsciiEnd) {
      if (c < ' ' && c != '\n' && c != '\t') return false;
      ++i;
      continue;
    }
    const std::size_t n = (c & 0xe0) == 0xc0   ? 2
                          : (c & 0xf0) == 0xe0 ? 3
                          : (c & 0xf8) == 0xf0 ? 4
                                               : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (std::size_t k = 1; k < n; ++k) {
      if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return false;
    }
    i += n;
  }
  return true;
}

TEST(Catalogue, bad_inputs_doc_names_every_case) {
  const std::string doc = slurp(kDoc);
  ASSERT_FALSE(doc.empty()) << kDoc << " is missing: run scripts/bad-inputs-doc > " << kDoc;
  for (const auto& id : case_ids()) {
    EXPECT_NE(doc.find("`" + id + "`"), std::string::npos)
        << kDoc << " does not name " << id << ": rerun scripts/bad-inputs-doc";
  }
}

}  // namespace
}  // namespace neurohex::test
