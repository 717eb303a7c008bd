/// `neurohex reproduce`: every experiment of the paper into DIR/report.md (figures, CSVs, tables).
///   neurohex reproduce [--quick] --out DIR [--weights W.json] [--threads N]
/// Trains the forward models into DIR/weights.json when --weights is not given.
/// Exit 0 = report written, 2 = bad input.
#include <fmt/format.h>

#include <string>

#include "command.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/weights_sensor_check.hpp"
#include "neurohex/report/reproduce.hpp"

namespace neurohex::cli {
namespace {

struct ReproduceArgs {
  bool quick = false;
  bool smoke = false;
  std::string out;
  std::string weights;
  int threads = 2;
};

void run(const ReproduceArgs& a) {
  report::ReproduceOptions o;
  o.out = a.out;
  o.weights = a.weights;
  o.threads = a.threads;
  o.mode = a.smoke   ? report::ReproduceMode::Smoke
           : a.quick ? report::ReproduceMode::Quick
                     : report::ReproduceMode::Full;
  experiment::warn_on_weights_sensor_mismatch(o.weights, sim::SensorParams{});
  const auto r = report::reproduce(o);
  fmt::print("wrote {}/report.md: {} figures, {} of {} claims hold, {:.0f} s\n", a.out, r.figures,
             r.claims_held, r.claims, r.wall_time_s);
  for (const auto& n : r.notes) fmt::print("  note: {}\n", n);
  set_exit_code(kExitOk);
}

Registration reg{[](CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  auto* sub = app.add_subcommand(
      "reproduce", "Run the paper's experiments (Fig. 3-7, ablations, limits) into DIR/report.md");
  sub->add_flag("--quick", a->quick, "fewer trials and seeds (≤ 10 min on 2 cores)");
  sub->add_flag("--smoke", a->smoke, "tiny settings that only test the report's structure")
      ->group("");
  sub->add_option("--out", a->out, "report folder")->required();
  sub->add_option("--weights", a->weights, "trained forward models (default: train them)");
  sub->add_option("--threads", a->threads, "runs at once (default 2)")->check(CLI::Range(1, 64));
  sub->callback([a] { run(*a); });
}};

}  // namespace
}  // namespace neurohex::cli
