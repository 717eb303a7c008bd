#include "env_state.hpp"

#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "neurohex/core/error.hpp"

namespace neurohex::python {
namespace {

constexpr char kMagic[8] = {'N', 'H', 'E', 'N', 'V', 'S', 'T', 'A'};

/// Appends trivially copyable values and length-prefixed texts; Reader takes them back.
class Bytes {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put_text(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    out += s;
  }
  template <class T>
  void put_optional(const std::optional<T>& v) {
    put(v.has_value());
    put(v.value_or(T{}));
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v{};
    need(sizeof(T));
    std::memcpy(&v, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string get_text() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  template <class T>
  std::optional<T> get_optional() {
    const bool has = get<bool>();
    const T v = get<T>();
    return has ? std::optional<T>(v) : std::nullopt;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  void need(std::size_t n) const {
    if (at_ + n > in_.size()) throw InputError("Env.set_state: the state bytes are truncated");
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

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
  if (s.has_agent()) {
    throw InputError(
        "Env: an Env with a built-in controller cannot be pickled (the controller's episode "
        "state has no serial form); use copy.deepcopy or get_state()/set_state() in one "
        "process, or pickle an Env(controller=None)");
  }
  const experiment::EpisodeState& e = s.episode;
  Bytes b;
  for (const char c : kMagic) b.put(c);
  b.put(kEnvStateVersion);
  b.put_text(sim::world_state_to_bytes(env.world(), e.world));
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
  return std::move(b.out);
}

EnvState env_state_from_bytes(const Env& env, const std::string& bytes) {
  Reader r(bytes);
  for (const char c : kMagic) {
    if (r.get<char>() != c) throw InputError("Env.set_state: these bytes are not an Env state");
  }
  const auto version = r.get<std::uint32_t>();
  if (version != kEnvStateVersion) {
    throw InputError("Env.set_state: Env state format version " + std::to_string(version) +
                     " (this build reads " + std::to_string(kEnvStateVersion) + ")");
  }
  // A running episode has a fresh judge (the first flip or arrival ends it); an ended one
  // refuses steps, so its judge is never asked again (metrics keep the verdict). An Env
  // without a built-in controller (the only one pickled) records no contact agreement.
  experiment::EpisodeState e{
      sim::world_state_from_bytes(env.world(), r.get_text()),
      sim::SuccessJudge(env.config().world.terrain.kind, env.world().layout()),
      experiment::ContactAgreementMeter(Env::kContactThreshold),
      std::nullopt,
      SensorFrame{},
      experiment::EpisodeStep{},
      0};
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
  if (!r.done()) throw InputError("Env.set_state: the state bytes have trailing data");
  return s;
}

}  // namespace neurohex::python
