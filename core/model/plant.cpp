#include "model/plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/LU>

#include "common/random.hpp"
#include "common/value_check.hpp"

namespace wmr {

namespace {
// The random streams of one plant seed: one per disturbance channel (the sensors use 11 … 15).
constexpr std::uint64_t kForceStream = 1, kTorqueStream = 2;
constexpr double kStiff = 0.5;  // h λ beyond which RK4 does not take the friction

// Ψ with Ψ' = τ_f: b w²/2 + c ε log cosh(w/ε), log cosh computed without overflow.
double frictionPotential(const FrictionParams& f, double w) {
  const double x = std::abs(w) / f.smoothing_radps;
  const double log_cosh = x + std::log1p(std::exp(-2.0 * x)) - std::numbers::ln2;
  return 0.5 * f.viscous_Nms * w * w + f.coulomb_Nm * f.smoothing_radps * log_cosh;
}
}  // namespace

DisturbanceSignal::DisturbanceSignal(const DisturbanceProfile& profile, std::uint64_t seed, std::uint64_t stream,
                                     double duration_s)
    : profile_(profile) {
  active_ = profile.constant != 0.0 || profile.step || profile.sine || profile.noise;
  if (profile.noise && profile.noise->std > 0.0) {
    knot_rate_ = 2.0 * profile.noise->bandwidth_hz;
    const std::size_t count = noiseKnotCount(*profile.noise, duration_s);
    knots_.resize(count);
    for (std::size_t j = 0; j < count; ++j) knots_[j] = standardNormal(seed, stream, j);
  }
}

double DisturbanceSignal::at(double t) const {
  double value = profile_.constant;
  if (profile_.step && t >= profile_.step->at_s) value += profile_.step->value;
  if (profile_.sine)
    value += profile_.sine->amplitude *
             std::sin(2.0 * std::numbers::pi * profile_.sine->frequency_hz * t + profile_.sine->phase_rad);
  if (!knots_.empty()) {
    // Between knots j and j+1 a smoothstep s(w) = w²(3 − 2w) blends the two N(0, 1) values, divided
    // by the blend's own deviation √((1−s)² + s²) so that every instant is N(0, std²).
    const double u = std::max(0.0, t * knot_rate_);
    const std::size_t j = std::min(static_cast<std::size_t>(u), knots_.size() - 2);
    const double w = std::clamp(u - static_cast<double>(j), 0.0, 1.0);
    const double s = w * w * (3.0 - 2.0 * w);
    const double blend = (1.0 - s) * knots_[j] + s * knots_[j + 1];
    value += profile_.noise->std * blend / std::sqrt((1.0 - s) * (1.0 - s) + s * s);
  }
  return value;
}

Plant::Plant(const RobotParams& robot) : Plant(robot, PlantSettings{}, 0.0) {}

Plant::Plant(const RobotParams& nominal, const PlantSettings& settings, double duration_s)
    : settings_(settings), dynamics_(settings.robot.value_or(nominal)) {
  settings_.validate();
  const RobotParams& p = dynamics_.params();
  inv_m_ = 1.0 / p.mass_kg;
  inv_i_ = 1.0 / p.inertia();
  const double r2 = p.wheel_radius_m * p.wheel_radius_m;
  stiffness_gain_ = std::max(2.0 / (p.mass_kg * r2), 2.0 * p.half_track_m * p.half_track_m / (p.inertia() * r2));
  // φ̈_r,l = (v̇ ± L ω̇)/r with v̇ = −(τ_r + τ_l)/(m r), ω̇ = −L (τ_r − τ_l)/(I r).
  const double a = 1.0 / (p.mass_kg * r2), b = p.half_track_m * p.half_track_m / (p.inertia() * r2);
  wheel_mobility_ << a + b, a - b, a - b, a + b;
  friction_ = settings_.friction && (settings_.friction->viscous_Nms > 0.0 || settings_.friction->coulomb_Nm > 0.0);
  if (settings_.disturbance) {
    force_ = DisturbanceSignal(settings_.disturbance->force_N, settings_.seed, kForceStream, duration_s);
    torque_ = DisturbanceSignal(settings_.disturbance->torque_Nm, settings_.seed, kTorqueStream, duration_s);
    disturbed_ = force_.active() || torque_.active();
  }
}

WheelSpeeds Plant::wheelSpeeds(const PlantState& s) const {
  const RobotParams& p = dynamics_.params();
  const double v = s[state_index::kV], lw = p.half_track_m * s[state_index::kOmega];
  return {(v + lw) / p.wheel_radius_m, (v - lw) / p.wheel_radius_m};
}

WheelTorque Plant::friction(const WheelSpeeds& speed) const {
  if (!friction_) return WheelTorque::Zero();
  const FrictionParams& f = *settings_.friction;
  WheelTorque tau;
  for (int i = 0; i < 2; ++i)
    tau[i] = f.viscous_Nms * speed[i] + f.coulomb_Nm * std::tanh(speed[i] / f.smoothing_radps);
  return tau;
}

Eigen::Vector2d Plant::disturbance(double t) const {
  if (!disturbed_) return Eigen::Vector2d::Zero();
  return {force_.at(t), torque_.at(t)};
}

PlantState Plant::forcedDerivative(double t, const PlantState& s, const WheelTorque& tau, bool with_friction) const {
  const WheelTorque net = with_friction ? WheelTorque(tau - friction(wheelSpeeds(s))) : tau;
  PlantState d = dynamics_.derivative(s, net);
  if (disturbed_) {
    // M̄ V̇ = … − Sᵀτ_d with M̄ = diag(m, I), eq. (14).
    d[state_index::kV] -= force_.at(t) * inv_m_;
    d[state_index::kOmega] -= torque_.at(t) * inv_i_;
  }
  return d;
}

std::pair<double, double> Plant::torqueRange(double wheel_speed) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!settings_.actuator) return {-kInf, kInf};
  const ActuatorLimits& a = *settings_.actuator;
  double lo = -a.max_torque_Nm, hi = a.max_torque_Nm;
  if (a.no_load_speed_radps) {
    // A DC motor at its voltage limit: τ = τ_max (±1 − φ̇/φ̇₀); the current limit keeps |τ| ≤ τ_max.
    const double back_emf = wheel_speed / *a.no_load_speed_radps;
    hi = std::min(hi, a.max_torque_Nm * (1.0 - back_emf));
    lo = std::max(lo, -a.max_torque_Nm * (1.0 + back_emf));
    // Beyond twice the no-load speed the two limits cross; the current limit wins.
    if (hi < lo) {
      if (back_emf > 0) hi = lo;
      else lo = hi;
    }
  }
  return {lo, hi};
}

