#include "state_codec.hpp"

#include <fmt/format.h>

#include <array>
#include <utility>

#include "member_access.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/experiment/episode.hpp"
#include "neurohex/experiment/metrics.hpp"

// Private members read and written here (member_access.hpp). Aliases: a macro argument
// cannot hold a comma.
namespace neurohex::python::access {
using Models = std::array<control::LegForwardModel, kLegCount>;
using StartStates = std::array<Eigen::VectorXd, kLegCount>;
using Covariances = std::vector<Eigen::MatrixXd>;
using Bounds = std::vector<double>;
using LegStats = std::array<experiment::PredictionStats, kLegCount>;
using LegCounts = std::array<long, kLegCount>;
using LegFlags = std::array<bool, kLegCount>;
using ContactRows = std::vector<std::array<bool, kLegCount>>;
}  // namespace neurohex::python::access

#define NH_MEMBER(Name, Class, Type, Member) \
  NEUROHEX_PY_PRIVATE_MEMBER(Name, neurohex::Class, Type, Member)
using neurohex::python::access::Bounds;
using neurohex::python::access::ContactRows;
using neurohex::python::access::Covariances;
using neurohex::python::access::LegCounts;
using neurohex::python::access::LegFlags;
using neurohex::python::access::LegStats;
using neurohex::python::access::Models;
using neurohex::python::access::StartStates;

NH_MEMBER(ResParams, reservoir::Reservoir, neurohex::reservoir::ReservoirParams, params_);
NH_MEMBER(ResNewWeight, reservoir::Reservoir, double, new_weight_);
NH_MEMBER(ResWin, reservoir::Reservoir, Eigen::MatrixXd, w_in_);
NH_MEMBER(ResW, reservoir::Reservoir, Eigen::MatrixXd, w_);
NH_MEMBER(ResX, reservoir::Reservoir, Eigen::VectorXd, x_);
NH_MEMBER(ResZ, reservoir::Reservoir, Eigen::VectorXd, z_);
NH_MEMBER(ResY, reservoir::Reservoir, Eigen::VectorXd, y_);
NH_MEMBER(RlsParamsM, reservoir::RlsReadout, neurohex::reservoir::RlsParams, params_);
NH_MEMBER(RlsMaxEig, reservoir::RlsReadout, double, max_eigenvalue_);
NH_MEMBER(RlsWout, reservoir::RlsReadout, Eigen::MatrixXd, w_out_);
NH_MEMBER(RlsRho, reservoir::RlsReadout, Covariances, rho_);
NH_MEMBER(RlsRhoX, reservoir::RlsReadout, Eigen::VectorXd, rho_x_);
NH_MEMBER(RlsGain, reservoir::RlsReadout, Eigen::VectorXd, gain_);
NH_MEMBER(RlsNextCoord, reservoir::RlsReadout, Eigen::Index, next_coordinate_);
NH_MEMBER(RlsBounds, reservoir::RlsReadout, Bounds, bounds_);
NH_MEMBER(EsnFiltered, reservoir::Esn, long long, filtered_samples_);
NH_MEMBER(EsnHistory, reservoir::Esn, Eigen::MatrixXd, history_);
NH_MEMBER(EsnFilteredVec, reservoir::Esn, Eigen::VectorXd, filtered_);
NH_MEMBER(EsnTargets, reservoir::Esn, Eigen::VectorXd, targets_);
NH_MEMBER(FmParams, control::LegForwardModel, neurohex::control::ForwardModelParams, params_);
NH_MEMBER(FmState, control::LegForwardModel, neurohex::control::ForwardModelState, state_);
NH_MEMBER(CtlParams, control::Controller, neurohex::control::ControllerParams, params_);
NH_MEMBER(CtlGait, control::Controller, neurohex::cpg::Gait, gait_);
NH_MEMBER(CtlOutput, control::Controller, int, output_);
NH_MEMBER(CtlModels, control::Controller, Models, models_);
NH_MEMBER(CtlStarts, control::Controller, StartStates, start_reservoir_states_);
NH_MEMBER(CtlState, control::Controller, neurohex::control::ControllerState, state_);
NH_MEMBER(CtlLearning, control::Controller, bool, learning_requested_);
NH_MEMBER(CpgAgentParamsM, experiment::CpgAgent, neurohex::experiment::CpgAgentParams, params_);
NH_MEMBER(CpgAgentCpg, experiment::CpgAgent, neurohex::cpg::Cpg, cpg_);
NH_MEMBER(CpgAgentInput, experiment::CpgAgent, neurohex::cpg::CpgInput, input_);
NH_MEMBER(CpgAgentReport, experiment::CpgAgent, neurohex::experiment::AgentReport, report_);
NH_MEMBER(AaSkip, experiment::AdaptiveAgent, long, skip_steps_);
NH_MEMBER(AaSteps, experiment::AdaptiveAgent, long, steps_);
NH_MEMBER(AaReport, experiment::AdaptiveAgent, neurohex::experiment::AgentReport, report_);
NH_MEMBER(AaStats, experiment::AdaptiveAgent, LegStats, stats_);
NH_MEMBER(AaSearching, experiment::AdaptiveAgent, LegCounts, searching_events_);
NH_MEMBER(AaElevation, experiment::AdaptiveAgent, LegCounts, elevation_events_);
NH_MEMBER(AaWasSearching, experiment::AdaptiveAgent, LegFlags, was_searching_);
NH_MEMBER(AaWasElevating, experiment::AdaptiveAgent, LegFlags, was_elevating_);
NH_MEMBER(AaBjMax, experiment::AdaptiveAgent, double, bj_max_deg_);
NH_MEMBER(AaBjMin, experiment::AdaptiveAgent, double, bj_min_deg_);
NH_MEMBER(CamThreshold, experiment::ContactAgreementMeter, double, threshold_);
NH_MEMBER(CamStance, experiment::ContactAgreementMeter, ContactRows, stance_);
NH_MEMBER(CamContact, experiment::ContactAgreementMeter, ContactRows, contact_);
#undef NH_MEMBER

