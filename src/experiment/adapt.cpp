#include "neurohex/experiment/adapt.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/adaptive_agent.hpp"
#include "neurohex/experiment/course_agents.hpp"
#include "neurohex/experiment/runner.hpp"

namespace neurohex::experiment {

namespace {

using Json = nlohmann::json;

/// A window whose target hardly varies (a lifted leg's foot reads 0 throughout) is normalised
/// by this instead of its std, so a constant target that is predicted well still scores low
/// [choose: a quarter of the signal's ±1 range].
constexpr double kStdFloor = 0.25;

/// What one step left, per leg.
struct StepRecord {
  std::array<float, kLegCount> target{};
  std::array<float, kLegCount> prediction{};
  std::array<float, kLegCount> filtered_error{};
  std::array<std::uint8_t, kLegCount> flags{};  ///< 1 searching, 2 elevate, 4 gate, 8 learning
  bool backbone = false;
};

class Recorder final : public StepObserver {
 public:
  explicit Recorder(const AdaptiveAgent& agent, long steps) : agent_(agent) {
    records.reserve(static_cast<std::size_t>(steps));
  }
  void on_step(sim::World&, long step) override {
    if (step == 0) return;
    const auto& t = agent_.controller().telemetry();
    const auto& jp = agent_.controller().params().cpg.joints;
    StepRecord r;
    for (std::size_t i = 0; i < kLegCount; ++i) {
      const auto& l = t.legs[i];
      r.target[i] = static_cast<float>(l.fm.target);
      r.prediction[i] = static_cast<float>(l.fm.prediction);
      r.filtered_error[i] = static_cast<float>(l.fm.filtered_error);
      r.flags[i] =
          static_cast<std::uint8_t>((l.reflex.searching ? 1 : 0) | (l.reflex.elevate ? 2 : 0) |
                                    (l.gate_open ? 4 : 0) | (l.learning ? 8 : 0));
    }
    r.backbone =
        t.gap_phase != control::GapPhase::Idle || std::abs(t.bj_command - jp.bj_normal) > 1e-9;
    records.push_back(r);
  }
  std::vector<StepRecord> records;

