#pragma once
/// @file esn.hpp
/// An echo state network forward model: input filter → Reservoir (Eq. 1) with intrinsic
/// plasticity → RlsReadout with M outputs (one per gait). This is the whole of model.md §3 in one
/// object; the per-leg forward model holds one Esn with 1 input and 3 outputs.
///
/// One control step, online:
/// @code
///   using namespace neurohex::reservoir;
///   Esn fm(EsnParams{}, /*inputs=*/1, /*outputs=*/3, /*seed=*/leg_seed);
///   // every step, with the leg's efference copy u and foot signal d, gait g ∈ {0, 1, 2}:
///   fm.step(u);                        // state update (+ IP while learning)
///   double prediction = fm.predict(g); // gated: output g; paper_sum: sum of all outputs
///   fm.train(g, d);                    // RLS toward d (no-op when learning is off)
///   // later: fm.set_learning(false) freezes IP and RLS.
/// @endcode
/// Readout modes (model.md §3.4): ReadoutMode::Gated trains and reads only output g;
/// ReadoutMode::PaperSum trains output g toward d and the others toward 0 and predicts their sum.
/// step(), predict() and train() allocate nothing.
#include <Eigen/Core>

#include <cstdint>
#include <span>

#include "neurohex/reservoir/params.hpp"
#include "neurohex/reservoir/reservoir.hpp"
#include "neurohex/reservoir/rls_readout.hpp"

namespace neurohex::reservoir {

/// Everything of an Esn that its next steps depend on (plain data, for checkpoints):
/// Esn::checkpoint() takes it, Esn::restore() puts it back, Esn::from_checkpoint() builds a
/// network from it. K inputs, M outputs, N neurons. The input filter's and the readout's work
/// vectors are not state (every step overwrites them).
///
/// @code
///   const EsnCheckpoint saved = fm.checkpoint();
///   // ... fm steps and learns on ...
///   fm.restore(saved);                       // back to the saved network, bit for bit
///   Esn twin = Esn::from_checkpoint(saved);  // or a new network of any saved shape
/// @endcode
struct EsnCheckpoint {
  EsnParams params;
  std::uint64_t seed = 0;          ///< the seed the reservoir was drawn from (kept for saving)
  bool learning = true;            ///< the learning switch (IP and RLS)
  long long learning_steps = 0;    ///< online steps taken while learning (IP schedule)
  long long filtered_samples = 0;  ///< samples the input filter has seen
  Eigen::MatrixXd filter_history;  ///< last three raw samples per input, K×3
  ReservoirCheckpoint reservoir;   ///< Reservoir::checkpoint()
  RlsCheckpoint readout;           ///< RlsReadout::checkpoint()
};

class Esn {
 public:
  /// Draws a new network from `seed`. Throws InputError for invalid params (naming the key),
  /// inputs < 1 or outputs < 1.
  Esn(const EsnParams& params, int inputs, int outputs, std::uint64_t seed);

  /// Assembles a network from its parts (model loading).
  Esn(const EsnParams& params, Reservoir reservoir, RlsReadout readout, std::uint64_t seed);

  /// One state update with input u (u.size() == inputs()); runs IP while learning and while
  /// the IP schedule allows.
  void step(std::span<const double> u);
  /// One state update with a single input.
  void step(double u) { step(std::span<const double>(&u, 1)); }

  /// Output j of the readout for the current state.
  double output(int j) const { return readout_.predict(j, reservoir_.state()); }
  /// The prediction for the active output (gait) g, by the readout mode. Throws InputError
  /// for a g outside 0..outputs()−1 (as does train()).
  double predict(int active) const;
  /// One RLS step toward target for the active output g, by the readout mode. Does nothing
  /// while learning is off.
  void train(int active, double target);

  /// Learning on (default): IP (by its schedule) and RLS adapt. Off: the model is frozen.
  void set_learning(bool on) { learning_ = on; }
  bool learning() const { return learning_; }

  /// Clears the reservoir state and the input filter; keeps every learned weight.
  void reset_state();

  int inputs() const { return reservoir_.inputs(); }
  int outputs() const { return readout_.outputs(); }
  int size() const { return reservoir_.size(); }
  std::uint64_t seed() const { return seed_; }
  /// Online steps taken while learning (drives the IP warm-up schedule).
  long long learning_steps() const { return learning_steps_; }
  void set_learning_steps(long long n) { learning_steps_ = n; }

  /// A copy of the complete state: params, seed, learning switch and counters, the input
  /// filter's memory, the reservoir's and the readout's checkpoints.
  EsnCheckpoint checkpoint() const;
  /// Puts a checkpoint back: after restore(c), the same step(), predict() and train() calls
  /// give bit for bit what the network that took `c` gave. Throws InputError (and changes
  /// nothing) unless check(c).
  void restore(const EsnCheckpoint& c);
  /// Throws InputError naming the mismatch unless `c` fits this network: valid params, a
  /// filter history of K×3, non-negative counters, and Reservoir::check and RlsReadout::check
  /// of its parts (same N, K, M and covariance count).
  void check(const EsnCheckpoint& c) const;
  /// A network of the checkpoint's own shape (N, K, M, shared or per-output ρ) in the
  /// checkpoint's state. Throws InputError for an inconsistent checkpoint.
  static Esn from_checkpoint(const EsnCheckpoint& c);

  const EsnParams& params() const { return params_; }
  const Reservoir& reservoir() const { return reservoir_; }
  Reservoir& reservoir() { return reservoir_; }
  const RlsReadout& readout() const { return readout_; }
  RlsReadout& readout() { return readout_; }

 private:
  void init_work();
  bool ip_active() const;
  /// Throws InputError unless 0 ≤ active < outputs().
  void check_output(int active) const;
  /// True while the warmup_first schedule keeps the readout untrained.
  bool readout_waits() const;
  std::span<const double> filter_input(std::span<const double> u);

  EsnParams params_;
  Reservoir reservoir_;
  RlsReadout readout_;
  std::uint64_t seed_ = 0;
  bool learning_ = true;
  long long learning_steps_ = 0;
  long long filtered_samples_ = 0;
  Eigen::MatrixXd history_;   ///< last three raw samples per input (input filter)
  Eigen::VectorXd filtered_;  ///< filtered input, work vector
  Eigen::VectorXd targets_;   ///< per-output targets, work vector (paper protocol)
};

}  // namespace neurohex::reservoir