WheelTorque Plant::saturate(const WheelTorque& command, const PlantState& s, bool& clamped) const {
  clamped = false;
  if (!settings_.actuator) return command;
  const WheelSpeeds speed = wheelSpeeds(s);
  WheelTorque tau;
  for (int i = 0; i < 2; ++i) {
    const auto [lo, hi] = torqueRange(speed[i]);
    tau[i] = std::clamp(command[i], lo, hi);
    clamped = clamped || tau[i] != command[i];
  }
  return tau;
}

double Plant::stiffnessAt(double wheel_speed) const {
  const FrictionParams& f = *settings_.friction;
  const double x = std::abs(wheel_speed) / f.smoothing_radps;
  const double sech = x > 40.0 ? 0.0 : 1.0 / std::cosh(x);
  return stiffness_gain_ * (f.viscous_Nms + f.coulomb_Nm / f.smoothing_radps * sech * sech);
}

bool Plant::frictionStiff(const PlantState& s, const PlantState& rate, double h) const {
  if (!friction_) return false;
  const RobotParams& p = dynamics_.params();
  const WheelSpeeds now = wheelSpeeds(s);
  const double lw_rate = p.half_track_m * rate[state_index::kOmega];
  const WheelSpeeds accel{(rate[state_index::kV] + lw_rate) / p.wheel_radius_m,
                          (rate[state_index::kV] - lw_rate) / p.wheel_radius_m};
  double lambda = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double a = now[i], b = now[i] + h * accel[i];  // the Euler guess of the end of the substep
    if (a == 0.0 || (a < 0.0) != (b < 0.0) || !std::isfinite(b))
      lambda = std::max(lambda, stiffnessAt(0.0));  // through zero: the stiffest point
    else
      lambda = std::max({lambda, stiffnessAt(a), stiffnessAt(b)});
  }
  return h * lambda > kStiff;
}

void Plant::frictionImplicitStep(PlantState& s, double h) const {
  if (!friction_) return;
  const FrictionParams& f = *settings_.friction;
  const RobotParams& p = dynamics_.params();
  // In wheel speeds w the step solves w − w0 + h A τ_f(w) = 0. With A symmetric positive definite
  // that is the gradient of Φ(w) = ½ (w − w0)ᵀ A⁻¹ (w − w0) + h Σ Ψ(w_i), strictly convex: Newton's
  // direction with halving until Φ decreases converges to its one minimiser.
  const WheelSpeeds w0 = wheelSpeeds(s);
  const Eigen::Matrix2d a_inv = wheel_mobility_.inverse();
  const auto phi = [&](const WheelSpeeds& w) {
    const WheelSpeeds d = w - w0;
    return 0.5 * d.dot(a_inv * d) + h * (frictionPotential(f, w[0]) + frictionPotential(f, w[1]));
  };
  WheelSpeeds w = w0;
  double value = phi(w);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const WheelTorque tau = friction(w);
    const WheelSpeeds gradient = a_inv * (w - w0) + h * tau;
    Eigen::Matrix2d hessian = a_inv;
    for (int i = 0; i < 2; ++i) {
      const double x = std::abs(w[i]) / f.smoothing_radps;
      const double sech = x > 40.0 ? 0.0 : 1.0 / std::cosh(x);
      hessian(i, i) += h * (f.viscous_Nms + f.coulomb_Nm / f.smoothing_radps * sech * sech);
    }
    const WheelSpeeds step = -(hessian.inverse() * gradient);
    double scale = 1.0;
    WheelSpeeds next = w + step;
    double next_value = phi(next);
    while (next_value > value && scale > 1e-12) {
      scale *= 0.5;
      next = w + scale * step;
      next_value = phi(next);
    }
    const bool converged = (next - w).norm() <= 1e-13 * (1.0 + w0.norm());
    if (!(next_value <= value)) break;  // no decrease left: w is the minimiser to rounding
    w = next;
    value = next_value;
    if (converged) break;
  }
  // Back to body velocities: v = r (w_r + w_l)/2, ω = r (w_r − w_l)/(2L).
  s[state_index::kV] = p.wheel_radius_m * (w[0] + w[1]) / 2.0;
  s[state_index::kOmega] = p.wheel_radius_m * (w[0] - w[1]) / (2.0 * p.half_track_m);
}

}  // namespace wmr
