#include "neurohex/experiment/course.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "neurohex/core/error.hpp"
#include "neurohex/experiment/course_agents.hpp"
#include "neurohex/experiment/runner.hpp"

namespace neurohex::experiment {

namespace {

constexpr int kMaxThreads = 64;

double median(std::vector<double> v) {
  std::ranges::sort(v);
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

RunResult run_oracle(const RunConfig& c) {
  const control::GaitSelectorParams& gaits = c.gait_selector;  // the same gaits as auto
  OracleAgent oracle(make_adaptive_agent(c, gaits.cruise_gait),
                     sim::load_course(c.world.terrain.course), gaits);
  RunOptions o;
  o.record_series = false;
  o.stop_on_success = o.stop_on_flip = true;
  o.observer = &oracle;
  return run_scenario(c, oracle, o);
}

CourseVariantResult summarise(const std::string& variant, std::vector<CourseRun> runs) {
  CourseVariantResult r;
  r.variant = variant;
  r.runs = static_cast<int>(runs.size());
  std::vector<double> times, distances;
  double changes = 0.0;
  for (const auto& run : runs) {
    if (run.success) {
      ++r.successes;
      times.push_back(run.time_s);
    }
    if (run.flipped) ++r.falls;
    distances.push_back(run.distance_m);
    changes += run.gait_changes;
  }
  if (!times.empty()) r.median_time_s = median(times);
  if (!distances.empty()) r.median_distance_m = median(distances);
  r.mean_gait_changes = runs.empty() ? 0.0 : changes / static_cast<double>(runs.size());
  r.per_seed = std::move(runs);
  return r;
}

}  // namespace

void CourseComparisonConfig::validate(std::string_view where) const {
  const std::string w(where);
  if (base.scenario != sim::TerrainKind::Course)
    throw InputError(w + ": the scenario must be course");
  base.validate(w);
  if (seeds.empty()) throw InputError(w + ": no seeds");
  if (variants.empty()) throw InputError(w + ": no variants");
  for (const auto& v : variants) {
    if (v == "auto" || v == "oracle") continue;
    cpg::parse_gait(v);  // InputError listing the gaits
  }
  if (threads < 1 || threads > kMaxThreads) {
    throw InputError(fmt::format("{}: threads = {} is outside [1, {}]", w, threads, kMaxThreads));
  }
}

CourseRun run_course_variant(const RunConfig& base, const std::string& variant, long long seed) {
  RunConfig c = base;
  c.seed = seed;
  c.gait = variant == "oracle" ? "" : variant;
  RunResult r;
  if (variant == "oracle") {
    r = run_oracle(c);
  } else {
    RunOptions o;
    o.record_series = false;
    o.stop_on_success = o.stop_on_flip = true;
    r = run_scenario(c, o);
  }
  CourseRun run;
  run.variant = variant;
  run.seed = seed;
  run.success = r.success.value_or(false);
  run.flipped = r.flipped;
  run.status = r.status;
  run.time_s = r.success_time_s.value_or(r.sim_time_s);
  run.distance_m = r.metrics.distance_m;
  run.rear_x_m = r.metrics.rear_com_final_m[0];
  const auto& s = r.summary;
  run.gait_changes = s.contains("gait_changes") ? static_cast<int>(s["gait_changes"].size()) : 0;
  for (const auto& sec : s["terrain"]["sections"])
    run.sections_passed += !sec["passed_at_s"].is_null();
  run.cpu_realtime_factor = s.value("cpu_realtime_factor", 0.0);
  return run;
}

std::vector<CourseVariantResult> compare_course(const CourseComparisonConfig& config) {
  config.validate("course");
  struct Job {
    std::size_t variant;
    long long seed;
  };
  std::vector<Job> jobs;
  for (std::size_t v = 0; v < config.variants.size(); ++v) {
    for (const long long s : config.seeds) jobs.push_back({v, s});
  }
  std::vector<CourseRun> done(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::string error;
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      try {
        done[i] = run_course_variant(config.base, config.variants[jobs[i].variant], jobs[i].seed);
      } catch (const std::exception& e) {
        const std::lock_guard lock(error_mutex);
        if (error.empty()) error = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::min<int>(config.threads, static_cast<int>(jobs.size()));
  for (int t = 0; t < n; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!error.empty()) throw InputError(error);
  std::vector<CourseVariantResult> out;
  for (std::size_t v = 0; v < config.variants.size(); ++v) {
    std::vector<CourseRun> runs;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      if (jobs[i].variant == v) runs.push_back(done[i]);
    }
    out.push_back(summarise(config.variants[v], std::move(runs)));
  }
  return out;
}

nlohmann::json course_comparison_json(const std::vector<CourseVariantResult>& results) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& r : results) {
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& run : r.per_seed) {
      runs.push_back({{"seed", run.seed},
                      {"success", run.success},
                      {"flipped", run.flipped},
                      {"status", run.status},
                      {"time_s", run.time_s},
                      {"distance_m", run.distance_m},
                      {"rear_x_m", run.rear_x_m},
                      {"gait_changes", run.gait_changes},
                      {"sections_passed", run.sections_passed},
                      {"cpu_realtime_factor", run.cpu_realtime_factor}});
    }
    j[r.variant] = {{"successes", r.successes},
                    {"runs", r.runs},
                    {"median_time_s",
                     r.median_time_s ? nlohmann::json(*r.median_time_s) : nlohmann::json(nullptr)},
                    {"median_distance_m", r.median_distance_m},
                    {"falls", r.falls},
                    {"mean_gait_changes", r.mean_gait_changes},
                    {"runs_detail", runs}};
  }
  return j;
}

}  // namespace neurohex::experiment
