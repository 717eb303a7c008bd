// One vocabulary for the command line: --config is the run config for every command, one name
// per ablation, library defaults on the CLI, run folders that name the run and never mix two
// runs, saved configs that repeat a run from any folder, and the small traps of a first hour.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "../support/cli_test.hpp"
#include "neurohex/control/ablation.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/limits.hpp"
#include "neurohex/experiment/progress.hpp"
#include "neurohex/experiment/run_config.hpp"
#include "neurohex/experiment/run_folder.hpp"
#include "neurohex/experiment/training.hpp"
#include "neurohex/sweep/points.hpp"

namespace {

namespace fs = std::filesystem;
using neurohex::test::CliResult;
using neurohex::test::slurp;

fs::path scratch() {
  return neurohex::test::scratch_dir("test_cli_vocab", true);
}

/// Runs `neurohex ARGS` with `dir` as the current folder.
CliResult nh(const std::string& args, const fs::path& dir) {
  return neurohex::test::run_neurohex(args, dir, "cd " + dir.string() + " &&");
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  return lines;
}

nlohmann::json summary(const fs::path& dir) {
  return nlohmann::json::parse(slurp(dir / "summary.json"));
}

/// The default shown by `--help` for `option` (CLI11 prints `--option TYPE…=DEFAULT`).
std::string help_default(const std::string& help, const std::string& option) {
  const std::regex re(option + R"(\s[^\n=]*=(\S+))");
  std::smatch m;
  if (!std::regex_search(help, m, re)) return "<none>";
  return m[1];
}

TEST(CliVocab, AblationHasOneNameAndTheOldFlagsAreAliases) {
  const fs::path d = scratch();
  for (const std::string name : {"pure_cpg", "template"}) {
    const CliResult r = nh("run --scenario gap --steps 3 --ablation " + name + " --out " + name, d);
    ASSERT_EQ(r.code, 1) << r.err;  // 3 steps do not cross the gap
    EXPECT_EQ(summary(d / name).at("ablation"), name);
  }
  ASSERT_EQ(nh("run --scenario gap --steps 3 --no-adaptation --out alias", d).code, 1);
  ASSERT_EQ(nh("run --scenario gap --steps 3 --forward-model template --out alias2", d).code, 1);
  EXPECT_EQ(slurp(d / "alias" / "series.csv"), slurp(d / "pure_cpg" / "series.csv"));
  EXPECT_EQ(slurp(d / "alias2" / "series.csv"), slurp(d / "template" / "series.csv"));
  const CliResult bad = nh("run --scenario gap --steps 3 --ablation reflex", d);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--ablation reflex: unknown ablation; valid: full, pure_cpg"),
            std::string::npos)
      << bad.err;
}

TEST(CliVocab, PresetsRoundTripAndTheSummaryNamesCombinations) {
  using neurohex::control::AblationPreset;
  for (const auto& [preset, name] : enum_names(AblationPreset{})) {
    neurohex::control::ControllerParams p;
    neurohex::control::apply(preset, p);
    ASSERT_TRUE(neurohex::control::preset_of(p).has_value()) << name;
    EXPECT_EQ(*neurohex::control::preset_of(p), preset);
    EXPECT_EQ(neurohex::control::ablation_label(p), name);
  }
  neurohex::control::ControllerParams both;
  neurohex::control::apply(AblationPreset::NoReflexes, both);
  neurohex::control::apply(AblationPreset::NoBackbone, both);
  EXPECT_FALSE(neurohex::control::preset_of(both).has_value());
  EXPECT_EQ(neurohex::control::ablation_label(both), "no_reflexes+no_backbone");
}

