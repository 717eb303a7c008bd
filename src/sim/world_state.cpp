#include "neurohex/sim/world_state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <sstream>

#include "neurohex/core/error.hpp"
#include "neurohex/sim/mjcf.hpp"

namespace neurohex::sim {
namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ULL;  // FNV-1a 64 constants
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;
constexpr char kMagic[8] = {'N', 'H', 'W', 'S', 'T', 'A', 'T', 'E'};

std::uint64_t fnv1a(std::uint64_t h, std::string_view text) {
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
  return h;
}

struct DataDeleterConst {
  void operator()(const mjData* d) const { mj_deleteData(const_cast<mjData*>(d)); }
};

std::vector<float> hfield_of(const mjModel* m) {
  return std::vector<float>(m->hfield_data, m->hfield_data + m->nhfielddata);
}

/// Appends raw bytes; the reader takes them back in the same order.
class Writer {
 public:
  template <class T>
  void put(const T* values, std::size_t n) {
    out_.append(reinterpret_cast<const char*>(values), sizeof(T) * n);
  }
  template <class T>
  void put(const T& value) {
    put(&value, 1);
  }
  void put_text(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <class T>
  void get(T* values, std::size_t n) {
    const std::size_t size = sizeof(T) * n;
    if (at_ + size > in_.size()) throw InputError("world state: the bytes are truncated");
    std::memcpy(values, in_.data() + at_, size);
    at_ += size;
  }
  template <class T>
  T get() {
    T v{};
    get(&v, 1);
    return v;
  }
  std::string get_text() {
    const auto n = get<std::uint64_t>();
    if (at_ + n > in_.size()) throw InputError("world state: the bytes are truncated");
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  const std::string& in_;
  std::size_t at_ = 0;
};

/// The mjData arrays a state stores in its bytes: [pointer, length] per field.
template <class D, class F>
void for_each_array(const mjModel* m, D* d, F&& f) {
  f(d->qpos, m->nq);
  f(d->qvel, m->nv);
  f(d->act, m->na);
  f(d->qacc_warmstart, m->nv);
  f(d->ctrl, m->nu);
  f(d->qfrc_applied, m->nv);
  f(d->xfrc_applied, 6 * m->nbody);
  f(d->mocap_pos, 3 * m->nmocap);
  f(d->mocap_quat, 4 * m->nmocap);
  f(d->userdata, m->nuserdata);
}

/// What mj_forward recomputes but the World reads as "the last step's" values.
template <class D, class F>
void for_each_derived(const mjModel* m, D* d, F&& f) {
  f(d->sensordata, m->nsensordata);
  f(d->xpos, 3 * m->nbody);
  f(d->xquat, 4 * m->nbody);
  f(d->xmat, 9 * m->nbody);
  f(d->xipos, 3 * m->nbody);
  f(d->ximat, 9 * m->nbody);
  f(d->qacc, m->nv);
  f(d->actuator_force, m->nu);
}

void require_scene(const World& world, std::uint64_t fingerprint) {
  const std::uint64_t mine = scene_fingerprint(world);
  if (fingerprint != mine) {
    throw InputError(fmt::format(
        "set_state: the state is of another scene or MuJoCo version (fingerprint {:016x}, this "
        "world's is {:016x}, terrain {})",
        fingerprint, mine, terrain_name(world.params().terrain.kind)));
  }
}

}  // namespace

std::uint64_t scene_fingerprint(const World& world) {
  const WorldParams& p = world.params();
  std::uint64_t h = fnv1a(kFnvOffset, scene_mjcf(p.robot, p.sensors, p.terrain));
  return fnv1a(h, mj_versionString());
}

WorldState World::save_state() const {
  WorldState s;
  s.scene_fingerprint = scene_fingerprint(*this);
  s.data = std::shared_ptr<const mjData>(mj_copyData(nullptr, model_.get(), data_.get()),
                                         DataDeleterConst{});
  s.hfield = hfield_of(model_.get());
  s.start = start_;
  s.noise_rng = noise_rng_;
  s.noise = noise_;
  s.servo_target = servo_target_;
  s.foot_force_sum = foot_force_sum_;
  s.foot_force_count = foot_force_count_;
  s.warnings_seen = warnings_seen_;
  s.energy_j = energy_j_;
  s.time_origin_s = time_origin_s_;
  s.changes_time_s = changes_time_s_;
  s.steps = steps_;
  s.failure = failure_;
  s.faults = faults_;
  return s;
}

void World::restore_state(const WorldState& s) {
  require_scene(*this, s.scene_fingerprint);
  if (!s.data || s.hfield.size() != static_cast<std::size_t>(model_->nhfielddata)) {
    throw InputError("set_state: the state is empty or of another model");
  }
  mj_copyData(data_.get(), model_.get(), s.data.get());
  std::copy(s.hfield.begin(), s.hfield.end(), model_->hfield_data);
  start_ = s.start;
  noise_rng_ = s.noise_rng;
  noise_ = s.noise;
  servo_target_ = s.servo_target;
  foot_force_sum_ = s.foot_force_sum;
  foot_force_count_ = s.foot_force_count;
  warnings_seen_ = s.warnings_seen;
  energy_j_ = s.energy_j;
  time_origin_s_ = s.time_origin_s;
  changes_time_s_ = s.changes_time_s;
  if (changes_.any()) {  // the model as it was: pristine, then the changes due by then
    changes_.reset(model_.get());
    changes_.apply_due(model_.get(), changes_time_s_);
  }
  steps_ = s.steps;
  failure_ = s.failure;
  faults_ = s.faults;
}

std::string world_state_to_bytes(const World& world, const WorldState& s) {
  if (world.params().faults.any()) {
    throw InputError(
        "world state: a world with injected faults cannot be serialised (the fault injector's "
        "held angles are not part of the bytes); use get_state()/deepcopy in one process");
  }
  const mjModel* m = world.model();
  Writer w;
  w.put(kMagic, sizeof(kMagic));
  w.put(kWorldStateVersion);
  w.put(s.scene_fingerprint);
  w.put(s.data->time);
  for (const auto& warning : s.data->warning) w.put(warning.number);
  for_each_array(m, s.data.get(), [&](const mjtNum* p, int n) { w.put(p, std::size_t(n)); });
  for_each_derived(m, s.data.get(), [&](const mjtNum* p, int n) { w.put(p, std::size_t(n)); });
  w.put(s.hfield.data(), s.hfield.size());
  w.put(s.start);
  std::ostringstream rng;
  rng << s.noise_rng << ' ' << s.noise;
  w.put_text(rng.str());
  w.put(s.servo_target);
  w.put(s.foot_force_sum);
  w.put(s.foot_force_count);
  w.put(s.warnings_seen);
  w.put(s.energy_j);
  w.put(s.time_origin_s);
  w.put(s.changes_time_s);
  w.put(s.steps);
  w.put_text(s.failure);
  return w.take();
}

WorldState world_state_from_bytes(const World& world, const std::string& bytes) {
  const mjModel* m = world.model();
  Reader r(bytes);
  char magic[sizeof(kMagic)];
  r.get(magic, sizeof(magic));
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0)
    throw InputError("set_state: these bytes are not a neurohex world state");
  const auto version = r.get<std::uint32_t>();
  if (version != kWorldStateVersion) {
    throw InputError(fmt::format("set_state: world state format version {} (this build reads {})",
                                 version, kWorldStateVersion));
  }
  WorldState s;
  s.scene_fingerprint = r.get<std::uint64_t>();
  require_scene(world, s.scene_fingerprint);
  mjData* d = mj_makeData(m);
  s.data = std::shared_ptr<const mjData>(d, DataDeleterConst{});
  mj_resetData(m, d);
  d->time = r.get<mjtNum>();
  for (auto& warning : d->warning) warning.number = r.get<int>();
  for_each_array(m, d, [&](mjtNum* p, int n) { r.get(p, std::size_t(n)); });
  // mj_forward fills every derived quantity; then the values of the saved step go back.
  std::vector<mjtNum> derived;
  for_each_derived(m, d, [&](mjtNum*, int n) {
    const std::size_t at = derived.size();
    derived.resize(at + std::size_t(n));
    r.get(derived.data() + at, std::size_t(n));
  });
  s.hfield.resize(static_cast<std::size_t>(m->nhfielddata));
  r.get(s.hfield.data(), s.hfield.size());
  s.start = r.get<StartPose>();
  std::istringstream rng(r.get_text());
  rng >> s.noise_rng >> s.noise;
  s.servo_target = r.get<decltype(s.servo_target)>();
  s.foot_force_sum = r.get<decltype(s.foot_force_sum)>();
  s.foot_force_count = r.get<int>();
  s.warnings_seen = r.get<decltype(s.warnings_seen)>();
  s.energy_j = r.get<double>();
  s.time_origin_s = r.get<double>();
  s.changes_time_s = r.get<double>();
  s.steps = r.get<long>();
  s.failure = r.get_text();
  if (!r.done()) throw InputError("set_state: the world state has trailing bytes");
  s.faults = FaultInjector(world.params().faults);
  // mj_forward with the saved height field in place, then the saved step's values back.
  std::vector<float> hfield_now = hfield_of(m);
  auto* mm = const_cast<mjModel*>(m);
  std::copy(s.hfield.begin(), s.hfield.end(), mm->hfield_data);
  const std::vector<mjtNum> warm(d->qacc_warmstart, d->qacc_warmstart + m->nv);
  // mj_forward normalises the free joint's quaternion in qpos: a quaternion that is not of unit
  // length to the last bit would come back changed (seen: 1 ulp, then 1e-13 in the joints).
  const std::vector<mjtNum> qpos(d->qpos, d->qpos + m->nq);
  mj_forward(m, d);
  std::copy(hfield_now.begin(), hfield_now.end(), mm->hfield_data);
  std::copy(warm.begin(), warm.end(), d->qacc_warmstart);
  std::copy(qpos.begin(), qpos.end(), d->qpos);
  std::size_t at = 0;
  for_each_derived(m, d, [&](mjtNum* p, int n) {
    std::copy_n(derived.data() + at, n, p);
    at += std::size_t(n);
  });
  return s;
}

}  // namespace neurohex::sim
