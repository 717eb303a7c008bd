// Checkpoints of the reservoir library (Reservoir, RlsReadout, Esn): take the complete state,
// check a checkpoint against an object's shape, put it back. Every restore checks first and
// then only assigns values of the checked shapes, so a refused checkpoint changes nothing.
#include <fmt/format.h>

#include <string>
#include <utility>

#include "neurohex/core/error.hpp"
#include "neurohex/reservoir/esn.hpp"
#include "neurohex/reservoir/reservoir.hpp"
#include "neurohex/reservoir/rls_readout.hpp"

namespace neurohex::reservoir {

namespace {

/// Throws InputError unless `m` is rows × cols.
void require_shape(const char* where, const char* what, const Eigen::MatrixXd& m, Eigen::Index rows,
                   Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols) {
    throw InputError(fmt::format("{}: {} is {}×{}, expected {}×{}", where, what, m.rows(), m.cols(),
                                 rows, cols));
  }
}

/// Throws InputError unless `v` has n values.
void require_size(const char* where, const char* what, const Eigen::VectorXd& v, Eigen::Index n) {
  if (v.size() != n) {
    throw InputError(fmt::format("{}: {} has {} values, expected {}", where, what, v.size(), n));
  }
}

constexpr const char* kReservoirWhere = "reservoir checkpoint";
constexpr const char* kRlsWhere = "rls checkpoint";
constexpr const char* kEsnWhere = "esn checkpoint";

}  // namespace

// --- Reservoir ---------------------------------------------------------------------------------

ReservoirCheckpoint Reservoir::checkpoint() const {
  return {params_, w_in_, w_, x_, z_, y_, a_, b_};
}

void Reservoir::check(const ReservoirCheckpoint& c) const {
  c.params.validate(kReservoirWhere);
  const Eigen::Index n = w_.rows();
  if (c.params.size != n) {
    throw InputError(fmt::format("{}: size = {}, this reservoir has {} neurons", kReservoirWhere,
                                 c.params.size, n));
  }
  require_shape(kReservoirWhere, "W_in", c.input_weights, n, w_in_.cols());
  require_shape(kReservoirWhere, "W", c.weights, n, n);
  require_size(kReservoirWhere, "x", c.state, n);
  require_size(kReservoirWhere, "z", c.net_input, n);
  require_size(kReservoirWhere, "y", c.activation, n);
  require_size(kReservoirWhere, "the IP gain", c.gain, n);
  require_size(kReservoirWhere, "the IP bias", c.bias, n);
}

void Reservoir::restore(const ReservoirCheckpoint& c) {
  check(c);
  params_ = c.params;
  init_state();  // the leak weight from the params
  w_in_ = c.input_weights;
  w_ = c.weights;
  x_ = c.state;
  z_ = c.net_input;
  y_ = c.activation;
  a_ = c.gain;
  b_ = c.bias;
}

// --- RlsReadout --------------------------------------------------------------------------------

RlsCheckpoint RlsReadout::checkpoint() const {
  RlsCheckpoint c{params_, w_out_, {}, next_coordinate_, bounds_};
  c.covariances.reserve(rho_.size());
  for (int i = 0; i < covariance_count(); ++i) c.covariances.push_back(covariance(i));
  return c;
}

void RlsReadout::check(const RlsCheckpoint& c) const {
  c.params.validate(kRlsWhere);
  const Eigen::Index n = w_out_.cols();
  require_shape(kRlsWhere, "W_out", c.weights, w_out_.rows(), n);
  if (c.covariances.size() != rho_.size() || c.eigenvalue_bounds.size() != rho_.size()) {
    throw InputError(fmt::format("{}: {} covariances and {} eigenvalue bounds, expected {} of each",
                                 kRlsWhere, c.covariances.size(), c.eigenvalue_bounds.size(),
                                 rho_.size()));
  }
  for (const auto& rho : c.covariances) require_shape(kRlsWhere, "a covariance ρ", rho, n, n);
  if (c.next_coordinate < 0 || c.next_coordinate >= n) {
    throw InputError(fmt::format("{}: regularisation coordinate {} is outside 0..{}", kRlsWhere,
                                 c.next_coordinate, n - 1));
  }
}

void RlsReadout::restore(const RlsCheckpoint& c) {
  check(c);
  params_ = c.params;
  max_eigenvalue_ = eigenvalue_cap(params_);
  w_out_ = c.weights;
  for (std::size_t i = 0; i < rho_.size(); ++i) rho_[i] = c.covariances[i];
  next_coordinate_ = c.next_coordinate;
  bounds_ = c.eigenvalue_bounds;
}

// --- Esn ---------------------------------------------------------------------------------------

EsnCheckpoint Esn::checkpoint() const {
  return {params_,
          seed_,
          learning_,
          learning_steps_,
          filtered_samples_,
          history_,
          reservoir_.checkpoint(),
          readout_.checkpoint()};
}

void Esn::check(const EsnCheckpoint& c) const {
  c.params.validate(kEsnWhere);
  require_shape(kEsnWhere, "the input filter's history", c.filter_history, history_.rows(),
                history_.cols());
  if (c.learning_steps < 0 || c.filtered_samples < 0) {
    throw InputError(fmt::format("{}: learning_steps = {} and filtered_samples = {} must be >= 0",
                                 kEsnWhere, c.learning_steps, c.filtered_samples));
  }
  reservoir_.check(c.reservoir);
  readout_.check(c.readout);
}

void Esn::restore(const EsnCheckpoint& c) {
  check(c);
  params_ = c.params;
  seed_ = c.seed;
  learning_ = c.learning;
  learning_steps_ = c.learning_steps;
  filtered_samples_ = c.filtered_samples;
  history_ = c.filter_history;
  reservoir_.restore(c.reservoir);
  readout_.restore(c.readout);
}

Esn Esn::from_checkpoint(const EsnCheckpoint& c) {
  const auto& r = c.reservoir;
  // The parts of the saved shape (their constructors validate params and shapes), then the
  // saved values.
  Reservoir reservoir(r.params, r.input_weights, r.weights);
  const auto outputs = static_cast<int>(c.readout.weights.rows());
  const bool shared = c.readout.covariances.size() == 1;
  RlsReadout readout(c.readout.params, reservoir.size(), outputs, shared);
  Esn e(c.params, std::move(reservoir), std::move(readout), c.seed);
  e.restore(c);
  return e;
}

}  // namespace neurohex::reservoir
