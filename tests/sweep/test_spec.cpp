#include "neurohex/sweep/spec.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "neurohex/core/error.hpp"

namespace neurohex::sweep {
namespace {

SweepSpec parse(const std::string& text) {
  return parse_spec(text, "s.yaml", ".");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepSpec, ListsRangesAndSeeds) {
  const auto s = parse(
      "scenario: gap\n"
      "parameters:\n"
      "  terrain.gap_width: [0.1, 0.15]\n"
      "  controller.x: {from: 0.3, to: 0.6, step: 0.1}\n"
      "seeds: {from: 5, count: 3}\n");
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_EQ(s.parameters[1].values, (std::vector<std::string>{"0.3", "0.4", "0.5", "0.6"}));
  EXPECT_EQ(s.seeds, (std::vector<std::uint64_t>{5, 6, 7}));
  const auto grid = expand_grid(s);
  ASSERT_EQ(grid.size(), 2u * 4u * 3u);
  EXPECT_EQ(grid[0].values, (std::vector<std::string>{"0.1", "0.3"}));
  EXPECT_EQ(grid[1].seed, 6u);               // seeds vary fastest
  EXPECT_EQ(grid[3].values[1], "0.4");       // then the last parameter
  EXPECT_EQ(grid.back().values[0], "0.15");  // the first varies slowest
  std::set<std::string> ids;
  for (const auto& p : grid) ids.insert(p.id);
  EXPECT_EQ(ids.size(), grid.size());
  EXPECT_EQ(expand_grid(s)[7].id, grid[7].id);  // stable
}

TEST(SweepSpec, NoParametersMeansOnePointPerSeed) {
  const auto grid = expand_grid(parse("scenario: flat\nseeds: [1, 2]\n"));
  ASSERT_EQ(grid.size(), 2u);
  EXPECT_TRUE(grid[0].values.empty());
}

TEST(SweepSpec, BadInputNamesFileAndKey) {
  EXPECT_NE(error_of("gait: wave\n").find("'scenario' is required"), std::string::npos);
  EXPECT_NE(error_of("scenario: gap\nsedes: [1]\n").find("unknown key 'sedes'"), std::string::npos);
  EXPECT_NE(error_of("scenario: gap\nparameters: {a.b: {from: 1, to: 0, step: 0.1}}\n")
                .find("parameters.a.b"),
            std::string::npos);
  EXPECT_NE(
      error_of("scenario: gap\nparameters: {a.b: {from: 0, to: 1, step: 0}}\n").find("step > 0"),
      std::string::npos);
  EXPECT_NE(error_of("scenario: gap\nseeds: [-1]\n").find("seeds"), std::string::npos);
  EXPECT_NE(error_of("scenario: gap\nsteps: 0\n").find("at least 1"), std::string::npos);
  EXPECT_NE(error_of("scenario: gap\nconfig: /nonexistent.yaml\n").find("does not exist"),
            std::string::npos);
  EXPECT_NE(error_of("scenario: [\n").find("YAML syntax"), std::string::npos);
  EXPECT_NE(
      error_of("scenario: gap\nparameters: {a: {from: 0, to: 1e9, step: 1e-3}}\n").find("too many"),
      std::string::npos);
}

TEST(SweepSpec, ShardsPartitionTheGrid) {
  const auto grid = expand_grid(parse("scenario: flat\nseeds: {from: 0, count: 10}\n"));
  std::set<std::string> seen;
  for (int k = 0; k < 4; ++k) {
    for (const auto& p : select_shard(grid, k, 4)) EXPECT_TRUE(seen.insert(p.id).second);
  }
  EXPECT_EQ(seen.size(), grid.size());
  EXPECT_EQ(parse_shard("3/4"), std::make_pair(3, 4));
  EXPECT_THROW(parse_shard("4/4"), InputError);
  EXPECT_THROW(parse_shard("-1/4"), InputError);
  EXPECT_THROW(parse_shard("1/0"), InputError);
  EXPECT_THROW(parse_shard("1/4x"), InputError);
}

TEST(SweepSpec, PointConfigSetsDottedKeys) {
  const auto s = parse("scenario: gap\nparameters: {terrain.gap_width: [0.2], a.b.c: [true]}\n");
  const auto cfg = point_config(s, expand_grid(s)[0]);
  EXPECT_DOUBLE_EQ(cfg["terrain"]["gap_width"].as<double>(), 0.2);
  EXPECT_TRUE(cfg["a"]["b"]["c"].as<bool>());
}

TEST(SweepSpec, ArgsPathsAreRelativeToTheSpecFile) {
  const auto s = parse_spec(
      "scenario: gap\nargs: [--weights, w/a.json, --no-adaptation, --video=v.mp4, --snapshot, "
      "'1:a.png', '2:/abs/b.png', --course, mixed, --course, c.yaml, --gap-width, '0.2']\n",
      "s.yaml", "/sweeps/x");
  const std::vector<std::string> expected = {
      "--weights",  "/sweeps/x/w/a.json", "--no-adaptation",  "--video=/sweeps/x/v.mp4",
      "--snapshot", "1:/sweeps/x/a.png",  "2:/abs/b.png",     "--course",
      "mixed",      "--course",           "/sweeps/x/c.yaml", "--gap-width",
      "0.2"};
  EXPECT_EQ(s.args, expected);
  EXPECT_EQ(s.args_as_written.at(1), "w/a.json");
}

TEST(SweepSpec, PointIdsDoNotDependOnWhereTheSpecIs) {
  const std::string text =
      "scenario: gap\nargs: [--weights, w.json]\nparameters: {a.b: [1, 2]}\nseeds: [1]\n";
  const auto here = expand_grid(parse_spec(text, "s.yaml", "."));
  const auto there = expand_grid(parse_spec(text, "s.yaml", "/elsewhere"));
  ASSERT_EQ(here.size(), there.size());
  for (std::size_t i = 0; i < here.size(); ++i) EXPECT_EQ(here[i].id, there[i].id);
}

TEST(SweepSpec, PointConfigResolvesPathKeysAgainstTheFileThatNamesThem) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() /
      ("neurohex_spec_paths_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir / "base");
  std::ofstream(dir / "base" / "b.yaml") << "weights: w.json\nworld: {terrain: {course: c.yaml}}\n";
  const auto s = parse_spec("scenario: gap\nconfig: base/b.yaml\n", "s.yaml", dir);
  const auto cfg = point_config(s, expand_grid(s)[0]);
  EXPECT_EQ(cfg["weights"].as<std::string>(), (dir / "base" / "w.json").string());
  EXPECT_EQ(cfg["world"]["terrain"]["course"].as<std::string>(),
            (dir / "base" / "c.yaml").string());
  const auto p = parse_spec(
      "scenario: course\nparameters: {weights: [w1.json], world.terrain.course: [mixed, "
      "my.yaml]}\n",
      "s.yaml", dir);
  const auto grid = expand_grid(p);
  EXPECT_EQ(point_config(p, grid[0])["weights"].as<std::string>(), (dir / "w1.json").string());
  EXPECT_EQ(point_config(p, grid[0])["world"]["terrain"]["course"].as<std::string>(), "mixed");
  EXPECT_EQ(point_config(p, grid[1])["world"]["terrain"]["course"].as<std::string>(),
            (dir / "my.yaml").string());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace neurohex::sweep
