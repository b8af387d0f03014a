#include "control/backstepping_law.hpp"

#include <cmath>
#include <numbers>

namespace wmr {

double wrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Within (−π, π) std::remainder returns its argument exactly (the quotient rounds to 0): the
  // usual case in a run, taken without the call (5 % of a simulation's time). The same numbers.
  if (std::abs(angle) < std::numbers::pi) return angle;
  double wrapped = std::remainder(angle, kTwoPi);  // in [−π, π]
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

TrackingError trackingError(const ReferenceSample& ref, double x, double y, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double dx = ref.x - x, dy = ref.y - y;
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(ref.theta - theta)};  // eq. (21)
}

BacksteppingOutput backstepping(const Gains& g, const ReferenceSample& ref, double x, double y,
                                double theta, double v, double omega) {
  BacksteppingOutput out;
  const TrackingError e = trackingError(ref, x, y, theta);
  out.error = e;
  const double cos_e3 = std::cos(e.e3), sin_e3 = std::sin(e.e3);
  out.cos_e3 = cos_e3;

  // eq. (22)
  const double v_c = ref.v * cos_e3 + g.k1 * e.e1;
  const double w_c = ref.omega + g.k2 * ref.v * e.e2 + g.k3 * ref.v * sin_e3;
  out.v_c = {v_c, w_c};

  // eq. (25) with the actual velocities
  const double e1_dot = omega * e.e2 - v + ref.v * cos_e3;
  const double e2_dot = -omega * e.e1 + ref.v * sin_e3;
  const double e3_dot = ref.omega - omega;

  // time derivative of eq. (22)
  const double v_c_dot = ref.v_dot * cos_e3 - ref.v * sin_e3 * e3_dot + g.k1 * e1_dot;
  const double w_c_dot = ref.omega_dot + g.k2 * (ref.v_dot * e.e2 + ref.v * e2_dot) +
                         g.k3 * (ref.v_dot * sin_e3 + ref.v * cos_e3 * e3_dot);
  out.v_c_dot = {v_c_dot, w_c_dot};

  // eq. (23-24): u1 = V̇_c − K2 (V − V_c), K2 = diag(k4, k4)
  out.u1 = {v_c_dot + g.k4 * (v_c - v), w_c_dot + g.k4 * (w_c - omega)};
  return out;
}

double lyapunov(const TrackingError& e, double k2) { return lyapunov(e, k2, std::cos(e.e3)); }

double lyapunov(const TrackingError& e, double k2, double cos_e3) {
  return 0.5 * (e.e1 * e.e1 + e.e2 * e.e2) + (1.0 - cos_e3) / k2;
}

}  // namespace wmr