 private:
  const AdaptiveAgent& agent_;
};

std::optional<double> nrmse(const std::vector<StepRecord>& rec, std::size_t leg, long from,
                            long to) {
  from = std::max(0L, from);
  to = std::min(static_cast<long>(rec.size()), to);
  if (to - from < 2) return std::nullopt;
  double sum = 0.0, sum2 = 0.0, err2 = 0.0;
  for (long t = from; t < to; ++t) {
    const auto& r = rec[static_cast<std::size_t>(t)];
    sum += r.target[leg];
    sum2 += static_cast<double>(r.target[leg]) * r.target[leg];
    const double e = static_cast<double>(r.target[leg]) - r.prediction[leg];
    err2 += e * e;
  }
  const double n = static_cast<double>(to - from);
  const double var = std::max(0.0, sum2 / n - (sum / n) * (sum / n));
  return std::sqrt(err2 / n) / std::max(std::sqrt(var), kStdFloor);
}

/// First step from `onset` on after which every leg's rolling NRMSE stays ≤ the threshold.
std::optional<double> readapt_time(const std::vector<StepRecord>& rec, long onset,
                                   const AdaptMetricParams& p) {
  const long w = std::lround(p.rolling_s * kControlRateHz);
  const long n = static_cast<long>(rec.size());
  long last_bad = -1;  // last window end (exclusive) with a leg above the threshold
  for (long end = std::max(onset + w, w); end <= n; ++end) {
    for (std::size_t i = 0; i < kLegCount; ++i) {
      const auto v = nrmse(rec, i, end - w, end);
      if (v && *v > p.readapt_nrmse) {
        last_bad = end;
        break;
      }
    }
  }
  if (last_bad == n) return std::nullopt;
  // Good from the window after last_bad on: the re-adaptation time is that window's end.
  const long good_end = last_bad < 0 ? std::max(onset + w, w) : last_bad + 1;
  return std::max(0.0, static_cast<double>(good_end - onset) / kControlRateHz);
}

double events_per_min(const std::vector<StepRecord>& rec, long from, long to) {
  from = std::max(1L, from);
  to = std::min(static_cast<long>(rec.size()), to);
  if (to <= from) return 0.0;
  long events = 0;
  for (long t = from; t < to; ++t) {
    const auto& r = rec[static_cast<std::size_t>(t)];
    const auto& q = rec[static_cast<std::size_t>(t - 1)];
    for (std::size_t i = 0; i < kLegCount; ++i) {
      for (const std::uint8_t bit : {std::uint8_t{1}, std::uint8_t{2}}) {
        if ((r.flags[i] & bit) && !(q.flags[i] & bit)) ++events;
      }
    }
    if (r.backbone && !q.backbone) ++events;
  }
  return static_cast<double>(events) / (static_cast<double>(to - from) / kControlRateHz / 60.0);
}

std::string series_csv(const std::vector<StepRecord>& rec) {
  std::string s = "t_s";
  for (const Leg leg : kAllLegs) {
    const auto n = leg_name(leg);
    s += fmt::format(",d.{0},pred.{0},ebar.{0},searching.{0},elevate.{0},gate.{0},learning.{0}", n);
  }
  s += ",backbone\n";
  for (std::size_t t = 0; t < rec.size(); ++t) {
    const auto& r = rec[t];
    s += fmt::format("{:.4f}", static_cast<double>(t + 1) / kControlRateHz);
    for (std::size_t i = 0; i < kLegCount; ++i) {
      s += fmt::format(",{:.4g},{:.4g},{:.4g},{},{},{},{}", r.target[i], r.prediction[i],
                       r.filtered_error[i], r.flags[i] & 1, (r.flags[i] >> 1) & 1,
                       (r.flags[i] >> 2) & 1, (r.flags[i] >> 3) & 1);
    }
    s += fmt::format(",{}\n", r.backbone ? 1 : 0);
  }
  return s;
}

double onset_of(const RunConfig& c) {
  double onset = 1e300;
  for (const auto& s : c.world.changes) onset = std::min(onset, sim::parse_change(s, "").onset_s);
  return onset;
}

std::vector<int> changed_legs(const RunConfig& c) {
  std::vector<int> legs;
  for (const auto& s : c.world.changes) {
    const auto ch = sim::parse_change(s, "");
    if (ch.leg) {
      legs.push_back(leg_index(*ch.leg));
    } else {
      legs.clear();
      for (int i = 0; i < kLegCount; ++i) legs.push_back(i);
      break;
    }
  }
  std::sort(legs.begin(), legs.end());
  legs.erase(std::unique(legs.begin(), legs.end()), legs.end());
  return legs;
}

LegTrace leg_trace(const std::vector<StepRecord>& rec, std::size_t leg) {
  LegTrace t;
  for (const auto& r : rec) {
    t.target.push_back(r.target[leg]);
    t.prediction.push_back(r.prediction[leg]);
    t.filtered_error.push_back(r.filtered_error[leg]);
    t.searching.push_back(r.flags[leg] & 1);
    t.elevate.push_back((r.flags[leg] >> 1) & 1);
    t.gate_open.push_back((r.flags[leg] >> 2) & 1);
  }
  return t;
}

AdaptSeedResult run_one(const AdaptRequest& req, const std::string& variant, long long seed,
                        double onset_s) {
  const RunConfig c = adapt_variant_config(req.base, variant, seed);
  auto agent_ptr = make_agent(c);
  // --gait auto: the selector wraps the adaptive agent whose controller is measured.
  const auto* switching = dynamic_cast<const SwitchingAgent*>(agent_ptr.get());
  const auto* agent = switching != nullptr ? &switching->inner()
                                           : dynamic_cast<const AdaptiveAgent*>(agent_ptr.get());
  if (agent == nullptr) throw InputError("adapt: the variant '" + variant + "' has no controller");
  const long steps = static_cast<long>(c.resolved_steps());
  Recorder rec(*agent, steps);
  RunOptions opt;
  opt.record_series = false;
  opt.observer = &rec;
  // As `neurohex run` does: a terrain run ends at its goal (walking on, the robot leaves the
  // terrain's far end and falls: no success), and a flipped robot cannot succeed any more.
  opt.stop_on_success = true;
  opt.stop_on_flip = true;
  const RunResult r = run_scenario(c, *agent_ptr, opt);
  const auto& p = req.metrics;
  const long onset = std::lround(onset_s * kControlRateHz);
  const long n = static_cast<long>(rec.records.size());
  const long w = std::lround(p.window_s * kControlRateHz);
  AdaptSeedResult out;
  for (std::size_t i = 0; i < kLegCount; ++i) {
    if (onset > p.warmup_steps) out.nrmse_before[i] = nrmse(rec.records, i, p.warmup_steps, onset);
    out.nrmse_first_10s[i] = nrmse(rec.records, i, onset, onset + w);
    out.nrmse_last_10s[i] = nrmse(rec.records, i, n - w, n);
  }
  out.readapt_s = readapt_time(rec.records, onset, p);
  out.events_per_min_before = events_per_min(rec.records, p.warmup_steps, onset);
  out.events_per_min_after =
      events_per_min(rec.records, n - std::lround(p.events_tail_s * kControlRateHz), n);
  out.distance_m = r.metrics.distance_m;
  out.heading_drift_deg = r.metrics.heading_change_deg;
  out.status = r.status;
  out.success = r.success.value_or(r.status == "ok" && !r.flipped);
  out.cpu_time_s = r.cpu_time_s;
  if (req.trace_leg) out.trace = leg_trace(rec.records, static_cast<std::size_t>(*req.trace_leg));
  if (!req.series_dir.empty()) {
    write_file_atomically(
        std::filesystem::path(req.series_dir) / fmt::format("{}-seed{}.csv", variant, seed),
        series_csv(rec.records));
  }
  return out;
}

std::optional<double> median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

Json opt_json(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json legs_json(const std::array<std::optional<double>, kLegCount>& v) {
  Json j = Json::object();
  for (const Leg leg : kAllLegs) j[std::string(leg_name(leg))] = opt_json(v[leg_index(leg)]);
  return j;
}

Json seed_json(const AdaptSeedResult& r) {
  return {{"nrmse_before", legs_json(r.nrmse_before)},
          {"nrmse_first_10s", legs_json(r.nrmse_first_10s)},
          {"nrmse_last_10s", legs_json(r.nrmse_last_10s)},
          {"readapt_s", opt_json(r.readapt_s)},
          {"events_per_min_before", r.events_per_min_before},
          {"events_per_min_after", r.events_per_min_after},
          {"distance_m", r.distance_m},
          {"heading_drift_deg", r.heading_drift_deg},
          {"success", r.success},
          {"status", r.status}};
}

/// Median over seeds of one optional field; a seed without a value counts as +inf for
/// readapt_s (never re-adapted): the median is null when half or more never did.
std::optional<double> median_of(
    const std::vector<AdaptSeedResult>& rs,
    const std::function<std::optional<double>(const AdaptSeedResult&)>& get, bool missing_is_inf) {
  std::vector<double> v;
  for (const auto& r : rs) {
    const auto x = get(r);
    if (x) {
      v.push_back(*x);
    } else if (missing_is_inf) {
      v.push_back(std::numeric_limits<double>::infinity());
    }
  }
  const auto m = median(v);
  if (m && std::isinf(*m)) return std::nullopt;
  return m;
}

Json median_json(const std::vector<AdaptSeedResult>& rs) {
  auto legs = [&](auto field) {
    std::array<std::optional<double>, kLegCount> out{};
    for (std::size_t i = 0; i < kLegCount; ++i) {
      out[i] = median_of(
          rs, [&](const AdaptSeedResult& r) { return (r.*field)[i]; }, false);
    }
    return legs_json(out);
  };
  auto num = [&](auto field) {
    return opt_json(median_of(
        rs, [&](const AdaptSeedResult& r) { return std::optional<double>(r.*field); }, false));
  };
  long successes = 0;
  for (const auto& r : rs) successes += r.success ? 1 : 0;
  Json j = {{"nrmse_before", legs(&AdaptSeedResult::nrmse_before)},
            {"nrmse_first_10s", legs(&AdaptSeedResult::nrmse_first_10s)},
            {"nrmse_last_10s", legs(&AdaptSeedResult::nrmse_last_10s)},
            {"readapt_s", opt_json(median_of(
                              rs, [](const AdaptSeedResult& r) { return r.readapt_s; }, true))},
            {"events_per_min_before", num(&AdaptSeedResult::events_per_min_before)},
            {"events_per_min_after", num(&AdaptSeedResult::events_per_min_after)},
            {"distance_m", num(&AdaptSeedResult::distance_m)},
            {"heading_drift_deg", num(&AdaptSeedResult::heading_drift_deg)},
            {"success", 2 * successes > static_cast<long>(rs.size())},
            {"successes", successes}};
  return j;
}

}  // namespace

RunConfig adapt_variant_config(const RunConfig& base, const std::string& variant, long long seed) {
  RunConfig c = base;
  c.seed = seed;
  c.learn_online = false;
  c.agent.gate.enabled = false;
  if (variant == "gated" || variant == "unchanged") {
    c.learn_online = true;
    c.agent.gate.enabled = true;
    if (variant == "unchanged") c.world.changes.clear();
  } else if (variant == "always") {
    c.learn_online = true;
  } else if (variant == "template") {
    c.agent.forward_model.predictor = control::Predictor::Template;
  } else if (variant == "pure_cpg") {
    c.agent.ablation.adaptation = false;
  } else if (variant != "frozen") {
    throw InputError(fmt::format(
        "adapt: unknown variant '{}'; valid: gated, frozen, template, always, pure_cpg, unchanged",
        variant));
  }
  return c;
}

AdaptResult run_adapt(const AdaptRequest& req) {
  if (req.base.world.changes.empty()) {
    throw InputError("adapt: --change: at least one change is needed (e.g. foot-gain:L1:0.5@40)");
  }
  if (req.base.weights.empty()) {
    throw InputError(
        "adapt: --weights: every variant starts from trained forward models; make them with "
        "'neurohex train --out weights.json'");
  }
  if (req.seeds < 1) throw InputError(fmt::format("adapt: --seeds {}: must be ≥ 1", req.seeds));
  if (req.trace_leg && (*req.trace_leg < 0 || *req.trace_leg >= kLegCount))
    throw InputError(
        fmt::format("adapt: trace_leg {}: must be in [0, {})", *req.trace_leg, kLegCount));
  for (const auto& v : req.variants)
    adapt_variant_config(req.base, v, req.base.seed).validate("adapt");
  AdaptResult out;
  out.onset_s = onset_of(req.base);
  out.changed_legs = changed_legs(req.base);
  const std::size_t nv = req.variants.size(), ns = static_cast<std::size_t>(req.seeds);
  out.results.assign(nv, std::vector<AdaptSeedResult>(ns));
  if (!req.series_dir.empty()) std::filesystem::create_directories(req.series_dir);
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (std::size_t k = next++; k < nv * ns; k = next++) {
      const std::size_t v = k / ns, s = k % ns;
      try {
        out.results[v][s] =
            run_one(req, req.variants[v], req.base.seed + static_cast<long long>(s), out.onset_s);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  const unsigned hw = std::max(1U, std::thread::hardware_concurrency());
  const std::size_t jobs =
      std::min<std::size_t>(nv * ns, req.jobs > 0 ? static_cast<std::size_t>(req.jobs) : hw);
  std::vector<std::thread> threads;
  for (std::size_t j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

Json adapt_json(const AdaptRequest& req, const AdaptResult& res) {
  Json j;
  j["changes"] = req.base.world.changes;
  j["scenario"] = std::string(sim::terrain_name(req.base.scenario));
  j["gait"] = req.base.gait == kAutoGait ? std::string(kAutoGait)
                                         : std::string(cpg::gait_name(req.base.resolved_gait()));
  if (req.base.scenario == sim::TerrainKind::Course) j["course"] = req.base.world.terrain.course;
  j["steps"] = req.base.resolved_steps();
  j["seeds"] = Json::array();
  for (int s = 0; s < req.seeds; ++s) j["seeds"].push_back(req.base.seed + s);
  j["onset_s"] = res.onset_s;
  Json legs = Json::array();
  for (const int i : res.changed_legs) legs.push_back(std::string(leg_name(static_cast<Leg>(i))));
  j["changed_legs"] = legs;
  j["wall_time_s"] = res.wall_time_s;
  Json variants = Json::object();
  for (std::size_t v = 0; v < req.variants.size(); ++v) {
    const auto& rs = res.results[v];
    Json vj = rs.size() == 1 ? seed_json(rs[0]) : median_json(rs);
    if (rs.size() > 1) {
      vj["per_seed"] = Json::array();
      for (const auto& r : rs) vj["per_seed"].push_back(seed_json(r));
    }
    variants[req.variants[v]] = vj;
  }
  j["variants"] = variants;
  return j;
}

std::string adapt_table(const AdaptRequest& req, const AdaptResult& res) {
  const Json j = adapt_json(req, res);
  auto worst = [&](const Json& legs, bool changed_only) -> std::string {
    double w = -1.0;
    for (int i = 0; i < kLegCount; ++i) {
      if (changed_only && std::find(res.changed_legs.begin(), res.changed_legs.end(), i) ==
                              res.changed_legs.end()) {
        continue;
      }
      const Json& x = legs[std::string(leg_name(static_cast<Leg>(i)))];
      if (!x.is_null()) w = std::max(w, x.get<double>());
    }
    return w < 0 ? "—" : fmt::format("{:.2f}", w);
  };
  std::string s = fmt::format(
      "changes: {}; {} {}, {} steps, seeds {}…{} (medians), onset {:g} s; NRMSE changed legs / "
      "worst leg\n",
      fmt::join(req.base.world.changes, ", "), j["scenario"].get<std::string>(),
      j["gait"].get<std::string>(), j["steps"].get<long long>(), req.base.seed,
      req.base.seed + req.seeds - 1, res.onset_s);
  s += "| variant | before | first 10 s | last 10 s | readapt_s | events/min before | after (last "
       "30 s) | distance_m | heading drift ° | success "
       "|\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& name : req.variants) {
    const Json& v = j["variants"][name];
    const auto cell = [&](const char* key) {
      return worst(v[key], true) + " / " + worst(v[key], false);
    };
    std::string success;
    if (v.contains("successes")) {
      success = fmt::format("{}/{}", v["successes"].get<long>(), req.seeds);
    } else {
      success = v["success"].get<bool>() ? "yes" : "no";
    }
    s += fmt::format(
        "| {} | {} | {} | {} | {} | {:.1f} | {:.1f} | {:.2f} | {:+.1f} | {} |\n", name,
        cell("nrmse_before"), cell("nrmse_first_10s"), cell("nrmse_last_10s"),
        v["readapt_s"].is_null() ? "never" : fmt::format("{:.1f}", v["readapt_s"].get<double>()),
        v["events_per_min_before"].get<double>(), v["events_per_min_after"].get<double>(),
        v["distance_m"].get<double>(), v["heading_drift_deg"].get<double>(), success);
  }
  s += fmt::format("({:.1f} s wall)\n", res.wall_time_s);
  return s;
}

}  // namespace neurohex::experiment