TEST(CliVocab, DefaultRunFolderNamesTheAblationLearningAndOtherChanges) {
  const fs::path d = scratch();
  ASSERT_EQ(nh("run --scenario gap --steps 3 --ablation pure_cpg", d).code, 1);
  ASSERT_EQ(nh("run --scenario gap --steps 3 --ablation template", d).code, 1);
  ASSERT_EQ(nh("run --scenario gap --steps 3 --ablation template --learn", d).code, 1);
  int pure = 0, templ = 0, learn = 0;
  for (const auto& e : fs::directory_iterator(d / "runs")) {
    const std::string n = e.path().filename().string();
    pure += n.rfind("gap-caterpillar-pure_cpg-seed1", 0) == 0;
    templ += n.rfind("gap-caterpillar-template-seed1", 0) == 0;
    learn += n.rfind("gap-caterpillar-template-learn-seed1", 0) == 0;
  }
  EXPECT_EQ(pure, 1);
  EXPECT_EQ(templ, 1);
  EXPECT_EQ(learn, 1);
  // The default steps and sizes give the plain name; anything else adds a hash of the config.
  ASSERT_EQ(nh("run --scenario gap --ablation pure_cpg --steps 3 --gap-width 0.2", d).code, 1);
  int hashed = 0;
  for (const auto& e : fs::directory_iterator(d / "runs"))
    hashed += std::regex_match(e.path().filename().string(),
                               std::regex("gap-caterpillar-pure_cpg-seed1-[0-9a-f]{8}"));
  EXPECT_EQ(hashed, 2);  // --steps 3 and --steps 3 --gap-width 0.2
  // Nothing but the named parts: the plain name.
  neurohex::experiment::RunConfig c;
  c.scenario = neurohex::sim::TerrainKind::Gap;
  neurohex::control::apply(neurohex::control::AblationPreset::PureCpg, c.agent);
  EXPECT_EQ(neurohex::experiment::default_run_folder(c),
            fs::path("runs/gap-caterpillar-pure_cpg-seed1"));
  c.learn_online = true;
  c.seed = 4;
  EXPECT_EQ(neurohex::experiment::default_run_folder(c),
            fs::path("runs/gap-caterpillar-pure_cpg-learn-seed4"));
}

