#pragma once
/// @file forward_model.hpp
/// One leg's adaptive forward model (model.md §3): a reservoir (reservoir/esn.hpp) driven by the
/// leg's efference copy (its clamped CTr premotor signal) predicts the preprocessed foot signal
/// d(t) of foot_signal.hpp; the mismatch e = d − ŷ, low-passed to ē, is what the reflexes use.
///
/// One output per trained gait (wave, tetrapod, caterpillar, tripod); the active gait selects the
/// output (gated readout) or the outputs are summed (the paper's protocol), by the reservoir's
/// ReadoutMode. For the ablation of model.md §7(d) the reservoir can be replaced by a *template*
/// predictor: the CPG's own stance flag, delayed by a fixed lag and low-passed like d.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "neurohex/control/foot_signal.hpp"
#include "neurohex/core/fields.hpp"
#include "neurohex/reservoir/esn.hpp"
#include "neurohex/reservoir/params.hpp"

namespace neurohex::control {

/// Which predictor produces ŷ.
enum class Predictor {
  Reservoir,  ///< "reservoir": the learned echo state network (model.md §3)
  Template,   ///< "template": the stance flag with a fixed lag (ablation, model.md §7 d)
};
std::span<const std::pair<Predictor, std::string_view>> enum_names(Predictor);

/// Longest lag the template predictor's fixed-size buffer holds.
inline constexpr int kMaxTemplateLag = 15;

/// The trivial predictor of model.md §7(d).
struct TemplateParams {
  /// Steps from the CPG's stance flag to the felt contact [choose: best lag on flat ground,
  /// docs/control.md; lift-off lags the CTr rise by ≈ 2 steps in the recordings].
  int lag_steps = 2;

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(lag_steps)
};

/// The reservoir of the robot's forward models: model.md §3.1 except the leak λ = 0.3 (Eq. 1)
/// instead of 0.9 [retuned, docs/control.md]: on the simulated robot a foot unloads up to ~10 steps
/// before its CTr signal rises, during a stance of constant input, and only a slower reservoir
/// remembers the time since the last swing. Held-out NRMSE on the robot's L2 leg (tetrapod): 0.47 →
/// 0.13; on the real AMOS-II data (4000) the median improves too, 0.102 → 0.091.
reservoir::EsnParams robot_esn_params();

struct ForwardModelParams {
  reservoir::EsnParams esn = robot_esn_params();  ///< the network (model.md §3.1–3.4)
  FootSignalParams foot;                          ///< target and error filters (model.md §3.5)
  Predictor predictor = Predictor::Reservoir;
  TemplateParams template_predictor;

  void validate(std::string_view where) const;

  template <class V>
  void visit_fields(V& v) {
    v("esn", esn);
    v("foot", foot);
    v("predictor", predictor);
    v("template", template_predictor);
  }
};

/// The signals of one leg's forward model in one step.
struct ForwardModelStep {
  double target = -1.0;         ///< d(t), the preprocessed foot signal
  double prediction = -1.0;     ///< ŷ(t)
  double error = 0.0;           ///< e(t) = d − ŷ
  double filtered_error = 0.0;  ///< ē(t)
};

/// What changes in one leg's model while it runs, apart from the reservoir's own state (which
/// lives in the network, reservoir/esn.hpp): the foot-signal filters and the template
/// predictor's buffer.
struct ForwardModelState {
  FootSignalState foot;
  std::array<bool, kMaxTemplateLag + 1> stance_history = make_stance_history();
  int history_head = 0;
  double template_state = -1.0;  ///< low-passed template prediction

  /// A full buffer of stance flags (the robot starts standing).
  static std::array<bool, kMaxTemplateLag + 1> make_stance_history() {
    std::array<bool, kMaxTemplateLag + 1> h{};
    h.fill(true);
    return h;
  }
};

/// Everything of a LegForwardModel that its next steps depend on (plain data, for checkpoints):
/// LegForwardModel::checkpoint() takes it, LegForwardModel::restore() puts it back.
struct ForwardModelCheckpoint {
  ForwardModelParams params;
  ForwardModelState state;           ///< foot-signal filters, template buffer
  reservoir::EsnCheckpoint network;  ///< the reservoir (reservoir::Esn::checkpoint())
};

class LegForwardModel {
 public:
  /// A fresh, untrained model with `outputs` gait outputs, its reservoir drawn from `seed`.
  LegForwardModel(const ForwardModelParams& params, int outputs, std::uint64_t seed);
  /// A model around a trained network (loaded from a weights file).
  LegForwardModel(const ForwardModelParams& params, reservoir::Esn network);

  /// One control step: efference copy u, the CPG's stance flag, the measured foot contact f,
  /// and the active gait's output index. Trains the reservoir online when learning is on.
  /// Allocates nothing.
  ForwardModelStep step(double efference, bool stance, double foot_contact, int gait_output);

  /// Learning on: the reservoir adapts (IP by its schedule, RLS). Off: frozen.
  void set_learning(bool on) { network_.set_learning(on); }
  bool learning() const { return network_.learning(); }
  /// Clears the reservoir state, the filters and the template buffer; keeps the weights.
  void reset_state();
  /// Restarts the filters and the template buffer and puts the reservoir back into
  /// `reservoir_state` (x); keeps every weight.
  void restart(const Eigen::VectorXd& reservoir_state);
  /// Replaces the readout weights W_out (same shape), keeping its covariances.
  void set_readout(const Eigen::MatrixXd& w_out);
  const Eigen::MatrixXd& readout() const { return network_.readout().weights(); }
  const ForwardModelState& state() const { return state_; }

  const reservoir::Esn& network() const { return network_; }
  reservoir::Esn& network() { return network_; }
  const ForwardModelParams& params() const { return params_; }

  /// A copy of the complete state: params, filters and template buffer, the network.
  ForwardModelCheckpoint checkpoint() const;
  /// Puts a checkpoint back: after restore(c), the same step() calls give bit for bit what the
  /// model that took `c` gave. Throws InputError (and changes nothing) unless check(c).
  void restore(const ForwardModelCheckpoint& c);
  /// Throws InputError naming the mismatch unless `c` fits this model: valid params, a template
  /// buffer position inside the buffer, and reservoir::Esn::check of the network (same shape).
  void check(const ForwardModelCheckpoint& c) const;
  /// A model whose network has the checkpoint's own shape, in the checkpoint's state.
  static LegForwardModel from_checkpoint(const ForwardModelCheckpoint& c);

 private:
  double template_prediction(bool stance);

  ForwardModelParams params_;
  reservoir::Esn network_;
  ForwardModelState state_;
};

/// The seed of leg i's reservoir from a base seed: six legs, six different reservoirs.
std::uint64_t leg_seed(std::uint64_t base_seed, int leg);

}  // namespace neurohex::control
