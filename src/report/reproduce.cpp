// `neurohex reproduce`: the pipeline. Stages fill typed Results → claims → figures → report.md.
#include "neurohex/report/reproduce.hpp"

#include <fmt/format.h>

#include <chrono>

#include "neurohex/control/weights_file.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/report/claims.hpp"
#include "neurohex/report/figures.hpp"
#include "neurohex/report/format.hpp"
#include "neurohex/report/markdown.hpp"
#include "neurohex/report/stages.hpp"

namespace neurohex::report {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRealDataSet = "amos2-tetrapod-ctr-footcontact";  // R1, tetrapod
constexpr std::size_t kMinSimSamples = 10;  // fewer: the simulated run is too short for Fig. 3

/// Bad options fail here, before any work.
void check_options(const ReproduceOptions& o) {
  if (o.out.empty()) throw InputError("reproduce: --out is required");
  if (!o.weights.empty()) {
    if (!fs::exists(o.weights))
      throw InputError(
          fmt::format("--weights {}: not found (make it with 'neurohex train --out "
                      "{}', or leave --weights out to train)",
                      o.weights, o.weights));
    (void)control::load_weights(o.weights);  // a corrupt or mismatched file fails now
    (void)read_training_files(o.weights);
  }
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec)
    throw InputError(fmt::format("--out {}: cannot create: {}", o.out.string(), ec.message()));
  require_writable(o.out / "report.md");
}

void run_stages(const ReproduceOptions& o, const StageContext& ctx, Results& r) {
  if (o.weights.empty()) {
    r.weights = train_weights(ctx, r.train);
  } else {
    r.weights = o.weights;
    r.train = read_training_files(o.weights);
    progress_line(o.progress, "using the weights " + r.weights);
  }
  r.fig4 = fig4_training(ctx);
  progress_line(o.progress, "Fig. 5: flat runs per gait");
  std::vector<double> sim_in, sim_tg;
  r.fig5 = fig5_traces(r.weights, ctx, sim_in, sim_tg);
  const fs::path real = resolve_data_dir(o) / kRealDataSet;
  r.fig3_real = fig3_recording(real, ctx);
  if (r.fig3_real.empty())
    r.notes.push_back("Fig. 3 on the real data skipped: " + real.string() + " not found");
  if (sim_in.size() > kMinSimSamples) {
    progress_line(o.progress, "Fig. 3 on the simulated R1 leg");
    r.fig3_sim = fig3_sweeps(sim_in, sim_tg, ctx.settings, ctx.threads);
  }
  progress_line(o.progress, "Fig. 6: the gap run");
  r.fig6 = fig6_trace(r.weights, ctx.settings);
  for (const auto s :
       {sim::TerrainKind::Obstacle, sim::TerrainKind::Stairs, sim::TerrainKind::Uneven}) {
    progress_line(o.progress, fmt::format("Fig. 7: snapshots of {}", sim::terrain_name(s)));
    r.fig7.push_back(fig7_snapshots(s, r.weights, ctx));
    if (r.fig7.back().error)
      r.notes.push_back(fmt::format("fig7_{} skipped: rendering failed: {}", sim::terrain_name(s),
                                    *r.fig7.back().error));
  }
  r.table = ablation_rows(r.weights, ctx);
  r.matrix = matrix_rows(r.weights, ctx);
  if (ctx.settings.course_seeds > 0) r.course = course_results(r.weights, ctx);
  if (ctx.settings.adapt_seeds > 0) r.adapt = adapt_comparison(r.weights, ctx);
  if (ctx.settings.earn_seeds > 0) r.earn = earn_comparison(r.weights, ctx);
  if (ctx.settings.limits) {
    r.limits = limit_rows(r.weights, ctx);
  } else {
    r.notes.push_back("limits skipped in this mode");
  }
}

}  // namespace

ReproduceOutcome reproduce(const ReproduceOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  check_options(o);
  const auto settings = ReproduceSettings::for_mode(o.mode);
  Results r;
  run_stages(o, StageContext{settings, o.threads, o.progress, o.out}, r);
  const auto claims = evaluate_claims(r, settings);
  write_file_atomically(o.out / "ablations.csv", run_rows_csv(r.table));
  write_file_atomically(o.out / "gait_matrix.csv", run_rows_csv(r.matrix));
  const PlotTool tool{o.python, resolve_plots_dir(o)};
  std::vector<WrittenFigure> written;
  ReproduceOutcome out;
  for (const auto& f : figures_of(r)) {
    written.push_back(write_figure(f, o.out, tool, r.notes));
    out.figures += written.back().plotted;
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_file_atomically(
      o.out / "report.md",
      render_report(r, settings, claims, written, ReportRun{o.mode, o.threads, out.wall_time_s}));
  progress_line(o.progress, "wrote " + (o.out / "report.md").string());
  out.claims = static_cast<int>(claims.size());
  for (const auto& c : claims) out.claims_held += c.holds == Verdict::Yes;
  out.notes = r.notes;
  return out;
}

}  // namespace neurohex::report