TEST(CliVocab, AFolderOfAnotherRunIsRefusedOrEmptiedWithOverwrite) {
  const fs::path d = scratch();
  ASSERT_EQ(nh("run --scenario gap --steps 3 --ablation template --out o", d).code, 1);
  write(d / "o" / "snap.png", "an old snapshot");
  EXPECT_EQ(nh("run --scenario gap --steps 3 --ablation template --out o", d).code, 1)
      << "the same run may repeat in its folder";
  const CliResult refused = nh("run --scenario gap --steps 3 --ablation pure_cpg --out o", d);
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("holds another run"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--overwrite"), std::string::npos) << refused.err;
  EXPECT_EQ(summary(d / "o").at("ablation"), "template");
  ASSERT_EQ(nh("run --scenario gap --steps 3 --ablation pure_cpg --out o --overwrite", d).code, 1);
  EXPECT_EQ(summary(d / "o").at("ablation"), "pure_cpg");
  EXPECT_FALSE(fs::exists(d / "o" / "snap.png"));
}

TEST(CliVocab, AnInputErrorLeavesNoRunFolder) {
  const fs::path d = scratch();
  const CliResult r = nh("run --scenario gap --ablation pure_cpg --steps 3 --snapshot 9:x.png", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(d / "runs")) << r.err;
  const CliResult out = nh("run --scenario gap --steps 3 --out a/b/c --snapshot 9:x.png", d);
  EXPECT_EQ(out.code, 2);
  EXPECT_FALSE(fs::exists(d / "a")) << out.err;
}

TEST(CliVocab, ASavedConfigRepeatsTheRunFromAnotherFolder) {
  const fs::path d = scratch();
  fs::create_directories(d / "a");
  ASSERT_EQ(
      nh("train --steps-per-gait 1 --eval-steps 1 --transition-steps 0 --out w.json", d / "a").code,
      0);
  ASSERT_EQ(nh("run --scenario gap --steps 20 --weights w.json --out run", d / "a").code, 1);
  fs::create_directories(d / "b");
  const CliResult again = nh("run --config ../a/run/config.yaml --out rerun", d / "b");
  ASSERT_EQ(again.code, 1) << again.err;
  EXPECT_EQ(slurp(d / "b" / "rerun" / "series.csv"), slurp(d / "a" / "run" / "series.csv"));
  // A hand-written config names its weights relative to itself.
  write(d / "a" / "mine.yaml", "scenario: gap\nsteps: 20\nweights: w.json\n");
  const CliResult mine = nh("run --config ../a/mine.yaml --out mine", d / "b");
  ASSERT_EQ(mine.code, 1) << mine.err;
  EXPECT_EQ(slurp(d / "b" / "mine" / "series.csv"), slurp(d / "a" / "run" / "series.csv"));
}

TEST(CliVocab, ACourseFileInAConfigIsRelativeToTheConfig) {
  const fs::path d = scratch();
  write(d / "a" / "c.yaml", "sections:\n  - {kind: flat, length_m: 2}\n");
  write(d / "a" / "run.yaml", "scenario: course\nworld:\n  terrain:\n    course: c.yaml\n");
  fs::create_directories(d / "b");
  const CliResult r = nh("run --config ../a/run.yaml --no-adaptation --steps 3 --out o", d / "b");
  ASSERT_EQ(r.code, 1) << r.err;  // found and walked (3 steps do not finish the course)
  const YAML::Node saved = YAML::LoadFile((d / "b" / "o" / "config.yaml").string());
  EXPECT_EQ(saved["world"]["terrain"]["course"].as<std::string>(),
            fs::weakly_canonical(d / "a" / "c.yaml").string());
}

TEST(CliVocab, TheAdaptiveControllerRunsOnFlatGroundWithItsDefaultGait) {
  const fs::path d = scratch();
  ASSERT_EQ(nh("train --steps-per-gait 1 --eval-steps 1 --transition-steps 0 --out w.json", d).code,
            0);
  const auto log = nlohmann::json::parse(slurp(d / "w.json.log.json"));
  EXPECT_EQ(log.at("gaits"), nlohmann::json({"wave", "tetrapod", "caterpillar", "tripod"}));
  EXPECT_TRUE(log.at("nrmse").contains("tripod"));
  const CliResult trained = nh("run --scenario flat --weights w.json --steps 20 --out a", d);
  ASSERT_EQ(trained.code, 0) << trained.err;
  EXPECT_EQ(summary(d / "a").at("gait"), "tripod");
  const CliResult learn = nh("run --scenario flat --learn --steps 20 --out b", d);
  ASSERT_EQ(learn.code, 0) << learn.err;
  EXPECT_EQ(summary(d / "b").at("gait"), "tripod");
}

TEST(CliVocab, ASweepStartedFromAnotherFolderFindsThePathsItsSpecNames) {
  // Every relative path in a sweep spec is relative to the file that names it: `args:` and
  // `config:` to the spec, the base config's weights to the base config.
  const fs::path d = scratch();
  fs::create_directories(d / "spec" / "base");
  ASSERT_EQ(
      nh("train --steps-per-gait 1 --eval-steps 1 --transition-steps 0 --out w.json", d / "spec")
          .code,
      0);
  fs::copy_file(d / "spec" / "w.json", d / "spec" / "base" / "w2.json");
  write(d / "spec" / "s.yaml",
        "scenario: gap\nsteps: 3\nargs: [--weights, w.json, --snapshot, '2:shot.png']\n"
        "seeds: [1]\n");
  write(d / "spec" / "base" / "b.yaml", "weights: w2.json\n");
  write(d / "spec" / "c.yaml", "scenario: gap\nsteps: 3\nconfig: base/b.yaml\nseeds: [1]\n");
  fs::create_directories(d / "elsewhere");
  const CliResult args = nh("sweep --spec ../spec/s.yaml --out sw --jobs 1", d / "elsewhere");
  ASSERT_EQ(args.code, 0) << args.err;
  const CliResult base = nh("sweep --spec ../spec/c.yaml --out sc --jobs 1", d / "elsewhere");
  ASSERT_EQ(base.code, 0) << base.err;
  const auto run_config = [](const fs::path& sweep) {
    for (const auto& e : fs::directory_iterator(sweep / "runs"))
      return YAML::LoadFile((e.path() / "config.yaml").string());
    return YAML::Node();
  };
  const auto canonical = [](const fs::path& p) { return fs::weakly_canonical(p).string(); };
  EXPECT_EQ(run_config(d / "elsewhere" / "sw")["weights"].as<std::string>(),
            canonical(d / "spec" / "w.json"));
  EXPECT_EQ(run_config(d / "elsewhere" / "sc")["weights"].as<std::string>(),
            canonical(d / "spec" / "base" / "w2.json"));
  EXPECT_TRUE(fs::exists(d / "spec" / "shot.png"));
  // The point ids hash the spec as written: the same sweep started from the spec's own folder
  // has the same ids (so it resumes), and the same results.
  const CliResult here = nh("sweep --spec s.yaml --out ../elsewhere/sw --jobs 1", d / "spec");
  ASSERT_EQ(here.code, 0) << here.err;
  EXPECT_NE(here.out.find("0 ran, 1 already done"), std::string::npos) << here.out << here.err;
}

TEST(CliVocab, GaitConfigIsTheRunConfigAndRefusesUnknownAndMisplacedKeys) {
  const fs::path d = scratch();
  write(d / "fast.yaml", "agent:\n  cpg:\n    oscillator:\n      w_cross: 0.3\n");
  write(d / "typo.yaml", "agent:\n  cgp:\n    oscillator: {}\n");
  write(d / "old.yaml", "cpg:\n  oscillator:\n    w_cross: 0.3\n");
  const CliResult plain = nh("gait --gait wave --json", d);
  const CliResult fast = nh("gait --gait wave --json --config fast.yaml", d);
  ASSERT_EQ(plain.code, 0) << plain.err;
  ASSERT_EQ(fast.code, 0) << fast.err;
  EXPECT_LT(nlohmann::json::parse(fast.out).at("period_steps").get<double>(),
            nlohmann::json::parse(plain.out).at("period_steps").get<double>() - 5.0);
  const CliResult typo = nh("gait --gait wave --config typo.yaml", d);
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.err.find("unknown key 'cgp'"), std::string::npos) << typo.err;
  const CliResult old = nh("gait --gait wave --config old.yaml", d);
  EXPECT_EQ(old.code, 2);
  EXPECT_NE(old.err.find("agent.cpg"), std::string::npos) << old.err;
  // configs/run.yaml (a run config) is read, not ignored.
  EXPECT_EQ(
      nh("gait --gait wave --config " + std::string(NEUROHEX_SOURCE_DIR) + "/configs/run.yaml", d)
          .code,
      0);
}

