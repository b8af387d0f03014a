#pragma once
// The simulated robot (docs/model.md §10): the paper's dynamics of eq. (14) with the plant's own
// parameters, plus the friction F(q̇) and the disturbance τ_d of eq. (1), and the drives' torque
// limits. Built once per case and immutable, so runs on many threads share it; its noise knots are
// drawn at construction from the plant's seed.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "model/plant_settings.hpp"
#include "model/robot_dynamics.hpp"

namespace wmr {

using WheelSpeeds = Eigen::Vector2d;  ///< [φ̇_r, φ̇_l] [rad/s]

/// One disturbance channel as a function of time, its noise knots drawn once.
class DisturbanceSignal {
 public:
  DisturbanceSignal() = default;
  /// Draws the knots covering [0, duration_s] from (seed, stream).
  DisturbanceSignal(const DisturbanceProfile& profile, std::uint64_t seed, std::uint64_t stream, double duration_s);
  double at(double t) const;
  bool active() const { return active_; }

 private:
  DisturbanceProfile profile_;
  bool active_ = false;
  double knot_rate_ = 0.0;       // knots per second, 2 × bandwidth
  std::vector<double> knots_;    // N(0, 1) values
};

class Plant {
 public:
  /// The ideal plant: the paper's robot with these parameters (validated).
  explicit Plant(const RobotParams& robot);
  /// `nominal` is the controller's robot; the plant takes settings.robot if given. Validates.
  Plant(const RobotParams& nominal, const PlantSettings& settings, double duration_s);

  const RobotDynamics& dynamics() const { return dynamics_; }
  const PlantSettings& settings() const { return settings_; }
  /// Friction or disturbance present: the right-hand side is no longer the paper's.
  bool hasForces() const { return friction_ || disturbed_; }
  bool limited() const { return settings_.actuator.has_value(); }

  /// φ̇_r,l = (v ± L ω)/r with the plant's geometry [rad/s].
  WheelSpeeds wheelSpeeds(const PlantState& s) const;
  /// τ_f per wheel, b φ̇ + c tanh(φ̇/ε) [N·m] (zero without friction).
  WheelTorque friction(const WheelSpeeds& speed) const;
  /// [Sᵀτ_d]: force along the heading [N] and torque [N·m] at time t.
  Eigen::Vector2d disturbance(double t) const;

  /// The state's rate under held drive torques τ at time t:
  ///   M̄ V̇ + V̄ V + Sᵀτ_d = B̄ (τ − τ_f(φ̇))   with the plant's M̄, V̄, B̄.
  PlantState derivative(double t, const PlantState& s, const WheelTorque& tau) const {
    if (!hasForces()) return dynamics_.derivative(s, tau);
    return forcedDerivative(t, s, tau, friction_);
  }
  /// The same without the friction: the part an RK4 step takes when the friction is stepped
  /// implicitly (docs/model.md §10).
  PlantState derivativeWithoutFriction(double t, const PlantState& s, const WheelTorque& tau) const {
    if (!disturbed_) return dynamics_.derivative(s, tau);
    return forcedDerivative(t, s, tau, false);
  }

  /// The drive's torque range at wheel speed φ̇ [N·m] (±∞ without limits).
  std::pair<double, double> torqueRange(double wheel_speed) const;
  /// The command clamped into each wheel's range at the state's wheel speeds; `clamped` tells
  /// whether either wheel was.
  WheelTorque saturate(const WheelTorque& command, const PlantState& s, bool& clamped) const;

  /// Whether a substep of h from s is too stiff for RK4 (docs/model.md §10): a wheel within the
  /// tanh's width of zero speed, or passing through zero on the Euler guess s + h·rate, where the
  /// friction's stiffness λ makes h λ > 0.5. `rate` is the state's derivative at s.
  bool frictionStiff(const PlantState& s, const PlantState& rate, double h) const;
  /// Backward Euler of the friction alone over h, V⁺ = V − h M̄⁻¹B̄ τ_f(φ̇(V⁺)): the minimiser of a
  /// strictly convex function of the wheel speeds, found by Newton's method with backtracking.
  /// Stable for any ε and h; a wheel that should stick stays at (nearly) zero speed.
  void frictionImplicitStep(PlantState& s, double h) const;

 private:
  PlantState forcedDerivative(double t, const PlantState& s, const WheelTorque& tau, bool with_friction) const;
  double stiffnessAt(double wheel_speed) const;

  PlantSettings settings_;
  RobotDynamics dynamics_;
  bool friction_ = false, disturbed_ = false;
  DisturbanceSignal force_, torque_;
  double inv_m_ = 0.0, inv_i_ = 0.0;
  double stiffness_gain_ = 0.0;  // max(2/(m r²), 2L²/(I r²)): body-rate stiffness per N·m·s/rad
  Eigen::Matrix2d wheel_mobility_;  // A: wheel accelerations per wheel torque, [a+b, a−b; a−b, a+b]
};

}  // namespace wmr
