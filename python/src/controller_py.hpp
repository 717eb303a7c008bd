#pragma once
/// @file controller_py.hpp
/// The Python-facing adaptive controller (control::Controller) and what Env needs of it.
///
/// Built fresh (six untrained reservoirs from a seed, learning on) or from a weights file
/// (control::load_weights + control::forward_models, learning off). reset() starts a new
/// episode (control::Controller::reset): the CPG, the filters, the error integrators, the
/// backbone control and the fault monitor restart at t = 0, the reservoirs go back to the state
/// the controller started from (the one stored in the weights file), and every forward-model
/// weight learned so far is kept.
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "neurohex/control/controller.hpp"

namespace neurohex::python {

class PyController {
 public:
  /// Throws InputError for bad params, an unknown gait or a bad weights file.
  PyController(const std::string& gait, std::uint64_t seed,
               const std::optional<std::string>& weights, const pybind11::handle& params,
               std::optional<bool> adaptation, std::optional<bool> learning);
  /// An existing controller's parameters with adaptation switched on or off (Env modes).
  PyController(const control::ControllerParams& params, cpg::Gait gait, std::uint64_t seed);
  /// Drives `controller` (not copied).
  explicit PyController(std::shared_ptr<control::Controller> controller)
      : controller_(std::move(controller)) {}

  MotorCommand step(const SensorFrame& frame) { return controller_->step(frame); }
  /// New episode, same learned weights (see the file comment).
  void reset() { controller_->reset(); }

  void set_gait(cpg::Gait gait) { controller_->set_gait(gait); }
  cpg::Gait gait() const { return controller_->gait(); }
  bool learning() const { return controller_->learning(); }
  void set_learning(bool on) { controller_->set_learning(on); }

  const control::Controller& controller() const { return *controller_; }
  control::Controller& controller() { return *controller_; }
  /// A deep copy: its own control::Controller (every weight, reservoir state, CPG phase and
  /// filter), so the copy and the original walk on independently. (The implicit copy shares
  /// the controller.)
  std::shared_ptr<PyController> clone() const {
    return std::make_shared<PyController>(std::make_shared<control::Controller>(*controller_));
  }
  /// The controller, shared with the Env that drives it.
  const std::shared_ptr<control::Controller>& shared() const { return controller_; }

 private:
  std::shared_ptr<control::Controller> controller_;
};

}  // namespace neurohex::python
