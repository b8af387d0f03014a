#pragma once
// A controller description is immutable and shared; everything that changes during a run lives
// in a ControllerState the controller makes for that run (Drake's System/Context split), so one
// description can drive many simulations on many threads at once.
//
// Every controller here is built on the backstepping law of eq. (21-25): compute() evaluates the
// law once and asks the controller only for its torque, so the law's preamble is written once.

#include <memory>
#include <string>

#include <Eigen/Core>

#include "common/demand.hpp"
#include "control/backstepping_law.hpp"
#include "control/controller_params.hpp"
#include "model/robot_dynamics.hpp"

namespace wmr {

/// What the controller drives: wheel torques through the dynamics, or the body velocities
/// directly (the kinematic-only baseline: the robot follows V_c perfectly).
enum class Actuation { Torque, Velocity };

/// A run's mutable controller state; each controller type derives its own.
struct ControllerState {
  virtual ~ControllerState() = default;
};

/// A controller's own state from the base it is handed, checked: a state that another controller
/// made (makeState) is a broken invariant (InternalError), never undefined behaviour.
template <typename State>
State& stateAs(ControllerState& state) {
  State* own = dynamic_cast<State*>(&state);
  WMR_DEMAND(own != nullptr && "a controller given a state another controller made");
  return *own;
}

/// The discrete PID's memory of docs/model.md §7.
struct PidState final : ControllerState {
  Eigen::Vector2d integral = Eigen::Vector2d::Zero();  ///< I_k = I_(k−1) + T0 ē_k
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();  ///< ē_(k−1)
  bool has_previous = false;                           ///< false at k = 0, so D_0 = 0
  Eigen::Vector2d integral_before = Eigen::Vector2d::Zero();  ///< I_(k−1), restored by anti-windup
};

/// One sample's command, held over [t_k, t_k+1).
struct ControlCommand {
  BacksteppingOutput law;                       ///< errors, V_c, V̇_c, u1 at t_k
  WheelTorque tau = WheelTorque::Zero();        ///< [N·m]; zero for Actuation::Velocity
  BodyVelocity velocity = BodyVelocity::Zero();  ///< V_c, the velocity a Velocity controller sets
};

class Controller {
 public:
  Controller(const Gains& gains, const RobotDynamics& model);  ///< validates the gains
  virtual ~Controller() = default;

  virtual std::string name() const = 0;
  virtual Actuation actuation() const { return Actuation::Torque; }
  /// A fresh state for one run (the PID's by default).
  virtual std::unique_ptr<ControllerState> makeState() const { return std::make_unique<PidState>(); }

  /// The command at sample time t_k from the true state; T0 is the sample period [s]. `state`
  /// must come from this controller's makeState().
  ControlCommand compute(const ReferenceSample& ref, const PlantState& plant, double sample_period_s,
                         ControllerState& state) const;

  /// The drive clamped this sample's torque (docs/model.md §10): anti-windup by conditional
  /// integration, the PID's integral keeps its value from before this sample. Controllers without
  /// an integral (and the FOPID, whose fractional integral is a window of past inputs) ignore it.
  virtual void onSaturated(ControllerState& state) const;

  const Gains& gains() const { return gains_; }
  const RobotDynamics& model() const { return model_; }

 protected:
  /// The wheel torques for this sample, given the law's output at t_k.
  virtual WheelTorque torque(const BacksteppingOutput& law, const PlantState& plant, double sample_period_s,
                             ControllerState& state) const = 0;
  /// Computed torque for body acceleration u2, eq. (38).
  WheelTorque torqueFor(const PlantState& s, const Eigen::Vector2d& u2) const;
  /// Kp ē + Ki I_k + Kd D_k on both channels, updating the state (docs/model.md §7).
  Eigen::Vector2d pid(const Eigen::Vector2d& input, double sample_period_s, PidState& state) const;

 private:
  Gains gains_;
  RobotDynamics model_;
};

}  // namespace wmr