TEST(CliVocab, GaitStepsAreBoundedAndTooFewStepsAreSaidSo) {
  const fs::path d = scratch();
  const CliResult huge = nh("gait --gait wave --steps 2000000", d);
  EXPECT_EQ(huge.code, 2);
  EXPECT_NE(huge.err.find("--steps"), std::string::npos) << huge.err;
  const CliResult few = nh("gait --mi 0.12 --steps 100", d);
  EXPECT_EQ(few.code, 2);
  EXPECT_NE(few.err.find("too few steps"), std::string::npos) << few.err;
  EXPECT_EQ(few.out.find("period 0.00"), std::string::npos) << few.out;
}

TEST(CliVocab, FmEvalRefusesANegativeSeedAndReadsTheRunConfig) {
  const fs::path d = scratch();
  std::string u, t;
  for (int i = 0; i < 400; ++i) {
    u += std::to_string(std::sin(0.15 * i)) + "\n";
    t += std::to_string(std::tanh(2.0 * std::sin(0.15 * (i - 5)))) + "\n";
  }
  write(d / "u.txt", u);
  write(d / "t.txt", t);
  const CliResult neg = nh("fm eval --input u.txt --target t.txt --seed -1", d);
  EXPECT_EQ(neg.code, 2);
  EXPECT_NE(neg.err.find("--seed"), std::string::npos) << neg.err;
  write(d / "run.yaml", "agent:\n  forward_model:\n    esn:\n      reservoir:\n        size: 10\n");
  write(d / "old.yaml", "reservoir:\n  size: 10\n");
  write(d / "typo.yaml", "agent:\n  forward_model:\n    esm: {}\n");
  const CliResult run = nh("fm eval --input u.txt --target t.txt --json --config run.yaml", d);
  const CliResult old = nh("fm eval --input u.txt --target t.txt --json --config old.yaml", d);
  const CliResult none = nh("fm eval --input u.txt --target t.txt --json", d);
  ASSERT_EQ(run.code, 0) << run.err;
  ASSERT_EQ(old.code, 0) << old.err;
  EXPECT_NE(old.err.find("agent.forward_model.esn"), std::string::npos) << old.err;
  EXPECT_NE(run.out, old.out) << "the run config starts from the robot's forward model";
  EXPECT_NE(run.out, none.out);
  const CliResult typo = nh("fm eval --input u.txt --target t.txt --config typo.yaml", d);
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.err.find("'esm'"), std::string::npos) << typo.err;
}

