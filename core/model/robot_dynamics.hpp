#pragma once
// The robot's equations of motion, paper section 2.
//
// Full model, eq. (1):  M(q) q̈ + V_m(q, q̇) q̇ + τ_d = B(q) τ − Aᵀ(q) λ   (F = G = 0)
// with q = [x, y, θ] (the centre of mass C), body velocities V = [v, ω] and q̇ = S(q) V, eq. (4-6).
// Multiplying by Sᵀ removes the constraint force (SᵀAᵀ = 0) and gives the reduced model, eq. (14):
//   M̄ V̇ + V̄ V + Sᵀ τ_d = B̄ τ,   M̄ = SᵀMS,  V̄ = Sᵀ(MṠ + V_m S),  B̄ = SᵀB.
// Worked out from eq. (8-13):  M̄ = diag(m, I),  V̄ = [0, m d ω; −m d ω, 0],  B̄ = (1/r)[1 1; L −L],
// i.e.  m v̇ + m d ω² = (τ_r + τ_l)/r   and   I ω̇ − m d v ω = L (τ_r − τ_l)/r.
// The full matrices are kept so that tests check the closed form against the products.

#include <cmath>

#include <Eigen/Core>

#include "model/robot_params.hpp"

namespace wmr {

using Pose = Eigen::Vector3d;        ///< q = [x [m], y [m], θ [rad]]
using BodyVelocity = Eigen::Vector2d;  ///< V = [v [m/s], ω [rad/s]]
using WheelTorque = Eigen::Vector2d;   ///< τ = [τ_r, τ_l] [N·m], eq. (12)

/// Plant state [x, y, θ, v, ω, s]: pose of C, body velocities and s = ∫v dt, the distance rolled
/// along the heading [m] (with θ it gives the wheel angles an encoder counts, docs/model.md §10;
/// nothing feeds back from it, so the first five components are those of the paper's model).
using PlantState = Eigen::Matrix<double, 6, 1>;
namespace state_index {
inline constexpr int kX = 0, kY = 1, kTheta = 2, kV = 3, kOmega = 4, kDistance = 5;
}

/// The reduced matrices of eq. (14) at one state.
struct ReducedMatrices {
  Eigen::Matrix2d m_bar;  ///< M̄ = SᵀMS
  Eigen::Matrix2d v_bar;  ///< V̄ = Sᵀ(MṠ + V_m S)
  Eigen::Matrix2d b_bar;  ///< B̄ = SᵀB
};

class RobotDynamics {
 public:
  /// Validates the parameters (throws std::invalid_argument naming the field).
  explicit RobotDynamics(const RobotParams& params);

  const RobotParams& params() const { return params_; }

  // --- full model, eq. (4-11) ---
  Eigen::Matrix3d massMatrix(const Pose& q) const;                              ///< M(q), eq. (8)
  Eigen::Matrix<double, 3, 2> inputMatrix(const Pose& q) const;                 ///< B(q), eq. (9)
  Eigen::Matrix3d coriolisMatrix(const Pose& q, const Eigen::Vector3d& q_dot) const;  ///< V_m, eq. (10)
  static Eigen::Vector3d constraintMatrixT(const Pose& q);                      ///< Aᵀ(q), eq. (11)
  static Eigen::Matrix<double, 3, 2> kinematicMatrix(const Pose& q);            ///< S(q), eq. (4-6)
  static Eigen::Matrix<double, 3, 2> kinematicMatrixRate(const Pose& q, const BodyVelocity& V);  ///< Ṡ

  /// Eq. (14) formed from the full matrices: the reference the closed form is tested against.
  ReducedMatrices reduce(const Pose& q, const BodyVelocity& V) const;

  // --- reduced model in closed form (the hot path) ---
  /// M̄ u + V̄ V: the generalised force [N, N·m] that produces body acceleration u.
  Eigen::Vector2d generalisedForce(const BodyVelocity& V, const Eigen::Vector2d& u) const;
  /// τ = B̄⁻¹ (M̄ u + V̄ V), eq. (38): the wheel torques that give body acceleration u.
  WheelTorque computedTorque(const BodyVelocity& V, const Eigen::Vector2d& u) const;
  /// Forward dynamics V̇ = M̄⁻¹(B̄τ − V̄V − Sᵀτ_d); τ_d is the disturbance in generalised
  /// coordinates [N, N, N·m].
  BodyVelocity acceleration(const BodyVelocity& V, const WheelTorque& tau,
                            const Eigen::Vector3d& tau_d = Eigen::Vector3d::Zero(),
                            double theta = 0.0) const;

  /// ẋ of the plant state under held torques (no disturbance): q̇ = S(q)V and V̇ above.
  PlantState derivative(const PlantState& s, const WheelTorque& tau) const {
    const double v = s[state_index::kV], w = s[state_index::kOmega], th = s[state_index::kTheta];
    PlantState d;
    d[state_index::kX] = v * std::cos(th);
    d[state_index::kY] = v * std::sin(th);
    d[state_index::kTheta] = w;
    d[state_index::kV] = (tau[0] + tau[1]) * inv_mr_ - com_offset_ * w * w;
    d[state_index::kOmega] = (tau[0] - tau[1]) * l_over_ir_ + md_over_i_ * v * w;
    d[state_index::kDistance] = v;
    return d;
  }
  /// The same for wheel torques τ_r, τ_l with extra body accelerations added [m/s², rad/s²]: the
  /// plant's friction and disturbance (model/plant.hpp), in scalars so that nothing is stored as
  /// scalars and read back as packets in the inner loop.
  PlantState derivative(const PlantState& s, double tau_r, double tau_l, double accel_v, double accel_omega) const {
    const double v = s[state_index::kV], w = s[state_index::kOmega], th = s[state_index::kTheta];
    PlantState d;
    d[state_index::kX] = v * std::cos(th);
    d[state_index::kY] = v * std::sin(th);
    d[state_index::kTheta] = w;
    d[state_index::kV] = (tau_r + tau_l) * inv_mr_ - com_offset_ * w * w + accel_v;
    d[state_index::kOmega] = (tau_r - tau_l) * l_over_ir_ + md_over_i_ * v * w + accel_omega;
    d[state_index::kDistance] = v;
    return d;
  }

 private:
  RobotParams params_;
  double inertia_;    // I [kg·m²]
  double inv_mr_;     // 1/(m r)
  double com_offset_;  // d [m] (m d ω² / m)
  double md_over_i_;  // m d / I, the yaw coupling of docs/model.md §8 (≈ 31.4 with Table 2)
  double l_over_ir_;  // L/(I r)
};

}  // namespace wmr
