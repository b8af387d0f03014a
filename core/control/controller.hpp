#pragma once
// A controller description is immutable and shared; everything that changes during a run lives
// in a ControllerMemory owned by that run (Drake's System/Context split), so one description
// can drive many simulations on many threads at once.

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "control/backstepping_law.hpp"
#include "control/fractional.hpp"
#include "control/gains.hpp"
#include "model/robot_dynamics.hpp"

namespace wmr {

/// What the controller drives: wheel torques through the dynamics, or the body velocities
/// directly (the kinematic-only baseline: the robot follows V_c perfectly).
enum class Actuation { Torque, Velocity };

/// Per-run memory of the discrete PID of MODEL.md §7.
struct ControllerMemory {
  Eigen::Vector2d integral = Eigen::Vector2d::Zero();  ///< I_k = I_(k−1) + T0 ē_k
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();  ///< ē_(k−1)
  bool has_previous = false;                           ///< false at k = 0, so D_0 = 0
  std::vector<Eigen::Vector2d> history;                ///< FOPID: the last inputs, a ring buffer
  std::size_t samples = 0;                             ///< FOPID: inputs seen so far
  void reset() { *this = ControllerMemory{}; }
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

  /// The command at sample time t_k from the true state; T0 is the sample period [s].
  virtual ControlCommand compute(const ReferenceSample& ref, const PlantState& state,
                                 double sample_period_s, ControllerMemory& memory) const = 0;

  const Gains& gains() const { return gains_; }
  const RobotDynamics& model() const { return model_; }

 protected:
  BacksteppingOutput law(const ReferenceSample& ref, const PlantState& s) const;
  /// Computed torque for body acceleration u2, eq. (38).
  WheelTorque torqueFor(const PlantState& s, const Eigen::Vector2d& u2) const;
  /// Kp ē + Ki I_k + Kd D_k on both channels, updating the memory (MODEL.md §7).
  Eigen::Vector2d pid(const Eigen::Vector2d& input, double sample_period_s, ControllerMemory& memory) const;

 private:
  Gains gains_;
  RobotDynamics model_;
};

/// The names makeController accepts, the default first.
inline constexpr std::array<std::string_view, 5> kControllerNames = {"paper-pid", "velocity-pid", "computed-torque",
                                                                    "kinematic", "fopid"};
inline constexpr std::string_view kDefaultController = kControllerNames[0];

/// Throws std::invalid_argument "controller.name: expected one of …, got 'NAME'" for an unknown
/// name, or the gains' own message for invalid gains.
/// `fractional` is used by "fopid" only.
std::unique_ptr<Controller> makeController(const std::string& name, const Gains& gains, const RobotDynamics& model,
                                           const FractionalParams& fractional = {});

}  // namespace wmr