TEST(CliVocab, ConfigDefaultsPrintsARunConfigThatRuns) {
  const fs::path d = scratch();
  const CliResult r = nh("config --defaults", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("agent:"), std::string::npos);
  EXPECT_NE(r.out.find("bj_normal"), std::string::npos);
  write(d / "defaults.yaml", r.out);
  EXPECT_EQ(nh("run --config defaults.yaml --steps 3 --ablation pure_cpg --out o", d).code, 0);
  EXPECT_EQ(nh("gait --gait wave --config defaults.yaml", d).code, 0);
}

TEST(CliVocab, ConfigKeysTheDocsNameExist) {
  // Every run-config key a document names in backticks (`agent.…`, `world.…`, and the retired
  // `controller.…`) is a key of `neurohex config --defaults`.
  const fs::path d = scratch();
  const CliResult r = nh("config --defaults", d);
  ASSERT_EQ(r.code, 0) << r.err;
  const YAML::Node defaults = YAML::Load(r.out);
  const std::regex key(R"(`((?:agent|world|controller)\.[a-z0-9_]+(?:\.[a-z0-9_]+)*)`)");
  int checked = 0;
  std::vector<fs::path> docs = {fs::path(NEUROHEX_SOURCE_DIR) / "README.md"};
  for (const auto& e : fs::directory_iterator(fs::path(NEUROHEX_SOURCE_DIR) / "docs"))
    if (e.path().extension() == ".md") docs.push_back(e.path());
  for (const auto& doc : docs) {
    const std::string text = slurp(doc);
    for (std::sregex_iterator it(text.begin(), text.end(), key), end; it != end; ++it) {
      const std::string dotted = (*it)[1];
      YAML::Node node = YAML::Clone(defaults);  // reset() rebinds; = would assign into the tree
      bool found = true;
      std::size_t start = 0;
      while (found) {
        const auto dot = dotted.find('.', start);
        const std::string part = dotted.substr(start, dot - start);
        found = node.IsMap() && node[part];
        if (found) node.reset(node[part]);
        if (dot == std::string::npos) break;
        start = dot + 1;
      }
      EXPECT_TRUE(found) << doc.filename() << " names `" << dotted << "`, not a config key";
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(CliVocab, CliDefaultsAreTheLibraryDefaults) {
  const fs::path d = scratch();
  const neurohex::experiment::TrainConfig train;
  const std::string th = nh("train --help", d).out;
  EXPECT_EQ(help_default(th, "--steps-per-gait"), std::to_string(train.steps_per_gait)) << th;
  EXPECT_EQ(help_default(th, "--eval-steps"), std::to_string(train.eval_steps));
  EXPECT_EQ(help_default(th, "--transition-steps"), std::to_string(train.transition_steps));
  EXPECT_EQ(help_default(th, "--seed"), std::to_string(train.seed));
  EXPECT_EQ(help_default(th, "--protocol"), "gated");
  const neurohex::experiment::LimitsConfig limits;
  const std::string lh = nh("limits --help", d).out;
  EXPECT_EQ(help_default(lh, "--seeds"), std::to_string(limits.seeds)) << lh;
  EXPECT_EQ(help_default(lh, "--threads"), std::to_string(limits.threads));
  EXPECT_EQ(help_default(lh, "--ablation"),
            neurohex::experiment::ablation_kind_name(limits.ablation));
}

TEST(CliVocab, OneKeyForTheBackboneRestPosture) {
  const fs::path d = scratch();
  write(d / "rest.yaml", "agent:\n  cpg:\n    joints:\n      bj_normal: 0.1\n");
  neurohex::experiment::RunConfig c;
  neurohex::experiment::load_run_config((d / "rest.yaml").string(), c);
  EXPECT_EQ(c.agent.gap.normal_command, 0.1);
  EXPECT_EQ(c.agent.climb.rest_command, 0.1);
  write(d / "two.yaml", "agent:\n  gap:\n    normal_command: 0.2\n");
  try {
    neurohex::experiment::load_run_config((d / "two.yaml").string(), c);
    FAIL() << "a second rest-posture key was accepted";
  } catch (const neurohex::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("agent.cpg.joints.bj_normal"), std::string::npos);
  }
}

TEST(CliVocab, ErrorsNameWhereTheValueCameFrom) {
  const fs::path d = scratch();
  write(d / "c.yaml", "world:\n  terrain:\n    gap_width_m: 2\n");
  const CliResult file = nh("run --scenario gap --ablation pure_cpg --steps 3 --config c.yaml", d);
  EXPECT_EQ(file.code, 2);
  EXPECT_EQ(file.err.find("--gap-width"), std::string::npos) << file.err;
  EXPECT_NE(file.err.find("c.yaml"), std::string::npos) << file.err;
  const CliResult opt = nh("run --scenario gap --ablation pure_cpg --steps 3 --gap-width 2", d);
  EXPECT_EQ(opt.code, 2);
  EXPECT_NE(opt.err.find("--gap-width"), std::string::npos) << opt.err;
  write(d / "l.yaml", "agent:\n  cgp: {}\n");
  const CliResult lim = nh("limits --scenario gap --config l.yaml", d);
  EXPECT_EQ(lim.code, 2);
  EXPECT_NE(lim.err.find("unknown key 'cgp'"), std::string::npos) << lim.err;
}

}  // namespace

namespace {

TEST(CliVocab, ProgressOffATerminalIsAPlainLine) {
  // Under CTest stderr is a file, as in a Slurm log: the bar becomes a line per interval.
  ASSERT_FALSE(neurohex::experiment::stderr_is_terminal());
  testing::internal::CaptureStderr();
  {
    neurohex::experiment::ProgressBar bar("gap caterpillar", 100, true, 0.0, 0.25, 0.0);
    bar.update(50);
  }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("gap caterpillar: 50% 50/100 steps"), std::string::npos) << err;
  EXPECT_EQ(err.find('\r'), std::string::npos) << err;
}

}  // namespace

