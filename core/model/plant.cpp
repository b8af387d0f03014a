#include "model/plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/LU>

#include "common/demand.hpp"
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
  // log cosh x = x − ln 2 + log1p(e^(−2x)); the last term is below 1e-17 x beyond x = 20.
  const double log_cosh = x - std::numbers::ln2 + (x > 20.0 ? 0.0 : std::log1p(std::exp(-2.0 * x)));
  return 0.5 * f.viscous_Nms * w * w + f.coulomb_Nm * f.smoothing_radps * log_cosh;
}

}  // namespace

DisturbanceSignal::DisturbanceSignal(const DisturbanceProfile& profile, std::uint64_t seed, std::uint64_t stream,
                                     double duration_s)
    : constant_(profile.constant) {
  active_ = profile.constant != 0.0 || profile.step || profile.sine || profile.noise;
  if (profile.step) {
    step_at_ = profile.step->at_s;
    step_value_ = profile.step->value;
  }
  if (profile.sine) {
    sine_amplitude_ = profile.sine->amplitude;
    sine_rate_ = 2.0 * std::numbers::pi * profile.sine->frequency_hz;
    sine_phase_ = profile.sine->phase_rad;
  }
  if (profile.noise && profile.noise->std > 0.0) {
    noise_std_ = profile.noise->std;
    knot_rate_ = 2.0 * profile.noise->bandwidth_hz;
    const std::size_t count = noiseKnotCount(*profile.noise, duration_s);
    knots_.resize(count);
    for (std::size_t j = 0; j < count; ++j) knots_[j] = standardNormal(seed, stream, j);
  }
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
  half_track_ = p.half_track_m;
  inv_r_ = 1.0 / p.wheel_radius_m;
  if (friction_) {
    viscous_ = settings_.friction->viscous_Nms;
    coulomb_ = settings_.friction->coulomb_Nm;
    inv_eps_ = 1.0 / settings_.friction->smoothing_radps;
    viscous_stiffness_ = stiffness_gain_ * viscous_;
    far_speed_ = 40.0 * settings_.friction->smoothing_radps * p.wheel_radius_m;
  }
  for (const EffectSpec& e : settings_.effects) {
    modules_.push_back(e.type->make(e.values, p));
    WMR_DEMAND(modules_.back() != nullptr);
  }
  if (settings_.disturbance) {
    force_ = DisturbanceSignal(settings_.disturbance->force_N, settings_.seed, kForceStream, duration_s);
    torque_ = DisturbanceSignal(settings_.disturbance->torque_Nm, settings_.seed, kTorqueStream, duration_s);
    disturbed_ = force_.active() || torque_.active();
    shared_blend_ = force_.knotRate() == torque_.knotRate();  // also when neither has noise
  }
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

double Plant::frictionSlope(double wheel_speed) const {
  const FrictionParams& f = *settings_.friction;
  const double x = std::abs(wheel_speed) / f.smoothing_radps;
  const double sech = x > 40.0 ? 0.0 : 1.0 / std::cosh(x);
  return f.viscous_Nms + f.coulomb_Nm / f.smoothing_radps * sech * sech;
}

double Plant::stiffnessAt(double wheel_speed) const { return stiffness_gain_ * frictionSlope(wheel_speed); }

bool Plant::frictionStiffNearZero(const PlantState& s, const PlantState& rate, double h) const {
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

WheelSpeeds Plant::coulombGuess(const WheelSpeeds& w0, const Eigen::Matrix2d& a_inv, double h) const {
  // The same step with exact Coulomb friction, c sign(w) in place of c tanh(w/ε): its optimality
  // condition M w + h c σ = A⁻¹ w0, M = A⁻¹ + h b, σ_i = sign(w_i) or, for a wheel that sticks
  // (w_i = 0), any σ_i in [−1, 1]. Each wheel slips forwards, backwards or sticks: of the nine
  // cases the one consistent with its signs is the solution. The tanh step's solution is within
  // ε of it, so Newton's method starts there (a stuck wheel at w = ε atanh σ).
  const FrictionParams& f = *settings_.friction;
  const Eigen::Matrix2d m = a_inv + h * f.viscous_Nms * Eigen::Matrix2d::Identity();
  const WheelSpeeds rhs = a_inv * w0;
  const double hc = h * f.coulomb_Nm;
  if (hc <= 0.0) return m.inverse() * rhs;
  for (int right = -1; right <= 1; ++right) {
    for (int left = -1; left <= 1; ++left) {
      const int sigma[2] = {right, left};
      Eigen::Matrix2d q;
      WheelSpeeds b = rhs;
      for (int i = 0; i < 2; ++i) {
        if (sigma[i] != 0) {
          q.col(i) = m.col(i);  // unknown w_i
          b[i] -= hc * sigma[i];
        } else {
          q.col(i) = hc * Eigen::Vector2d::Unit(i);  // unknown σ_i, w_i = 0
        }
      }
      const double det = q.determinant();
      if (!(std::abs(det) > 0.0)) continue;
      const WheelSpeeds z = q.inverse() * b;
      bool consistent = true;
      for (int i = 0; i < 2; ++i) consistent = consistent && (sigma[i] != 0 ? z[i] * sigma[i] > 0.0 : std::abs(z[i]) <= 1.0);
      if (!consistent) continue;
      WheelSpeeds w;
      for (int i = 0; i < 2; ++i)
        w[i] = sigma[i] != 0 ? z[i] : f.smoothing_radps * std::atanh(std::clamp(z[i], -1.0 + 1e-15, 1.0 - 1e-15));
      return w;
    }
  }
  return w0;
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
  WheelSpeeds w = coulombGuess(w0, a_inv, h);
  const auto back = [&](const WheelSpeeds& speeds) {  // to body velocities:
    // v = r (w_r + w_l)/2, ω = r (w_r − w_l)/(2L).
    s[state_index::kV] = p.wheel_radius_m * (speeds[0] + speeds[1]) / 2.0;
    s[state_index::kOmega] = p.wheel_radius_m * (speeds[0] - speeds[1]) / (2.0 * p.half_track_m);
  };
  // Usually the guess already solves the tanh step to rounding (a slipping wheel's tanh is ±1, a
  // stuck one's is σ by construction): then Newton's method is not needed.
  const auto residual = [&](const WheelSpeeds& speeds) -> WheelSpeeds { return a_inv * (speeds - w0) + h * friction(speeds); };
  WheelSpeeds gradient = residual(w);
  const double scale = (a_inv * w0).norm() + h * f.coulomb_Nm + h * f.viscous_Nms * w0.norm();
  if (gradient.norm() <= 1e-9 * scale) return back(w);
  // Newton's method. A full step that shrinks the residual is taken as it is (the usual case from
  // the guess: quadratic convergence); otherwise Φ decides, halving the step until it falls.
  for (int iteration = 0; iteration < 100; ++iteration) {
    Eigen::Matrix2d hessian = a_inv;
    for (int i = 0; i < 2; ++i) hessian(i, i) += h * frictionSlope(w[i]);
    const WheelSpeeds step = -(hessian.inverse() * gradient);
    WheelSpeeds next = w + step;
    WheelSpeeds next_gradient = residual(next);
    if (!(next_gradient.norm() < gradient.norm())) {
      const double value = phi(w);
      double fraction = 1.0, next_value = phi(next);
      while (next_value > value && fraction > 1e-12) {
        fraction *= 0.5;
        next = w + fraction * step;
        next_value = phi(next);
      }
      if (!(next_value <= value)) break;  // no decrease left: w is the minimiser to rounding
      next_gradient = residual(next);
    }
    const bool converged = (next - w).norm() <= 1e-13 * (1.0 + w0.norm());
    w = next;
    gradient = next_gradient;
    if (converged) break;
  }
  back(w);
}

}  // namespace wmr
