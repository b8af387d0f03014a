#pragma once
// The simulated robot (docs/model.md §10): the paper's dynamics of eq. (14) with the plant's own
// parameters, plus the friction F(q̇) and the disturbance τ_d of eq. (1), and the drives' torque
// limits. Built once per case and immutable, so runs on many threads share it; its noise knots are
// drawn at construction from the plant's seed.

#include <cmath>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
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
  /// Where t falls between the noise's knots, and the blend's two weights.
  struct Blend {
    std::size_t j = 0;
    double a = 0.0, b = 0.0;
  };
  Blend blend(double t) const {
    if (knots_.empty()) return {};
    // Between knots j and j+1 the two N(0, 1) values are blended with weights on the unit circle,
    // ((1 − u²), 2u) / (1 + u²), u = w²(3 − 2w) the smoothstep of the fraction w: the weights'
    // squares add up to 1, so every instant is N(0, std²) too, and the signal is C¹ (u' = 0 at
    // the knots). One division, no square root or sine.
    const double x = std::max(0.0, t * knot_rate_);
    const std::size_t j = std::min(static_cast<std::size_t>(x), knots_.size() - 2);
    const double w = std::clamp(x - static_cast<double>(j), 0.0, 1.0);
    const double u = w * w * (3.0 - 2.0 * w);
    const double inv = 1.0 / (1.0 + u * u);
    return {j, (1.0 - u * u) * inv, 2.0 * u * inv};
  }
  double at(double t) const { return at(t, blend(t), t); }
  /// The value with the blend given (two channels with one knot rate share it). The step is
  /// taken at `step_t`: an integration piece that ends or starts on the step's instant (an edge,
  /// docs/model.md §10) gives a time inside the piece, so that every stage of it, its end
  /// included, sees the step's value on that side.
  double at(double t, const Blend& blend, double step_t) const {
    double value = constant_;
    if (step_t >= step_at_) value += step_value_;
    if (sine_amplitude_ != 0.0) value += sine_amplitude_ * std::sin(sine_rate_ * t + sine_phase_);
    if (!knots_.empty()) value += noise_std_ * (blend.a * knots_[blend.j] + blend.b * knots_[blend.j + 1]);
    return value;
  }
  bool active() const { return active_; }
  double knotRate() const { return knots_.empty() ? 0.0 : knot_rate_; }
  /// The step's instant, the signal's one discontinuity in time (+∞ without a step).
  double stepAt() const { return step_value_ != 0.0 ? step_at_ : std::numeric_limits<double>::infinity(); }

 private:
  bool active_ = false;
  double constant_ = 0.0;
  double step_at_ = std::numeric_limits<double>::infinity(), step_value_ = 0.0;
  double sine_amplitude_ = 0.0, sine_rate_ = 0.0, sine_phase_ = 0.0;  // A, 2π f, φ
  double noise_std_ = 0.0;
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
  /// Friction, disturbance or a module effect present: the right-hand side is no longer the paper's.
  bool hasForces() const { return friction_ || disturbed_ || !modules_.empty(); }
  /// Module effects present (model/plant_effect.hpp).
  bool hasModules() const { return !modules_.empty(); }
  /// Adds the module effects' terms at (t, s): their wheel torques to `tau`, their body forces
  /// and torques, as accelerations M̄⁻¹ f_e, to `accel` [m/s², rad/s²].
  void addModules(double t, const PlantState& s, WheelTorque& tau, Eigen::Vector2d& accel) const {
    const WheelSpeeds w = wheelSpeeds(s);
    for (const auto& m : modules_) {
      const EffectTerm e = m->at(t, s, w);
      tau += e.wheel_torque_Nm;
      accel[0] += e.body[0] * inv_m_;
      accel[1] += e.body[1] * inv_i_;
    }
  }
  bool limited() const { return settings_.actuator.has_value(); }

  /// φ̇_r,l = (v ± L ω)/r with the plant's geometry [rad/s].
  WheelSpeeds wheelSpeeds(const PlantState& s) const {
    const double v = s[state_index::kV], lw = half_track_ * s[state_index::kOmega];
    return {(v + lw) * inv_r_, (v - lw) * inv_r_};
  }
  /// τ_f per wheel, b φ̇ + c tanh(φ̇/ε) [N·m] (zero without friction). tanh is ±1 to the last bit
  /// beyond |x| = 20, where it is not called.
  WheelTorque friction(const WheelSpeeds& speed) const {
    if (!friction_) return WheelTorque::Zero();
    return {frictionAt(speed[0]), frictionAt(speed[1])};
  }
  /// One wheel's τ_f at speed φ̇ (friction on).
  double frictionAt(double speed) const {
    const double x = speed * inv_eps_;
    return viscous_ * speed + coulomb_ * (std::abs(x) > 20.0 ? std::copysign(1.0, x) : std::tanh(x));
  }
  /// [Sᵀτ_d]: force along the heading [N] and torque [N·m] at time t (zero without one). The
  /// channels share one knot blend when their noise has one knot rate.
  Eigen::Vector2d disturbance(double t) const { return disturbance(t, t); }
  /// The same with the steps taken at `step_t` (DisturbanceSignal::at).
  Eigen::Vector2d disturbance(double t, double step_t) const {
    if (!disturbed_) return Eigen::Vector2d::Zero();
    const DisturbanceSignal::Blend blend = force_.blend(t);
    return {force_.at(t, blend, step_t), torque_.at(t, shared_blend_ ? blend : torque_.blend(t), step_t)};
  }
  /// The instants where the disturbance jumps (its steps), ascending: integration edges.
  std::vector<double> disturbanceEdges() const {
    std::vector<double> edges;
    for (const double e : {force_.stepAt(), torque_.stepAt()})
      if (disturbed_ && std::isfinite(e)) edges.push_back(e);
    std::sort(edges.begin(), edges.end());
    return edges;
  }

  /// The state's rate under held drive torques τ at time t:
  ///   M̄ V̇ + V̄ V + Sᵀτ_d = B̄ (τ − τ_f(φ̇))   with the plant's M̄, V̄, B̄.
  PlantState derivative(double t, const PlantState& s, const WheelTorque& tau) const {
    return hasForces() ? forcedDerivative(t, s, tau, friction_) : dynamics_.derivative(s, tau);
  }
  /// The same with the friction left out or not: what the simulator calls in its inner loop (one
  /// return path, so the state is built in place), and, without the friction, the part an RK4 step
  /// takes when the friction is stepped implicitly (docs/model.md §10).
  PlantState forcedDerivative(double t, const PlantState& s, const WheelTorque& tau, bool with_friction) const {
    return forcedDerivative(t, t, s, tau, with_friction);
  }
  /// The same with the disturbance's steps taken at `step_t` (an integration piece's own side).
  PlantState forcedDerivative(double t, double step_t, const PlantState& s, const WheelTorque& tau,
                              bool with_friction) const {
    Eigen::Vector2d accel = disturbanceAcceleration(t, step_t);
    if (modules_.empty()) return forcedDerivative(s, tau, with_friction, accel[0], accel[1]);
    WheelTorque total = tau;
    addModules(t, s, total, accel);
    return forcedDerivative(s, total, with_friction, accel[0], accel[1]);
  }
  /// The same with the disturbance's accelerations given (a run memoises them by time: the RK4
  /// stages share their times), and the module effects' terms left to the caller (addModules).
  PlantState forcedDerivative(const PlantState& s, const WheelTorque& tau, bool with_friction, double accel_v,
                              double accel_omega) const {
    double tau_r = tau[0], tau_l = tau[1];
    if (with_friction && friction_) {
      const double v = s[state_index::kV], lw = half_track_ * s[state_index::kOmega];
      tau_r -= frictionAt((v + lw) * inv_r_);
      tau_l -= frictionAt((v - lw) * inv_r_);
    }
    return dynamics_.derivative(s, tau_r, tau_l, accel_v, accel_omega);
  }
  /// −M̄⁻¹ Sᵀτ_d at time t: the disturbance's body accelerations [m/s², rad/s²] (zero without one).
  Eigen::Vector2d disturbanceAcceleration(double t) const { return disturbanceAcceleration(t, t); }
  Eigen::Vector2d disturbanceAcceleration(double t, double step_t) const {
    if (!disturbed_) return Eigen::Vector2d::Zero();
    const Eigen::Vector2d d = disturbance(t, step_t);
    return {-d[0] * inv_m_, -d[1] * inv_i_};  // M̄ V̇ = … − Sᵀτ_d, eq. (14)
  }
  PlantState derivativeWithoutFriction(double t, const PlantState& s, const WheelTorque& tau) const {
    return forcedDerivative(t, s, tau, false);
  }
  bool hasFriction() const { return friction_; }

  /// The drive's torque range at wheel speed φ̇ [N·m] (±∞ without limits).
  std::pair<double, double> torqueRange(double wheel_speed) const;
  /// The command clamped into each wheel's range at the state's wheel speeds; `clamped` tells
  /// whether either wheel was.
  WheelTorque saturate(const WheelTorque& command, const PlantState& s, bool& clamped) const;

  /// Whether a substep of h from s is too stiff for RK4 (docs/model.md §10): a wheel within the
  /// tanh's width of zero speed, or passing through zero on the Euler guess s + h·rate, where the
  /// friction's stiffness λ makes h λ > 0.5. `rate` is the state's derivative at s.
  bool frictionStiff(const PlantState& s, const PlantState& rate, double h) const {
    if (!friction_) return false;
    // The common case, inline: both wheels far from zero speed on both ends of the Euler guess,
    // where only the viscous part is stiff.
    if (slipping(s, rate, h)) return h * viscous_stiffness_ > 0.5;
    return frictionStiffNearZero(s, rate, h);
  }
  /// Both wheels beyond 40 ε from zero speed, on one side, at s and at the Euler guess s + h·rate:
  /// over that substep the Coulomb part is c sign(φ̇), tanh being ±1 to the last bit.
  bool slipping(const PlantState& s, const PlantState& rate, double h) const {
    const double v = s[state_index::kV], lw = half_track_ * s[state_index::kOmega];
    const double dv = h * rate[state_index::kV], dlw = h * half_track_ * rate[state_index::kOmega];
    const double far = far_speed_;
    const auto clear = [far](double a, double b) { return (a > far && b > far) || (a < -far && b < -far); };
    return clear(v + lw, v + lw + dv + dlw) && clear(v - lw, v - lw + dv - dlw);
  }
  /// The drive torques less the Coulomb part for wheels slipping as at s: τ − c sign(φ̇(s)).
  WheelTorque lessCoulomb(const PlantState& s, const WheelTorque& tau) const {
    const double v = s[state_index::kV], lw = half_track_ * s[state_index::kOmega];
    return {tau[0] - std::copysign(coulomb_, v + lw), tau[1] - std::copysign(coulomb_, v - lw)};
  }
  /// forcedDerivative for slipping wheels, `net` from lessCoulomb: only the viscous part left.
  PlantState slippingDerivative(const PlantState& s, const WheelTorque& net, double accel_v, double accel_omega) const {
    const double v = s[state_index::kV], lw = half_track_ * s[state_index::kOmega];
    const double tau_r = net[0] - viscous_ * (v + lw) * inv_r_, tau_l = net[1] - viscous_ * (v - lw) * inv_r_;
    return dynamics_.derivative(s, tau_r, tau_l, accel_v, accel_omega);
  }
  /// Backward Euler of the friction alone over h, V⁺ = V − h M̄⁻¹B̄ τ_f(φ̇(V⁺)): the minimiser of a
  /// strictly convex function of the wheel speeds, found by Newton's method with backtracking.
  /// Stable for any ε and h; a wheel that should stick stays at (nearly) zero speed.
  void frictionImplicitStep(PlantState& s, double h) const;

 private:
  double stiffnessAt(double wheel_speed) const;
  /// dτ_f/dφ̇ = b + (c/ε) sech²(φ̇/ε) [N·m·s/rad] (friction on).
  double frictionSlope(double wheel_speed) const;
  WheelSpeeds coulombGuess(const WheelSpeeds& w0, const Eigen::Matrix2d& a_inv, double h) const;
  bool frictionStiffNearZero(const PlantState& s, const PlantState& rate, double h) const;

  PlantSettings settings_;
  RobotDynamics dynamics_;
  std::vector<std::shared_ptr<const PlantForce>> modules_;  // the module effects' terms
  bool friction_ = false, disturbed_ = false;
  DisturbanceSignal force_, torque_;
  double inv_m_ = 0.0, inv_i_ = 0.0;
  double half_track_ = 0.0, inv_r_ = 0.0;               // the plant's L and 1/r
  double viscous_ = 0.0, coulomb_ = 0.0, inv_eps_ = 0.0;  // b, c, 1/ε
  double viscous_stiffness_ = 0.0;                        // G b: the viscous part's λ
  bool shared_blend_ = false;  // both channels' noise on one knot grid
  double far_speed_ = 0.0;                                // 40 ε r: beyond it tanh is ±1 [m/s]
  double stiffness_gain_ = 0.0;  // max(2/(m r²), 2L²/(I r²)): body-rate stiffness per N·m·s/rad
  Eigen::Matrix2d wheel_mobility_;  // A: wheel accelerations per wheel torque, [a+b, a−b; a−b, a+b]
};

}  // namespace wmr
