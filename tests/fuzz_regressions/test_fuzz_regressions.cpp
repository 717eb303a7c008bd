/// Replays the fuzzers' regression inputs and seed corpora: each input must either parse (and
/// pass the entry point's checks) or be rejected with neurohex::InputError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "entry_points.hpp"
#include "neurohex/core/error.hpp"

namespace {
namespace fs = std::filesystem;
using Entry = std::function<void(std::string_view)>;

struct Target {
  const char* name;
  Entry entry;
};

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"fuzz_series", neurohex::fuzz::fuzz_series},
      {"fuzz_config", neurohex::fuzz::fuzz_config},
      {"fuzz_model", neurohex::fuzz::fuzz_model},
      {"fuzz_weights", neurohex::fuzz::fuzz_weights},
      {"fuzz_sweep_spec", neurohex::fuzz::fuzz_sweep_spec},
  };
  return all;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs every file of `folder`/<target>/ through the target; returns the number of files.
int replay(const std::string& folder, const Target& target) {
  const fs::path dir = fs::path(NEUROHEX_SOURCE_DIR) / "fuzz" / folder / target.name;
  if (!fs::is_directory(dir)) return 0;
  int count = 0;
  for (const auto& file : fs::directory_iterator(dir)) {
    if (!file.is_regular_file()) continue;
    SCOPED_TRACE(file.path().string());
    const std::string text = read_bytes(file.path());
    try {
      target.entry(text);
    } catch (const neurohex::InputError&) {
      // rejected with a message: fine
    } catch (const std::exception& e) {
      ADD_FAILURE() << target.name << " threw " << typeid(e).name() << ": " << e.what();
    }
    ++count;
  }
  return count;
}
}  // namespace

TEST(FuzzRegressions, EveryKeptCrashInputIsHandled) {
  int total = 0;
  for (const auto& t : targets()) total += replay("regressions", t);
  EXPECT_GT(total, 0) << "fuzz/regressions/ holds no inputs";
}

TEST(FuzzRegressions, EverySeedInputIsHandled) {
  for (const auto& t : targets()) {
    SCOPED_TRACE(t.name);
    EXPECT_GT(replay("corpus", t), 0) << "no seed corpus for " << t.name;
  }
}

TEST(FuzzRegressions, ValidSeedsParse) {
  // The valid seeds made by fuzz_make_corpus must load (not only be rejected cleanly).
  const fs::path corpus = fs::path(NEUROHEX_SOURCE_DIR) / "fuzz" / "corpus";
  EXPECT_NO_THROW(neurohex::fuzz::fuzz_model(read_bytes(corpus / "fuzz_model" / "gated.json")));
  EXPECT_NO_THROW(neurohex::fuzz::fuzz_model(read_bytes(corpus / "fuzz_model" / "paper_sum.json")));
  EXPECT_NO_THROW(
      neurohex::fuzz::fuzz_weights(read_bytes(corpus / "fuzz_weights" / "six_legs.json")));
  EXPECT_NO_THROW(
      neurohex::fuzz::fuzz_config(read_bytes(corpus / "fuzz_config" / "cpg_defaults.yaml")));
  EXPECT_NO_THROW(
      neurohex::fuzz::fuzz_sweep_spec(read_bytes(corpus / "fuzz_sweep_spec" / "full.yaml")));
  EXPECT_NO_THROW(neurohex::fuzz::fuzz_series(read_bytes(corpus / "fuzz_series" / "lf.txt")));
}

TEST(FuzzRegressions, FixedInputsGiveInputError) {
  // Each kept crash input of a parser that is fixed now must be rejected with InputError.
  const fs::path dir = fs::path(NEUROHEX_SOURCE_DIR) / "fuzz" / "regressions";
  EXPECT_THROW(
      neurohex::fuzz::fuzz_sweep_spec(read_bytes(dir / "fuzz_sweep_spec" / "list_as_key.yaml")),
      neurohex::InputError);
  EXPECT_THROW(
      neurohex::fuzz::fuzz_sweep_spec(read_bytes(dir / "fuzz_sweep_spec" / "seed_overflow.yaml")),
      neurohex::InputError);
  EXPECT_THROW(
      neurohex::fuzz::fuzz_sweep_spec(read_bytes(dir / "fuzz_sweep_spec" / "value_not_yaml.yaml")),
      neurohex::InputError);
  EXPECT_THROW(neurohex::fuzz::fuzz_config(read_bytes(dir / "fuzz_config" / "list_as_key.yaml")),
               neurohex::InputError);
}
