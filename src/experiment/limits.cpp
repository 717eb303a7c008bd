#include "neurohex/experiment/limits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>

#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"
#include "neurohex/experiment/parallel.hpp"
#include "neurohex/experiment/runner.hpp"

namespace neurohex::experiment {

namespace {

constexpr double kMaxSizeM = 1.0;         // sim/terrain.hpp: gap width ≤ 1 m
constexpr double kMinResolutionM = 1e-4;  // finer than the 0.1 mm the terrain is built with
constexpr int kMaxSeeds = 1000;
constexpr int kMaxThreads = 64;
constexpr int kMaxRounds = 100;

// The grid of the search: index i ↔ lo + i·resolution.
class Grid {
 public:
  Grid(const LimitSearchParams& p, const LimitProbeFn& probe, LimitSearch& out)
      : p_(p), probe_(probe), out_(out) {
    last_ = static_cast<int>(std::lround((p.hi - p.lo) / p.resolution));
  }
  int last() const { return last_; }
  double size(int i) const { return std::min(p_.hi, p_.lo + i * p_.resolution); }
  bool passes(int i) {
    const auto it = cache_.find(i);
    if (it != cache_.end()) return it->second;
    out_.probes.push_back(probe_(size(i)));
    cache_[i] = out_.probes.back().passed;
    return cache_[i];
  }
  // Largest known passing index below i (0 is always known to pass when this is called).
  int known_pass_below(int i) const {
    int best = 0;
    for (const auto& [k, ok] : cache_)
      if (ok && k < i) best = std::max(best, k);
    return best;
  }
  // Smallest known failing index above i (last_ fails when this is called).
  int known_fail_above(int i) const {
    int best = last_;
    for (const auto& [k, ok] : cache_)
      if (!ok && k > i) best = std::min(best, k);
    return best;
  }
  bool any_fail_below(int i) const {
    return std::any_of(cache_.begin(), cache_.end(),
                       [i](const auto& kv) { return !kv.second && kv.first < i; });
  }

 private:
  const LimitSearchParams& p_;
  const LimitProbeFn& probe_;
  LimitSearch& out_;
  int last_ = 0;
  std::map<int, bool> cache_;
};

// Bisection between a passing `good` and a failing `bad`; returns the edge.
int bisect(Grid& g, int good, int bad) {
  while (bad - good > 1) {
    const int mid = good + (bad - good) / 2;
    if (g.passes(mid)) {
      good = mid;
    } else {
      bad = mid;
    }
  }
  return good;
}

}  // namespace

void LimitSearchParams::validate(std::string_view where) const {
  require_in(where, "lo", lo, 0.0, kMaxSizeM);
  require_in(where, "hi", hi, lo, kMaxSizeM, Bounds::OpenLow);
  require_in(where, "resolution", resolution, kMinResolutionM, hi - lo);
  require_in(where, "max_rounds", static_cast<double>(max_rounds), 1.0, kMaxRounds);
}

LimitSearch search_limit(const LimitSearchParams& params, const LimitProbeFn& probe) {
  params.validate("limits.search");
  LimitSearch out;
  Grid g(params, probe, out);
  if (!g.passes(0)) return out;
  if (g.passes(g.last())) {
    out.limit_m = g.size(g.last());
    out.non_monotonic = g.any_fail_below(g.last());
    return out;
  }
  int good = 0;
  int bad = g.last();
  int edge = 0;
  for (int round = 0; round < params.max_rounds; ++round) {
    edge = bisect(g, good, bad);
    const int above = edge + 2;
    if (above < g.last() && g.passes(above)) {  // the failure at edge+1 was isolated
      good = above;
      bad = g.known_fail_above(above);
      continue;
    }
    const int below = edge - 1;
    if (below >= 0 && !g.passes(below)) {  // the success at edge was isolated
      bad = below;
      good = g.known_pass_below(below);
      continue;
    }
    break;
  }
  out.limit_m = g.size(edge);
  out.non_monotonic = g.any_fail_below(edge);
  return out;
}

AblationKind parse_ablation(std::string_view name, std::string_view option) {
  return control::parse_ablation_preset(name, option);
}

std::string_view ablation_kind_name(AblationKind kind) {
  return control::ablation_preset_name(kind);
}

void apply_ablation(AblationKind kind, RunConfig& config) {
  control::apply(kind, config.agent);
}

LimitSearchParams LimitsConfig::defaults_for(sim::TerrainKind scenario) {
  LimitSearchParams p;
  if (scenario == sim::TerrainKind::Obstacle) {
    p.lo = 0.01;
    p.hi = 0.30;
  }
  return p;
}

void LimitsConfig::validate(std::string_view where) const {
  if (base.scenario != sim::TerrainKind::Gap && base.scenario != sim::TerrainKind::Obstacle)
    throw InputError(fmt::format("{}: scenario {}: limits are searched for gap or obstacle only",
                                 where, sim::terrain_name(base.scenario)));
  require_in(where, "seeds", static_cast<double>(seeds), 1.0, kMaxSeeds);
  require_in(where, "threads", static_cast<double>(threads), 1.0, kMaxThreads);
  search.validate(fmt::format("{}.search", where));
  RunConfig probe = base;
  set_limit_size(probe, search.hi);
  probe.validate(where);
  (void)make_agent(probe);  // a missing, corrupt or mismatched weights file fails here
}

void set_limit_size(RunConfig& config, double size_m) {
  if (config.scenario == sim::TerrainKind::Gap) {
    config.world.terrain.gap_width_m = size_m;
  } else {
    config.world.terrain.obstacle_height_m = size_m;
  }
}

LimitProbe probe_size(const RunConfig& config, double size_m, int seeds, int threads) {
  RunConfig sized = config;
  set_limit_size(sized, size_m);
  const std::size_t n = static_cast<std::size_t>(seeds);
  std::vector<int> ran(n, 0);
  std::vector<char> ok(n, 0);  // not vector<bool>: threads write neighbouring slots
  std::vector<std::optional<double>> times(n);
  std::atomic<bool> failed{false};
  // A failed seed settles the probe: the seeds not yet started are skipped.
  parallel_for(
      n, std::min(threads, seeds),
      [&](std::size_t i) {
        RunConfig c = sized;
        c.seed = static_cast<long long>(i) + 1;
        RunOptions opt;
        opt.record_series = false;
        opt.stop_on_success = true;
        opt.stop_on_flip = true;
        const RunResult r = run_scenario(c, opt);
        ran[i] = 1;
        ok[i] = r.status == "ok" && r.success.value_or(false);
        times[i] = r.success_time_s;
        if (!ok[i]) failed = true;
      },
      &failed);
  LimitProbe p;
  p.size_m = size_m;
  p.passed = !failed;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ran[i]) continue;
    p.seeds.push_back(static_cast<long long>(i) + 1);
    p.successes.push_back(ok[i] != 0);
    p.times_s.push_back(times[i]);
  }
  return p;
}

