#include "env_state.hpp"

#include <memory>

#include "neurohex/core/error.hpp"
#include "state_codec.hpp"

namespace neurohex::python {
namespace {

constexpr char kMagic[9] = "NHENVSTA";

void put_metrics(Bytes& b, const EpisodeMetrics& m) {
  for (const double v : {m.distance_m, m.lateral_drift_m, m.heading_change_deg, m.max_roll_deg,
                         m.max_pitch_deg, m.energy_j, m.time_s})
    b.put(v);
  b.put_optional(m.cost_of_transport);
  b.put_optional(m.success);
  b.put_optional(m.reached_at_s);
  b.put(m.flipped);
  b.put(m.unstable);
  b.put_text(m.failure);
  b.put(m.steps);
}

EpisodeMetrics get_metrics(Reader& r) {
  EpisodeMetrics m;
  for (double* v : {&m.distance_m, &m.lateral_drift_m, &m.heading_change_deg, &m.max_roll_deg,
                    &m.max_pitch_deg, &m.energy_j, &m.time_s})
    *v = r.get<double>();
  m.cost_of_transport = r.get_optional<double>();
  m.success = r.get_optional<bool>();
  m.reached_at_s = r.get_optional<double>();
  m.flipped = r.get<bool>();
  m.unstable = r.get<bool>();
  m.failure = r.get_text();
  m.steps = r.get<long>();
  return m;
}

}  // namespace

EnvState Env::save_state() const {
  if (config_.auto_gait) {
    throw InputError(
        "Env.get_state: an Env with gait=\"auto\" cannot be saved yet (the behaviour "
        "selector's state has no copy); get_state, set_state, copy.deepcopy and pickle work "
        "with a fixed gait");
  }
  EnvState s{episode_.save_state()};
  s.last_action = last_action_;
  s.metrics = metrics_;
  s.episode_seed = episode_seed_;
  s.started = started_;
  s.done = done_;
  if (const auto* a = dynamic_cast<const experiment::AdaptiveAgent*>(agent_.get())) {
    s.adaptive_agent.emplace(std::make_shared<control::Controller>(a->controller()), 0);
    s.adaptive_agent->copy_run_state(*a);
  } else if (const auto* c = dynamic_cast<const experiment::CpgAgent*>(agent_.get())) {
    s.cpg_agent = *c;
  }
  return s;
}

void Env::restore_state(const EnvState& s) {
  auto* adaptive = dynamic_cast<experiment::AdaptiveAgent*>(agent_.get());
  auto* cpg = dynamic_cast<experiment::CpgAgent*>(agent_.get());
  if (s.adaptive_agent.has_value() != (adaptive != nullptr) ||
      s.cpg_agent.has_value() != (cpg != nullptr)) {
    throw InputError(
        "Env.set_state: the state is of an Env with another built-in controller (None, \"cpg\" "
        "or an adaptive one) than this Env's");
  }
  episode_.restore_state(s.episode);  // refuses a state of another scene, before any change
  if (adaptive != nullptr) {
    adaptive->controller() = s.adaptive_agent->controller();
    adaptive->copy_run_state(*s.adaptive_agent);
  }
  if (cpg != nullptr) *cpg = *s.cpg_agent;
  last_action_ = s.last_action;
  metrics_ = s.metrics;
  episode_seed_ = s.episode_seed;
  started_ = s.started;
  done_ = s.done;
  if (renderer_) renderer_stale_ = true;
}

std::string env_state_to_bytes(const Env& env, const EnvState& s) {
  const experiment::EpisodeState& e = s.episode;
  Bytes b;
  b.put_header(kMagic, kEnvStateVersion);
  b.put_text(sim::world_state_to_bytes(env.world(), e.world));
  put_agreement(b, e.agreement);
  b.put(e.frame);
  b.put(e.last);
  b.put(e.steps);
  b.put(e.meter.has_value());
  if (e.meter) {
    b.put(e.meter->metrics());
    b.put(e.meter->yaw_start_rad());
  }
  b.put(s.last_action);
  put_metrics(b, s.metrics);
  b.put(s.episode_seed);
  b.put(s.started);
  b.put(s.done);
  // The built-in controller: none, the pure CPG, or the adaptive agent with its controller.
  const auto kind = static_cast<std::uint8_t>(s.cpg_agent ? 1 : s.adaptive_agent ? 2 : 0);
  b.put(kind);
  if (s.cpg_agent) put_cpg_agent(b, *s.cpg_agent);
  if (s.adaptive_agent) {
    put_adaptive_run_state(b, *s.adaptive_agent);
    put_controller(b, s.adaptive_agent->controller());
  }
  return std::move(b.out);
}

EnvState env_state_from_bytes(const Env& env, const std::string& bytes) {
  Reader r(bytes, "Env.set_state");
  r.check_header(kMagic, kEnvStateVersion, "Env");
  // A running episode has a fresh judge (the first flip or arrival ends it); an ended one
  // refuses steps, so its judge is never asked again (metrics keep the verdict).
  experiment::EpisodeState e{
      sim::world_state_from_bytes(env.world(), r.get_text()),
      sim::SuccessJudge(env.config().world.terrain.kind, env.world().layout()),
      experiment::ContactAgreementMeter(Env::kContactThreshold),
      std::nullopt,
      SensorFrame{},
      experiment::EpisodeStep{},
      0};
  get_agreement(r, e.agreement);
  e.frame = r.get<SensorFrame>();
  e.last = r.get<experiment::EpisodeStep>();
  e.steps = r.get<long>();
  if (r.get<bool>()) {
    const auto so_far = r.get<experiment::WalkMetrics>();
    e.meter.emplace(env.world(), so_far, r.get<double>());
  }
  EnvState s{std::move(e)};
  s.last_action = r.get<MotorCommand>();
  s.metrics = get_metrics(r);
  s.episode_seed = r.get<std::uint64_t>();
  s.started = r.get<bool>();
  s.done = r.get<bool>();
  const auto kind = r.get<std::uint8_t>();
  const EnvState own = env.save_state();  // the agent objects of this Env's kind, overwritten
  if ((kind == 1) != own.cpg_agent.has_value() || (kind == 2) != own.adaptive_agent.has_value()) {
    r.fail(
        "the state is of an Env with another built-in controller (None, \"cpg\" or an adaptive "
        "one) than this Env's");
  }
  if (kind == 1) {
    s.cpg_agent = own.cpg_agent;
    get_cpg_agent(r, *s.cpg_agent);
  }
  if (kind == 2) {
    s.adaptive_agent.emplace(*own.adaptive_agent);
    get_adaptive_run_state(r, *s.adaptive_agent);
    get_controller(r, s.adaptive_agent->controller());
  }
  r.finish();
  return s;
}

}  // namespace neurohex::python
