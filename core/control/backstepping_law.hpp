#pragma once
// The kinematic backstepping law of the paper's section 3.
//
//   e1 =  cosθ (x_r − x) + sinθ (y_r − y)                               eq. (21)
//   e2 = −sinθ (x_r − x) + cosθ (y_r − y)
//   e3 = wrap(θ_r − θ) in (−π, π]
//   v_c = v_r cos e3 + k1 e1,   ω_c = ω_r + k2 v_r e2 + k3 v_r sin e3   eq. (22)
//   ė1 = ω e2 − v + v_r cos e3,  ė2 = −ω e1 + v_r sin e3,  ė3 = ω_r − ω  eq. (25), actual V
//   u1 = V̇_c + k4 (V_c − V)                                            eq. (23-24)
//   V* = ½(e1² + e2²) + (1 − cos e3)/k2   (docs/model.md §4: the paper's eq. (31) is inconsistent)

#include <Eigen/Core>

#include "control/gains.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// Wraps an angle into (−π, π] [rad].
double wrapAngle(double angle);

struct TrackingError {
  double e1 = 0.0;  ///< along the robot's heading [m]
  double e2 = 0.0;  ///< across the robot's heading [m]
  double e3 = 0.0;  ///< orientation, wrapped [rad]
};

struct BacksteppingOutput {
  TrackingError error;
  Eigen::Vector2d v_c;      ///< V_c = [v_c, ω_c], eq. (22)
  Eigen::Vector2d v_c_dot;  ///< V̇_c
  Eigen::Vector2d u1;       ///< eq. (23)
  double cos_e3 = 1.0;      ///< cos e3, as eq. (22) used it (V* reuses it)
};

/// Eq. (21): the pose error in the robot frame.
TrackingError trackingError(const ReferenceSample& ref, double x, double y, double theta);

/// Eq. (21-25) at one instant: errors, V_c, V̇_c (with the actual V) and u1.
BacksteppingOutput backstepping(const Gains& g, const ReferenceSample& ref, double x, double y,
                                double theta, double v, double omega);

/// The Lyapunov function V* of docs/model.md §4 [m²].
double lyapunov(const TrackingError& e, double k2);
/// The same with cos e3 already at hand (the law's: the simulator's one cosine fewer per sample).
double lyapunov(const TrackingError& e, double k2, double cos_e3);

}  // namespace wmr
