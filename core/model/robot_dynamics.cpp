#include "model/robot_dynamics.hpp"

#include <cmath>

#include <Eigen/LU>

namespace wmr {

RobotDynamics::RobotDynamics(const RobotParams& params) : params_(params) {
  params_.validate();
  const double m = params_.mass_kg, d = params_.com_offset_m, r = params_.wheel_radius_m;
  inertia_ = params_.inertia();
  inv_mr_ = 1.0 / (m * r);
  com_offset_ = d;
  md_over_i_ = m * d / inertia_;
  l_over_ir_ = params_.half_track_m / (inertia_ * r);
}

Eigen::Matrix3d RobotDynamics::massMatrix(const Pose& q) const {
  const double m = params_.mass_kg, d = params_.com_offset_m;
  const double s = std::sin(q[2]), c = std::cos(q[2]);
  Eigen::Matrix3d M;
  M << m, 0.0, m * d * s,
       0.0, m, -m * d * c,
       m * d * s, -m * d * c, inertia_;
  return M;
}

Eigen::Matrix<double, 3, 2> RobotDynamics::inputMatrix(const Pose& q) const {
  const double r = params_.wheel_radius_m, L = params_.half_track_m;
  const double s = std::sin(q[2]), c = std::cos(q[2]);
  Eigen::Matrix<double, 3, 2> B;
  B << c, c,
       s, s,
       L, -L;
  return B / r;
}

Eigen::Matrix3d RobotDynamics::coriolisMatrix(const Pose& q, const Eigen::Vector3d& q_dot) const {
  const double m = params_.mass_kg, d = params_.com_offset_m;
  const double theta_dot = q_dot[2];
  Eigen::Matrix3d Vm = Eigen::Matrix3d::Zero();
  Vm(0, 2) = m * d * theta_dot * std::cos(q[2]);
  Vm(1, 2) = m * d * theta_dot * std::sin(q[2]);
  return Vm;
}

Eigen::Vector3d RobotDynamics::constraintMatrixT(const Pose& q) {
  return {std::sin(q[2]), -std::cos(q[2]), 0.0};
}

Eigen::Matrix<double, 3, 2> RobotDynamics::kinematicMatrix(const Pose& q) {
  Eigen::Matrix<double, 3, 2> S;
  S << std::cos(q[2]), 0.0,
       std::sin(q[2]), 0.0,
       0.0, 1.0;
  return S;
}

Eigen::Matrix<double, 3, 2> RobotDynamics::kinematicMatrixRate(const Pose& q, const BodyVelocity& V) {
  // d/dt S(q) with θ̇ = ω.
  const double w = V[1];
  Eigen::Matrix<double, 3, 2> S_dot;
  S_dot << -std::sin(q[2]) * w, 0.0,
            std::cos(q[2]) * w, 0.0,
            0.0, 0.0;
  return S_dot;
}

ReducedMatrices RobotDynamics::reduce(const Pose& q, const BodyVelocity& V) const {
  const Eigen::Matrix<double, 3, 2> S = kinematicMatrix(q);
  const Eigen::Vector3d q_dot = S * V;
  const Eigen::Matrix3d M = massMatrix(q);
  ReducedMatrices out;
  out.m_bar = S.transpose() * M * S;
  out.v_bar = S.transpose() * (M * kinematicMatrixRate(q, V) + coriolisMatrix(q, q_dot) * S);
  out.b_bar = S.transpose() * inputMatrix(q);
  return out;
}

Eigen::Vector2d RobotDynamics::generalisedForce(const BodyVelocity& V, const Eigen::Vector2d& u) const {
  const double m = params_.mass_kg, d = params_.com_offset_m;
  const double v = V[0], w = V[1];
  // M̄ u + V̄ V with M̄ = diag(m, I), V̄ = [0, m d ω; −m d ω, 0].
  return {m * u[0] + m * d * w * w, inertia_ * u[1] - m * d * w * v};
}

WheelTorque RobotDynamics::computedTorque(const BodyVelocity& V, const Eigen::Vector2d& u) const {
  const Eigen::Vector2d f = generalisedForce(V, u);
  // B̄⁻¹ = (r/2) [1, 1/L; 1, −1/L]: eq. (38).
  const double r = params_.wheel_radius_m, L = params_.half_track_m;
  const double sum = f[0] * r, diff = f[1] * r / L;
  return {0.5 * (sum + diff), 0.5 * (sum - diff)};
}

BodyVelocity RobotDynamics::acceleration(const BodyVelocity& V, const WheelTorque& tau,
                                         const Eigen::Vector3d& tau_d, double theta) const {
  const double m = params_.mass_kg, d = params_.com_offset_m;
  const double r = params_.wheel_radius_m, L = params_.half_track_m;
  const double v = V[0], w = V[1];
  // Sᵀ τ_d projects the generalised disturbance on the body axes.
  const double dist_v = std::cos(theta) * tau_d[0] + std::sin(theta) * tau_d[1];
  const double dist_w = tau_d[2];
  const double force = (tau[0] + tau[1]) / r - m * d * w * w - dist_v;
  const double moment = L * (tau[0] - tau[1]) / r + m * d * v * w - dist_w;
  return {force / m, moment / inertia_};
}

}  // namespace wmr