namespace {

LimitSearch search_one(const LimitsConfig& config, AblationKind kind, bool progress) {
  RunConfig c = config.base;
  apply_ablation(kind, c);
  return search_limit(config.search, [&](double size) {
    const auto t0 = std::chrono::steady_clock::now();
    LimitProbe p = probe_size(c, size, config.seeds, config.threads);
    if (progress) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fmt::print(stderr, "limits {} {}: {:.3f} m {} ({:.1f} s)\n", sim::terrain_name(c.scenario),
                 ablation_kind_name(kind), size, p.passed ? "passed" : "failed", s);
    }
    return p;
  });
}

nlohmann::json probe_json(const LimitProbe& p) {
  nlohmann::json seeds = nlohmann::json::array();
  for (std::size_t i = 0; i < p.seeds.size(); ++i) {
    seeds.push_back({{"seed", p.seeds[i]},
                     {"success", static_cast<bool>(p.successes[i])},
                     {"time_s", p.times_s[i] ? nlohmann::json(*p.times_s[i]) : nlohmann::json()}});
  }
  return {{"size_m", p.size_m}, {"passed", p.passed}, {"seeds", seeds}};
}

nlohmann::json search_json(const LimitSearch& s) {
  nlohmann::json probes = nlohmann::json::array();
  for (const auto& p : s.probes) probes.push_back(probe_json(p));
  return {{"limit_m", s.limit_m ? nlohmann::json(*s.limit_m) : nlohmann::json()},
          {"non_monotonic", s.non_monotonic},
          {"probes", probes}};
}

nlohmann::json ratio(const std::optional<double>& limit, double reference) {
  return limit ? nlohmann::json(*limit / reference) : nlohmann::json();
}

}  // namespace

LimitsResult find_limits(const LimitsConfig& config, bool progress) {
  config.validate("limits");
  const auto t0 = std::chrono::steady_clock::now();
  LimitsResult r;
  r.reference_length_m = config.base.scenario == sim::TerrainKind::Gap ? kBodyLengthM : kLegLengthM;
  r.adaptive = search_one(config, AblationKind::Full, progress);
  r.ablation = search_one(config, config.ablation, progress);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

nlohmann::json LimitsResult::to_json(const LimitsConfig& config) const {
  const auto lim = [](const LimitSearch& s) {
    return s.limit_m ? nlohmann::json(*s.limit_m) : nlohmann::json();
  };
  nlohmann::json j;
  j["scenario"] = std::string(sim::terrain_name(config.base.scenario));
  j["gait"] = std::string(cpg::gait_name(config.base.resolved_gait()));
  j["seeds"] = config.seeds;
  j["ablation"] = std::string(ablation_kind_name(config.ablation));
  j["range_m"] = {config.search.lo, config.search.hi};
  j["resolution_m"] = config.search.resolution;
  j["adaptive_limit_m"] = lim(adaptive);
  j["ablation_limit_m"] = lim(ablation);
  j["reference_length_m"] = reference_length_m;
  j["adaptive_ratio"] = ratio(adaptive.limit_m, reference_length_m);
  j["ablation_ratio"] = ratio(ablation.limit_m, reference_length_m);
  j["margin_m"] = adaptive.limit_m && ablation.limit_m
                      ? nlohmann::json(*adaptive.limit_m - *ablation.limit_m)
                      : nlohmann::json();
  j["adaptive"] = search_json(adaptive);
  j["ablation_search"] = search_json(ablation);
  j["wall_time_s"] = wall_time_s;
  return j;
}

}  // namespace neurohex::experiment
