// The course stage of `neurohex reproduce`: `--gait auto` against the fixed gaits and the
// terrain oracle, as `neurohex course` runs them.
#include <fmt/format.h>

#include "neurohex/report/format.hpp"
#include "neurohex/report/stages.hpp"

namespace neurohex::report {

std::vector<experiment::CourseVariantResult> course_results(const std::string& weights,
                                                            const StageContext& ctx) {
  experiment::CourseComparisonConfig c;
  c.base.scenario = sim::TerrainKind::Course;
  c.base.world.terrain.course = ctx.settings.course_preset;
  c.base.weights = weights;
  if (ctx.settings.run_steps_cap > 0) c.base.steps = ctx.settings.run_steps_cap;
  for (int k = 1; k <= ctx.settings.course_seeds; ++k) c.seeds.push_back(k);
  c.threads = ctx.threads;
  c.validate("reproduce");
  progress_line(ctx.progress,
                fmt::format("course {}: {} variants × {} seed(s)", ctx.settings.course_preset,
                            c.variants.size(), c.seeds.size()));
  return experiment::compare_course(c);
}

}  // namespace neurohex::report
