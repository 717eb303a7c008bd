#include "state_codec.hpp"

#include <fmt/format.h>

#include <array>
#include <utility>

#include "neurohex/core/error.hpp"
#include "neurohex/experiment/episode.hpp"
#include "neurohex/experiment/metrics.hpp"

// Every object is read and written through its public checkpoint API (checkpoint(), restore(),
// from_checkpoint(); e.g. reservoir/esn.hpp, control/controller.hpp), which checks shapes and
// indices on the way back in.

namespace neurohex::python {
namespace {

constexpr char kEsnMagic[9] = "NHESNSTA";
constexpr char kControllerMagic[9] = "NHCTLSTA";
/// Version of the reservoir and controller byte formats (bump on any change). 2: the public
/// checkpoints (no work vectors, no derived values; version 1 bytes are refused by the header).
constexpr std::uint32_t kCodecVersion = 2;

/// Sizes of every struct stored as its memory image: another build with another layout gets
/// another signature (FNV-1a over the sizes).
std::uint64_t layout_signature() {
  const std::array<std::size_t, 16> sizes = {sizeof(reservoir::EsnParams),
                                             sizeof(control::ControllerParams),
                                             sizeof(control::ControllerState),
                                             sizeof(control::ForwardModelState),
                                             sizeof(control::ForwardModelParams),
                                             sizeof(experiment::CpgAgentParams),
                                             sizeof(cpg::Cpg),
                                             sizeof(cpg::CpgInput),
                                             sizeof(experiment::AgentReport),
                                             sizeof(experiment::PredictionStats),
                                             sizeof(SensorFrame),
                                             sizeof(MotorCommand),
                                             sizeof(experiment::EpisodeStep),
                                             sizeof(experiment::WalkMetrics),
                                             sizeof(Eigen::Index),
                                             sizeof(long)};
  std::uint64_t h = 1469598103934665603ULL;
  for (const std::size_t s : sizes) {
    h ^= static_cast<std::uint64_t>(s);
    h *= 1099511628211ULL;
  }
  return h;
}

/// `make()`, with its InputError (a checkpoint that does not fit) reported through `r`, so
/// the message starts with what was being read.
template <class Make>
auto checked(Reader& r, Make&& make) {
  try {
    return make();
  } catch (const InputError& e) {
    r.fail(e.what());
  }
}

void put_reservoir(Bytes& b, const reservoir::ReservoirCheckpoint& c) {
  b.put(c.params);
  b.put_matrix(c.input_weights);
  b.put_matrix(c.weights);
  for (const auto* v : {&c.state, &c.net_input, &c.activation, &c.gain, &c.bias}) {
    b.put_vector(*v);
  }
}

reservoir::ReservoirCheckpoint get_reservoir(Reader& r) {
  reservoir::ReservoirCheckpoint c;
  c.params = r.get<reservoir::ReservoirParams>();
  c.input_weights = r.get_matrix();
  c.weights = r.get_matrix();
  for (auto* v : {&c.state, &c.net_input, &c.activation, &c.gain, &c.bias}) *v = r.get_vector();
  return c;
}

void put_readout(Bytes& b, const reservoir::RlsCheckpoint& c) {
  b.put(c.params);
  b.put_matrix(c.weights);
  b.put(static_cast<std::uint64_t>(c.covariances.size()));
  for (const auto& m : c.covariances) b.put_matrix(m);
  b.put(c.next_coordinate);
  b.put_items(c.eigenvalue_bounds);
}

reservoir::RlsCheckpoint get_readout(Reader& r) {
  reservoir::RlsCheckpoint c;
  c.params = r.get<reservoir::RlsParams>();
  c.weights = r.get_matrix();
  // Each covariance takes at least its two sizes: a count beyond the bytes left is refused.
  const auto count = r.get_count(2 * sizeof(std::int64_t));
  for (std::size_t i = 0; i < count; ++i) c.covariances.push_back(r.get_matrix());
  c.next_coordinate = r.get<Eigen::Index>();
  c.eigenvalue_bounds = r.get_items<double>();
  return c;
}

void put_esn_checkpoint(Bytes& b, const reservoir::EsnCheckpoint& c) {
  b.put(c.params);
  b.put(c.seed);
  b.put(c.learning);
  b.put(c.learning_steps);
  b.put(c.filtered_samples);
  b.put_matrix(c.filter_history);
  put_reservoir(b, c.reservoir);
  put_readout(b, c.readout);
}

reservoir::EsnCheckpoint get_esn_checkpoint(Reader& r) {
  reservoir::EsnCheckpoint c;
  c.params = r.get<reservoir::EsnParams>();
  c.seed = r.get<std::uint64_t>();
  c.learning = r.get<bool>();
  c.learning_steps = r.get<long long>();
  c.filtered_samples = r.get<long long>();
  c.filter_history = r.get_matrix();
  c.reservoir = get_reservoir(r);
  c.readout = get_readout(r);
  return c;
}

void put_controller_checkpoint(Bytes& b, const control::ControllerCheckpoint& c) {
  b.put(c.params);
  b.put(c.gait);
  for (const auto& m : c.models) {
    b.put(m.params);
    b.put(m.state);
    put_esn_checkpoint(b, m.network);
  }
  for (const auto& x : c.start_reservoir_states) b.put_vector(x);
  b.put(c.state);
  b.put(c.learning_requested);
}

control::ControllerCheckpoint get_controller_checkpoint(Reader& r) {
  control::ControllerCheckpoint c;
  c.params = r.get<control::ControllerParams>();
  c.gait = r.get<cpg::Gait>();  // checked by Controller::from_checkpoint before any use
  for (auto& m : c.models) {
    m.params = r.get<control::ForwardModelParams>();
    m.state = r.get<control::ForwardModelState>();
    m.network = get_esn_checkpoint(r);
  }
  for (auto& x : c.start_reservoir_states) x = r.get_vector();
  c.state = r.get<control::ControllerState>();
  c.learning_requested = r.get<bool>();
  return c;
}

}  // namespace

void Bytes::put_matrix(const Eigen::MatrixXd& m) {
  put(static_cast<std::int64_t>(m.rows()));
  put(static_cast<std::int64_t>(m.cols()));
  out.append(reinterpret_cast<const char*>(m.data()),
             static_cast<std::size_t>(m.size()) * sizeof(double));
}

void Bytes::put_vector(const Eigen::VectorXd& v) {
  put(static_cast<std::int64_t>(v.size()));
  out.append(reinterpret_cast<const char*>(v.data()),
             static_cast<std::size_t>(v.size()) * sizeof(double));
}

void Bytes::put_header(const char (&magic)[9], std::uint32_t version) {
  out.append(magic, 8);
  put(version);
  put(layout_signature());
}

std::string Reader::get_text() {
  const auto n = get_count(1);
  std::string s = in_.substr(at_, n);
  at_ += n;
  return s;
}

Eigen::MatrixXd Reader::get_matrix() {
  const auto rows = get<std::int64_t>();
  const auto cols = get<std::int64_t>();
  if (rows < 0 || cols < 0 || (cols > 0 && rows > static_cast<std::int64_t>(in_.size()) / cols)) {
    fail(fmt::format("a matrix of {} × {} is impossible here", rows, cols));
  }
  need(static_cast<std::size_t>(rows * cols) * sizeof(double));
  Eigen::MatrixXd m(rows, cols);
  std::memcpy(m.data(), in_.data() + at_, static_cast<std::size_t>(m.size()) * sizeof(double));
  at_ += static_cast<std::size_t>(m.size()) * sizeof(double);
  return m;
}

Eigen::VectorXd Reader::get_vector() {
  const auto n = get_count(sizeof(double));
  Eigen::VectorXd v(static_cast<Eigen::Index>(n));
  std::memcpy(v.data(), in_.data() + at_, n * sizeof(double));
  at_ += n * sizeof(double);
  return v;
}

std::size_t Reader::get_count(std::size_t item_size) {
  const auto n = get<std::uint64_t>();
  if (n > (in_.size() - at_) / item_size) fail("the state bytes are truncated");
  return static_cast<std::size_t>(n);
}

void Reader::check_header(const char (&magic)[9], std::uint32_t version, const std::string& kind) {
  if (in_.size() < 8 || in_.compare(0, 8, magic, 8) != 0) {
    fail(fmt::format("these bytes are not a {} state", kind));
  }
  at_ = 8;
  const auto v = get<std::uint32_t>();
  if (v != version) {
    fail(fmt::format("{} state format version {} (this build reads {})", kind, v, version));
  }
  if (get<std::uint64_t>() != layout_signature()) {
    fail(fmt::format("the {} state was written by a build with another memory layout", kind));
  }
}

void Reader::finish() const {
  if (at_ != in_.size()) fail("the state bytes have trailing data");
}

void Reader::fail(const std::string& problem) const {
  throw InputError(what_ + ": " + problem);
}

void Reader::need(std::size_t n) const {
  if (n > in_.size() - at_) fail("the state bytes are truncated");
}

void put_esn(Bytes& b, const reservoir::Esn& e) {
  put_esn_checkpoint(b, e.checkpoint());
}

reservoir::Esn get_esn(Reader& r) {
  const reservoir::EsnCheckpoint c = get_esn_checkpoint(r);
  return checked(r, [&] { return reservoir::Esn::from_checkpoint(c); });
}

void put_controller(Bytes& b, const control::Controller& c) {
  put_controller_checkpoint(b, c.checkpoint());
}

void get_controller(Reader& r, control::Controller& c) {
  const control::ControllerCheckpoint saved = get_controller_checkpoint(r);
  c = checked(r, [&] { return control::Controller::from_checkpoint(saved); });
}

void put_cpg_agent(Bytes& b, const experiment::CpgAgent& a) {
  static_assert(std::is_trivially_copyable_v<cpg::Cpg>);
  const experiment::CpgAgentCheckpoint c = a.checkpoint();
  b.put(c.params);
  b.put(c.cpg);
  b.put(c.input);
  b.put(c.report);
}

void get_cpg_agent(Reader& r, experiment::CpgAgent& a) {
  experiment::CpgAgentCheckpoint c;
  c.params = r.get<experiment::CpgAgentParams>();
  c.cpg = r.get<cpg::Cpg>();
  c.input = r.get<cpg::CpgInput>();
  c.report = r.get<experiment::AgentReport>();
  checked(r, [&] { a.restore(c); });
}

void put_adaptive_run_state(Bytes& b, const experiment::AdaptiveAgent& a) {
  const experiment::AdaptiveAgentCheckpoint c = a.checkpoint();
  b.put(c.stats_skip_steps);
  b.put(c.steps);
  b.put(c.report);
  b.put(c.stats);
  b.put(c.searching_events);
  b.put(c.elevation_events);
  b.put(c.was_searching);
  b.put(c.was_elevating);
  b.put(c.bj_max_deg);
  b.put(c.bj_min_deg);
}

void get_adaptive_run_state(Reader& r, experiment::AdaptiveAgent& a) {
  experiment::AdaptiveAgentCheckpoint c;
  c.stats_skip_steps = r.get<long>();
  c.steps = r.get<long>();
  c.report = r.get<experiment::AgentReport>();
  c.stats = r.get<decltype(c.stats)>();
  c.searching_events = r.get<decltype(c.searching_events)>();
  c.elevation_events = r.get<decltype(c.elevation_events)>();
  c.was_searching = r.get<decltype(c.was_searching)>();
  c.was_elevating = r.get<decltype(c.was_elevating)>();
  c.bj_max_deg = r.get<double>();
  c.bj_min_deg = r.get<double>();
  checked(r, [&] { a.restore(c); });
}

void put_agreement(Bytes& b, const experiment::ContactAgreementMeter& m) {
  const experiment::ContactAgreementCheckpoint c = m.checkpoint();
  b.put(c.threshold);
  b.put_items(c.stance);
  b.put_items(c.contact);
}

void get_agreement(Reader& r, experiment::ContactAgreementMeter& m) {
  experiment::ContactAgreementCheckpoint c;
  c.threshold = r.get<double>();
  c.stance = r.get_items<std::array<bool, kLegCount>>();
  c.contact = r.get_items<std::array<bool, kLegCount>>();
  checked(r, [&] { m.restore(c); });
}

std::string esn_to_bytes(const reservoir::Esn& esn) {
  Bytes b;
  b.put_header(kEsnMagic, kCodecVersion);
  put_esn(b, esn);
  return std::move(b.out);
}

reservoir::Esn esn_from_bytes(const std::string& bytes) {
  Reader r(bytes, "Reservoir (unpickle)");
  r.check_header(kEsnMagic, kCodecVersion, "Reservoir");
  reservoir::Esn e = get_esn(r);
  r.finish();
  return e;
}

std::string controller_to_bytes(const control::Controller& c) {
  Bytes b;
  b.put_header(kControllerMagic, kCodecVersion);
  put_controller(b, c);
  return std::move(b.out);
}

control::Controller controller_from_bytes(const std::string& bytes) {
  Reader r(bytes, "Controller (unpickle)");
  r.check_header(kControllerMagic, kCodecVersion, "Controller");
  const control::ControllerCheckpoint saved = get_controller_checkpoint(r);
  r.finish();
  return checked(r, [&] { return control::Controller::from_checkpoint(saved); });
}

}  // namespace neurohex::python
