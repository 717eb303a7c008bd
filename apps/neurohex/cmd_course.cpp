/// `neurohex course`: auto against each fixed gait and the oracle on one course.
///   neurohex course --course FILE|PRESET [--seeds K] [--seed S] [--weights FILE] [--json]
///                   [--variants auto,oracle,wave,…] [--threads N]
///   neurohex course --course FILE|PRESET --overview FILE.png   (a picture, no runs)
/// Exit 0 = compared, 2 = bad input.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/course.hpp"
#include "neurohex/experiment/weights_sensor_check.hpp"
#include "neurohex/render/png_writer.hpp"
#include "neurohex/render/renderer.hpp"

namespace neurohex::cli {
namespace {

struct CourseArgs {
  std::string course;
  std::string weights;
  int seeds = 5;
  std::optional<long long> seed;
  std::vector<std::string> variants;
  int threads = 2;
  bool json = false;
  std::string overview;
};

// Overview camera [choose]: from the robot's right, far enough to frame the whole course.
constexpr double kOverviewElevationDeg = -20.0;
constexpr double kOverviewMarginM = 1.0;
constexpr int kOverviewWidth = 1600;
constexpr int kOverviewHeight = 600;

void write_overview(const experiment::RunConfig& base, const std::string& file) {
  sim::WorldParams wp = base.world;
  wp.terrain.kind = sim::TerrainKind::Course;
  sim::World world(wp);
  world.reset(static_cast<std::uint64_t>(base.seed));
  const sim::TerrainLayout l = world.layout();
  render::CameraParams cam;
  cam.mode = render::CameraMode::Fixed;
  cam.azimuth_deg = 90.0;
  cam.elevation_deg = kOverviewElevationDeg;
  cam.lookat = {l.feature_end_x_m / 2, 0.0, 0.0};
  cam.distance_m = 0.6 * (l.feature_end_x_m + 2 * kOverviewMarginM);
  render::Renderer renderer(world.model(), kOverviewWidth, kOverviewHeight);
  renderer.upload_height_fields(world.model());
  render::write_png(file, renderer.render(world.model(), world.data(), cam));
}

void run(const CourseArgs& a) {
  experiment::CourseComparisonConfig c;
  c.base.scenario = sim::TerrainKind::Course;
  c.base.world.terrain.course = a.course;
  c.base.weights = a.weights;
  if (a.seed) {
    c.seeds = {*a.seed};
  } else {
    for (int s = 1; s <= a.seeds; ++s) c.seeds.push_back(s);
  }
  if (!a.variants.empty()) c.variants = a.variants;
  c.threads = a.threads;
  if (!a.overview.empty()) {  // a picture of the course, no runs (the World validates it)
    write_overview(c.base, a.overview);
    fmt::print(stderr, "wrote {}\n", a.overview);
    set_exit_code(kExitOk);
    return;
  }
  c.validate("course");
  experiment::warn_on_weights_mismatch(c.base.weights, c.base.world.sensors, c.base.agent);
  const auto results = experiment::compare_course(c);
  if (a.json) {
    std::cout << experiment::course_comparison_json(results).dump(2) << "\n";
  } else {
    fmt::print("course {} on {} seed(s):\n", a.course, c.seeds.size());
    fmt::print("  {:<12} {:>9} {:>11} {:>10} {:>6} {:>8}\n", "variant", "successes", "median time",
               "distance", "falls", "changes");
    for (const auto& r : results) {
      fmt::print("  {:<12} {:>5}/{:<3} {:>11} {:>8.2f} m {:>6} {:>8.1f}\n", r.variant, r.successes,
                 r.runs, r.median_time_s ? fmt::format("{:.1f} s", *r.median_time_s) : "-",
                 r.median_distance_m, r.falls, r.mean_gait_changes);
    }
  }
  set_exit_code(kExitOk);
}

Registration reg{[](CLI::App& app) {
  auto a = std::make_shared<CourseArgs>();
  auto* sub = app.add_subcommand(
      "course", "Compare --gait auto, each fixed gait and the terrain oracle on a course");
  sub->add_option("--course", a->course, "a preset (mixed, hills) or a course YAML file")
      ->required();
  sub->add_option("--weights", a->weights, "trained forward models (from 'neurohex train')");
  sub->add_option("--seeds", a->seeds, "seeds 1…K (default 5)")->check(CLI::Range(1, 1000));
  sub->add_option("--seed", a->seed, "one seed only")->check(CLI::Range(0LL, 1LL << 62));
  sub->add_option("--variants", a->variants,
                  "auto, oracle and gait names (default: auto oracle wave tetrapod caterpillar)")
      ->delimiter(',');
  sub->add_option("--threads", a->threads, "runs at once (default 2)")->check(CLI::Range(1, 64));
  sub->add_option("--overview", a->overview,
                  "only render the whole course (the first seed's fields) as PNG");
  sub->add_flag("--json", a->json, "print the result as JSON keyed by variant");
  sub->callback([a] { run(*a); });
}};

}  // namespace
}  // namespace neurohex::cli
