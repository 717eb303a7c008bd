// Limits: the search on fake predicates (monotonic and not), the ablation names, and
// `neurohex limits` end to end on a tiny range plus its bad inputs (exit 2).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "../support/cli_test.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/limits.hpp"

namespace {

namespace fs = std::filesystem;
using neurohex::experiment::LimitProbe;
using neurohex::experiment::LimitSearchParams;
using neurohex::experiment::search_limit;

constexpr double kEps = 1e-9;

// A fake probe: `passes(size)` decides; counts the calls and the distinct sizes.
struct FakeProbe {
  explicit FakeProbe(std::function<bool(double)> f) : passes(std::move(f)) {}
  std::function<bool(double)> passes;
  int calls = 0;
  std::set<long> sizes;
  LimitProbe operator()(double s) {
    ++calls;
    sizes.insert(std::lround(s * 1e6));
    LimitProbe p;
    p.size_m = s;
    p.passed = passes(s);
    return p;
  }
};

neurohex::experiment::LimitSearch search(FakeProbe& f, LimitSearchParams p = {}) {
  return search_limit(p, [&f](double s) { return f(s); });
}

TEST(LimitSearch, MonotonicThresholdIsFoundToTheResolution) {
  for (const double threshold : {0.0031, 0.1234, 0.2, 0.3449}) {
    FakeProbe f{[threshold](double s) { return s <= threshold + kEps; }};
    const auto r = search(f);
    ASSERT_TRUE(r.limit_m) << threshold;
    EXPECT_LE(*r.limit_m, threshold + kEps);
    EXPECT_GT(*r.limit_m + 0.005, threshold);
    EXPECT_FALSE(r.non_monotonic);
    EXPECT_EQ(static_cast<std::size_t>(f.calls), f.sizes.size()) << "a size was probed twice";
    EXPECT_LE(f.calls, 12) << "bisection should need ~log2(70) + confirmation probes";
  }
}

TEST(LimitSearch, EasiestFailingGivesNoLimitAndHardestPassingGivesTheRange) {
  FakeProbe none{[](double) { return false; }};
  EXPECT_FALSE(search(none).limit_m);
  EXPECT_EQ(none.calls, 1);
  FakeProbe all{[](double) { return true; }};
  const auto r = search(all);
  ASSERT_TRUE(r.limit_m);
  EXPECT_NEAR(*r.limit_m, 0.35, kEps);
}

TEST(LimitSearch, IsolatedFailureBelowTheEdgeIsSkippedByTheConfirmation) {
  // Passes up to 0.20 m except at 0.175 m (the first bisection midpoint of [0, 0.35]).
  FakeProbe f{[](double s) { return s <= 0.2 + kEps && std::abs(s - 0.175) > kEps; }};
  const auto r = search(f);
  ASSERT_TRUE(r.limit_m);
  EXPECT_NEAR(*r.limit_m, 0.2, kEps);
  EXPECT_TRUE(r.non_monotonic);
}

TEST(LimitSearch, IsolatedSuccessAboveTheEdgeIsNotTheLimit) {
  // Passes below 0.10 m and, isolated, at 0.175 m (the first midpoint).
  FakeProbe f{[](double s) { return s < 0.1 - kEps || std::abs(s - 0.175) < kEps; }};
  const auto r = search(f);
  ASSERT_TRUE(r.limit_m);
  EXPECT_NEAR(*r.limit_m, 0.095, kEps);
  EXPECT_FALSE(r.non_monotonic);
}

TEST(LimitSearch, BadRangesAreInputErrors) {
  FakeProbe f{[](double) { return true; }};
  LimitSearchParams p;
  p.hi = p.lo;
  EXPECT_THROW(search(f, p), neurohex::InputError);
  p = {};
  p.resolution = 0.0;
  EXPECT_THROW(search(f, p), neurohex::InputError);
}

TEST(Ablations, NamesParseAndApply) {
  using neurohex::experiment::AblationKind;
  EXPECT_THROW(neurohex::experiment::parse_ablation("nope", "--ablation"), neurohex::InputError);
  neurohex::experiment::RunConfig c;
  neurohex::experiment::apply_ablation(
      neurohex::experiment::parse_ablation("pure_cpg", "--ablation"), c);
  EXPECT_FALSE(c.agent.ablation.adaptation);
  c = {};
  neurohex::experiment::apply_ablation(AblationKind::Template, c);
  EXPECT_EQ(c.agent.forward_model.predictor, neurohex::control::Predictor::Template);
  c = {};
  neurohex::experiment::apply_ablation(AblationKind::NoBackbone, c);
  EXPECT_FALSE(c.agent.ablation.backbone);
  EXPECT_TRUE(c.agent.ablation.reflexes);
}

using neurohex::test::CliResult;

fs::path scratch() {
  return neurohex::test::scratch_dir("test_limits");
}

CliResult cli(const std::string& args) {
  return neurohex::test::run_neurohex(args, scratch());
}

TEST(CliLimits, BadInputsExitWithTwo) {
  const fs::path w = scratch() / "w.json";
  auto r = cli("limits --scenario stairs --weights " + w.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--scenario"), std::string::npos) << r.err;
  r = cli("limits --scenario gap --ablation nope --weights " + w.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--ablation"), std::string::npos) << r.err;
  r = cli("limits --scenario gap");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("neurohex train"), std::string::npos) << r.err;
  r = cli("limits --scenario gap --weights " + (scratch() / "missing.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not found"), std::string::npos) << r.err;
  r = cli("limits --scenario gap --seeds 0 --weights " + w.string());
  EXPECT_EQ(r.code, 2);
  r = cli("limits --scenario obstacle --min 0.2 --max 0.1 --weights " + w.string());
  EXPECT_EQ(r.code, 2);
}

TEST(CliLimits, TinyRangeWithOneSeedGivesTheJson) {
  const fs::path w = scratch() / "w.json";
  const auto t = cli("train --steps-per-gait 60 --eval-steps 30 --out " + w.string());
  ASSERT_EQ(t.code, 0) << t.err;
  const auto r =
      cli("limits --scenario gap --seeds 1 --min 0 --max 0.01 --json --weights " + w.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j.at("reference_length_m").get<double>(), 0.34);
  EXPECT_EQ(j.at("ablation").get<std::string>(), "pure_cpg");
  for (const char* key : {"adaptive", "ablation"}) {
    const auto& lim = j.at(std::string(key) + "_limit_m");
    const auto& ratio = j.at(std::string(key) + "_ratio");
    if (lim.is_null()) {
      EXPECT_TRUE(ratio.is_null());
      continue;
    }
    EXPECT_GE(lim.get<double>(), 0.0);
    EXPECT_LE(lim.get<double>(), 0.01 + kEps);
    EXPECT_NEAR(ratio.get<double>(), lim.get<double>() / 0.34, 1e-12);
  }
  EXPECT_GE(j.at("adaptive").at("probes").size(), 1u);
}

}  // namespace
