// The adaptation stages of `neurohex reproduce`: a body or sensor change run with the
// variants of `neurohex adapt` (docs/adaptation.md), on flat ground and on a course.
#include <fmt/format.h>

#include "neurohex/report/format.hpp"
#include "neurohex/report/stages.hpp"
#include "neurohex/sim/changes.hpp"

namespace neurohex::report {

namespace {

AdaptRun run_comparison(experiment::AdaptRequest req, const StageContext& ctx,
                        const std::string& what) {
  req.jobs = ctx.threads;
  req.base.validate("reproduce");
  progress_line(ctx.progress,
                fmt::format("adaptation: {} on {}, {} variants × {} seed(s)", what,
                            sim::terrain_name(req.base.scenario), req.variants.size(), req.seeds));
  AdaptRun run{req, experiment::run_adapt(req)};
  return run;
}

}  // namespace

AdaptRun adapt_comparison(const std::string& weights, const StageContext& ctx) {
  const auto& s = ctx.settings;
  experiment::AdaptRequest req;
  req.base.scenario = sim::TerrainKind::Flat;
  req.base.gait = "tetrapod";  // the yardstick walk, as `neurohex adapt` on flat
  req.base.steps = s.adapt_steps;
  req.base.weights = weights;
  req.base.world.changes = {s.adapt_change};
  req.seeds = s.adapt_seeds;
  const auto change = sim::parse_change(s.adapt_change, "reproduce.adapt_change");
  if (change.leg) req.trace_leg = leg_index(*change.leg);
  return run_comparison(req, ctx, s.adapt_change);
}

AdaptRun earn_comparison(const std::string& weights, const StageContext& ctx) {
  const auto& s = ctx.settings;
  experiment::AdaptRequest req;
  req.base.scenario = sim::TerrainKind::Course;
  req.base.world.terrain.course = s.course_preset;
  req.base.gait = std::string(experiment::kAutoGait);
  if (s.run_steps_cap > 0) req.base.steps = s.run_steps_cap;
  req.base.weights = weights;
  req.base.world.changes = {s.earn_change};
  req.seeds = s.earn_seeds;
  req.variants = {"gated", "frozen", "template"};
  return run_comparison(req, ctx, s.earn_change);
}

}  // namespace neurohex::report