namespace neurohex::python {
namespace {

// member(Tag) is found by argument-dependent lookup (a hidden friend of the tag).

/// `obj`'s member behind tag T (const or not, as obj).
template <class T, class Obj>
auto& field(Obj& obj) {
  return obj.*member(T{});
}

constexpr char kEsnMagic[9] = "NHESNSTA";
constexpr char kControllerMagic[9] = "NHCTLSTA";
/// Version of the reservoir and controller byte formats (bump on any change).
constexpr std::uint32_t kCodecVersion = 1;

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

/// Number of cpg::Gait values (Wave … Tripod).
constexpr long kGaitCount = static_cast<long>(cpg::Gait::Tripod) + 1;

/// Gaits and output indices are checked on reading: a controller must never index outside.
void check_index(Reader& r, long value, long count, const char* what) {
  if (value < 0 || value >= count) r.fail(fmt::format("{} {} is out of range", what, value));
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
  b.put(e.params());
  b.put(static_cast<std::int32_t>(e.inputs()));
  b.put(static_cast<std::int32_t>(e.outputs()));
  b.put(e.seed());
  b.put(e.learning());
  b.put(e.learning_steps());
  b.put(field<access::EsnFiltered>(e));
  b.put_matrix(field<access::EsnHistory>(e));
  b.put_vector(field<access::EsnFilteredVec>(e));
  b.put_vector(field<access::EsnTargets>(e));
  const reservoir::Reservoir& res = e.reservoir();
  b.put(res.params());
  b.put(field<access::ResNewWeight>(res));
  b.put_matrix(res.input_weights());
  b.put_matrix(res.weights());
  for (const auto* v :
       {&res.state(), &res.net_input(), &res.activation(), &res.gain(), &res.bias()})
    b.put_vector(*v);
  const reservoir::RlsReadout& rls = e.readout();
  b.put(rls.params());
  b.put(rls.max_eigenvalue());
  b.put_matrix(rls.weights());
  const Covariances& rho = field<access::RlsRho>(rls);
  b.put(static_cast<std::uint64_t>(rho.size()));
  for (const auto& m : rho) b.put_matrix(m);
  b.put_vector(field<access::RlsRhoX>(rls));
  b.put_vector(field<access::RlsGain>(rls));
  b.put(field<access::RlsNextCoord>(rls));
  b.put_items(field<access::RlsBounds>(rls));
}

reservoir::Esn get_esn(Reader& r) {
  const auto params = r.get<reservoir::EsnParams>();
  const auto inputs = r.get<std::int32_t>();
  const auto outputs = r.get<std::int32_t>();
  const auto seed = r.get<std::uint64_t>();
  // A network of the saved shape (its constructor validates the parameters and allocates the
  // work buffers); every saved member then overwrites the drawn one.
  reservoir::Esn e(params, inputs, outputs, seed);
  e.set_learning(r.get<bool>());
  e.set_learning_steps(r.get<long long>());
  field<access::EsnFiltered>(e) = r.get<long long>();
  field<access::EsnHistory>(e) = r.get_matrix();
  field<access::EsnFilteredVec>(e) = r.get_vector();
  field<access::EsnTargets>(e) = r.get_vector();
  reservoir::Reservoir& res = e.reservoir();
  field<access::ResParams>(res) = r.get<reservoir::ReservoirParams>();
  field<access::ResNewWeight>(res) = r.get<double>();
  field<access::ResWin>(res) = r.get_matrix();
  field<access::ResW>(res) = r.get_matrix();
  field<access::ResX>(res) = r.get_vector();
  field<access::ResZ>(res) = r.get_vector();
  field<access::ResY>(res) = r.get_vector();
  res.gain() = r.get_vector();
  res.bias() = r.get_vector();
  reservoir::RlsReadout& rls = e.readout();
  field<access::RlsParamsM>(rls) = r.get<reservoir::RlsParams>();
  field<access::RlsMaxEig>(rls) = r.get<double>();
  field<access::RlsWout>(rls) = r.get_matrix();
  Covariances& rho = field<access::RlsRho>(rls);
  const auto n_rho = r.get<std::uint64_t>();
  if (n_rho != rho.size()) r.fail(fmt::format("{} covariances, expected {}", n_rho, rho.size()));
  for (auto& m : rho) m = r.get_matrix();
  field<access::RlsRhoX>(rls) = r.get_vector();
  field<access::RlsGain>(rls) = r.get_vector();
  field<access::RlsNextCoord>(rls) = r.get<Eigen::Index>();
  field<access::RlsBounds>(rls) = r.get_items<double>();
  // Shapes must agree with each other (the constructor sized the work buffers).
  const Eigen::Index n = res.weights().rows();
  if (res.weights().cols() != n || res.input_weights().rows() != n ||
      res.input_weights().cols() != inputs || res.state().size() != n ||
      rls.weights().rows() != outputs || rls.weights().cols() != n) {
    r.fail("the reservoir's saved shapes do not agree");
  }
  return e;
}

void put_controller(Bytes& b, const control::Controller& c) {
  b.put(c.params());
  b.put(c.gait());
  b.put(field<access::CtlOutput>(c));
  for (const auto& m : c.models()) {
    b.put(m.params());
    b.put(m.state());
    put_esn(b, m.network());
  }
  for (const auto& x : field<access::CtlStarts>(c)) b.put_vector(x);
  b.put(c.state());
  b.put(field<access::CtlLearning>(c));
}

void get_controller(Reader& r, control::Controller& c) {
  field<access::CtlParams>(c) = r.get<control::ControllerParams>();
  const auto gait = r.get<cpg::Gait>();
  check_index(r, static_cast<long>(gait), kGaitCount, "gait");
  field<access::CtlGait>(c) = gait;
  const int output = r.get<int>();
  check_index(r, output, static_cast<long>(control::kTrainedGaits.size()), "gait output");
  field<access::CtlOutput>(c) = output;
  for (auto& m : field<access::CtlModels>(c)) {
    field<access::FmParams>(m) = r.get<control::ForwardModelParams>();
    field<access::FmState>(m) = r.get<control::ForwardModelState>();
    m.network() = get_esn(r);
  }
  for (auto& x : field<access::CtlStarts>(c)) x = r.get_vector();
  field<access::CtlState>(c) = r.get<control::ControllerState>();
  field<access::CtlLearning>(c) = r.get<bool>();
}

void put_cpg_agent(Bytes& b, const experiment::CpgAgent& a) {
  static_assert(std::is_trivially_copyable_v<cpg::Cpg>);
  b.put(field<access::CpgAgentParamsM>(a));
  b.put(field<access::CpgAgentCpg>(a));
  b.put(field<access::CpgAgentInput>(a));
  b.put(field<access::CpgAgentReport>(a));
}

void get_cpg_agent(Reader& r, experiment::CpgAgent& a) {
  field<access::CpgAgentParamsM>(a) = r.get<experiment::CpgAgentParams>();
  field<access::CpgAgentCpg>(a) = r.get<cpg::Cpg>();
  field<access::CpgAgentInput>(a) = r.get<cpg::CpgInput>();
  field<access::CpgAgentReport>(a) = r.get<experiment::AgentReport>();
}

void put_adaptive_run_state(Bytes& b, const experiment::AdaptiveAgent& a) {
  b.put(field<access::AaSkip>(a));
  b.put(field<access::AaSteps>(a));
  b.put(field<access::AaReport>(a));
  b.put(field<access::AaStats>(a));
  b.put(field<access::AaSearching>(a));
  b.put(field<access::AaElevation>(a));
  b.put(field<access::AaWasSearching>(a));
  b.put(field<access::AaWasElevating>(a));
  b.put(field<access::AaBjMax>(a));
  b.put(field<access::AaBjMin>(a));
}

void get_adaptive_run_state(Reader& r, experiment::AdaptiveAgent& a) {
  field<access::AaSkip>(a) = r.get<long>();
  field<access::AaSteps>(a) = r.get<long>();
  field<access::AaReport>(a) = r.get<experiment::AgentReport>();
  field<access::AaStats>(a) = r.get<LegStats>();
  field<access::AaSearching>(a) = r.get<LegCounts>();
  field<access::AaElevation>(a) = r.get<LegCounts>();
  field<access::AaWasSearching>(a) = r.get<LegFlags>();
  field<access::AaWasElevating>(a) = r.get<LegFlags>();
  field<access::AaBjMax>(a) = r.get<double>();
  field<access::AaBjMin>(a) = r.get<double>();
}

void put_agreement(Bytes& b, const experiment::ContactAgreementMeter& m) {
  b.put(field<access::CamThreshold>(m));
  b.put_items(field<access::CamStance>(m));
  b.put_items(field<access::CamContact>(m));
}

void get_agreement(Reader& r, experiment::ContactAgreementMeter& m) {
  field<access::CamThreshold>(m) = r.get<double>();
  field<access::CamStance>(m) = r.get_items<std::array<bool, kLegCount>>();
  field<access::CamContact>(m) = r.get_items<std::array<bool, kLegCount>>();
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
  // A controller of the saved parameters and gait (validated by its constructor), then every
  // saved member overwrites the drawn ones.
  Reader peek = r;
  const auto params = peek.get<control::ControllerParams>();
  const auto gait = peek.get<cpg::Gait>();
  check_index(peek, static_cast<long>(gait), kGaitCount, "gait");
  control::Controller c(params, gait, 0);
  get_controller(r, c);
  r.finish();
  return c;
}

}  // namespace neurohex::python
