// The course scenario end to end (short runs, template forward model, no weights needed):
// `--gait auto` cannot know the course: two courses that differ only beyond what the robot
// can sense give identical commands until it can sense the difference; the summary's sections
// and gait changes; the series' gait and backbone-mode columns.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "neurohex/experiment/course.hpp"
#include "neurohex/experiment/runner.hpp"

namespace neurohex::experiment {
namespace {

constexpr double kDifferAtM = 0.8;  // where the two courses part

std::string write_course(const std::string& name, const std::string& second) {
  const auto path = std::filesystem::temp_directory_path() / (name + ".yaml");
  std::ofstream(path) << "sections:\n  - {kind: flat, length_m: 0.8}\n  - " << second
                      << "\n  - {kind: flat, length_m: 1.0}\n";
  return path.string();
}

RunConfig auto_config(const std::string& course, long long steps) {
  RunConfig c;
  c.scenario = sim::TerrainKind::Course;
  c.world.terrain.course = course;
  c.gait = "auto";
  c.steps = steps;
  c.seed = 2;
  c.agent.forward_model.predictor = control::Predictor::Template;
  return c;
}

std::vector<std::string> rows(const std::string& csv) {
  std::vector<std::string> out;
  std::stringstream ss(csv);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

// Column value of a CSV row.
double column(const std::string& header, const std::string& row, const std::string& name) {
  std::stringstream hs(header), rs(row);
  std::string h, v;
  while (std::getline(hs, h, ',') && std::getline(rs, v, ',')) {
    if (h == name) return std::stod(v);
  }
  return 0.0;
}

TEST(CourseAuto, CoursesThatDifferBeyondSensingGiveIdenticalCommandsUntilSensed) {
  constexpr long kSteps = 1500;
  const RunResult a = run_scenario(auto_config(write_course("beyond_a",
                                                            "{kind: obstacle, height_m: 0.1, "
                                                            "depth_m: 0.3}"),
                                               kSteps));
  const RunResult b =
      run_scenario(auto_config(write_course("beyond_b", "{kind: gap, width_m: 0.3}"), kSteps));
  const auto ra = rows(a.series_csv), rb = rows(b.series_csv);
  ASSERT_EQ(ra.size(), rb.size());
  // The robot can sense the obstacle once its range sensors (on the front face, 0.4 m range)
  // reach it, and the gap once a front foot is over it: both ≥ 0.3 m before the rear CoM is.
  const double sense_x = kDifferAtM - 0.3 - 0.4 - 0.25;
  std::size_t first_diff = ra.size();
  for (std::size_t i = 1; i < ra.size(); ++i) {
    if (ra[i] != rb[i]) {
      first_diff = i;
      break;
    }
  }
  ASSERT_LT(first_diff, ra.size()) << "the courses must give different runs at some point";
  const double x = column(ra[0], ra[first_diff], "x_m");
  EXPECT_GT(first_diff, 200u);
  EXPECT_GE(x, sense_x) << "commands differed at step " << first_diff << " with the rear CoM at "
                        << x << " m, before the difference at " << kDifferAtM
                        << " m could be sensed";
  EXPECT_EQ(a.summary.at("gait"), "auto");
  EXPECT_TRUE(a.summary.at("gait_changes").is_array());
  ASSERT_EQ(a.summary.at("terrain").at("sections").size(), 3u);
  EXPECT_NE(ra[0].find(",gait,backbone_mode"), std::string::npos);
}

}  // namespace
}  // namespace neurohex::experiment