namespace {

TEST(CliVocab, TheSweepSpecExampleUsesKeysThatExist) {
  const fs::path d = neurohex::test::scratch_dir("test_cli_vocab", true);
  std::ifstream in(std::string(NEUROHEX_SOURCE_DIR) + "/include/neurohex/sweep/spec.hpp");
  std::string line, example;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.find("@endcode") != std::string::npos) break;
    if (inside) example += line.substr(std::min<std::size_t>(line.size(), 4)) + "\n";
    if (line.find("@code") != std::string::npos) inside = true;
  }
  const YAML::Node spec = YAML::Load(example);
  ASSERT_TRUE(spec["parameters"].IsMap()) << example;
  const CliResult defaults = nh("config --defaults", d);
  ASSERT_EQ(defaults.code, 0) << defaults.err;
  const YAML::Node config = YAML::Load(defaults.out);
  for (const auto& p : spec["parameters"]) {
    const std::string key = p.first.as<std::string>();
    YAML::Node node = YAML::Clone(config);
    std::stringstream parts(key);
    std::string part;
    while (std::getline(parts, part, '.')) {
      ASSERT_TRUE(node.IsMap() && node[part]) << key << ": no key '" << part << "'";
      node = node[part];
    }
  }
}

}  // namespace

namespace {

TEST(CliVocab, FmEvalTakesSeveralInputAndTargetColumns) {
  const fs::path d = neurohex::test::scratch_dir("test_cli_vocab", true);
  std::string u, t;
  for (int i = 0; i < 600; ++i) {
    const double a = std::sin(0.15 * i), b = std::cos(0.07 * i);
    u += std::to_string(a) + " " + std::to_string(b) + "\n";
    // Learnable by a near-linear reservoir: a squashed sum and a delayed input (a product of
    // the two inputs is not: NRMSE > 1 with the defaults).
    t += std::to_string(std::tanh(a + b)) + "," + std::to_string(std::cos(0.07 * (i - 3))) + "\n";
  }
  write(d / "u2.txt", u);
  write(d / "t2.txt", t);
  const CliResult r = nh("fm eval --input u2.txt --target t2.txt --json --save m.json", d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("inputs"), 2);
  EXPECT_EQ(j.at("targets"), 2);
  ASSERT_EQ(j.at("nrmse_per_column").at(0).size(), 2u);
  for (const auto& v : j.at("nrmse_per_column").at(0)) EXPECT_LT(v.get<double>(), 0.5) << r.out;
  const CliResult p = nh("fm predict --model m.json --input u2.txt", d);
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(split_lines(p.out).size(), 600u);
  EXPECT_EQ(p.out.substr(0, p.out.find('\n')).find(' ') != std::string::npos, true) << p.out;
  write(d / "ragged.txt", "1 2\n3\n");
  const CliResult bad = nh("fm eval --input ragged.txt --target ragged.txt", d);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("ragged.txt:2: 1 columns, but the first line has 2"), std::string::npos)
      << bad.err;
}

}  // namespace

namespace {

TEST(CliVocab, SweepPointsAggregateTheSeeds) {
  using neurohex::sweep::ResultRow;
  const auto row = [](const char* width, std::uint64_t seed, const char* success,
                      const char* time) {
    ResultRow r;
    r.seed = seed;
    r.parameters = {{"world.terrain.gap_width_m", width}};
    r.metrics = {{"success", success}, {"success_time_s", time}};
    return r;
  };
  const std::vector<ResultRow> rows = {row("0.15", 1, "true", "30"), row("0.15", 2, "true", "40"),
                                       row("0.15", 3, "false", ""), row("0.25", 1, "false", ""),
                                       row("0.25", 2, "false", "")};
  const auto points = neurohex::sweep::summarise_points(rows);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].runs, 3);
  EXPECT_EQ(points[0].successes, 2);
  EXPECT_NEAR(*points[0].success_rate(), 2.0 / 3.0, 1e-12);
  EXPECT_EQ(*points[0].median_success_time_s, 35.0);
  EXPECT_EQ(*points[1].success_rate(), 0.0);
  EXPECT_FALSE(points[1].median_success_time_s.has_value());
  EXPECT_EQ(neurohex::sweep::points_to_csv(points),
            "world.terrain.gap_width_m,runs,judged,successes,success_rate,median_success_time_s\n"
            "0.15,3,3,2,0.666667,35\n0.25,2,2,0,0,\n");
}

}  // namespace

namespace {

TEST(CliVocab, SweepReportWritesTheSuccessRatePerPoint) {
  const fs::path d = neurohex::test::scratch_dir("test_cli_vocab", true);
  write(d / "s.yaml",
        "scenario: gap\nsteps: 3\nargs: [--ablation, pure_cpg]\nparameters:\n"
        "  world.terrain.gap_width_m: [0.1, 0.2]\nseeds: [1, 2]\n");
  ASSERT_EQ(nh("sweep --spec s.yaml --out sw --jobs 2", d).code, 0);
  const CliResult r = nh("sweep report sw", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(d / "sw" / "points.csv"),
            "world.terrain.gap_width_m,runs,judged,successes,success_rate,median_success_time_s\n"
            "0.1,2,2,0,0,\n0.2,2,2,0,0,\n");
  EXPECT_NE(r.out.find("success 0/2 (0 %)"), std::string::npos) << r.out;
}

}  // namespace
