#include "model/robot_dynamics.hpp"

#include <random>
#include <stdexcept>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "support/paper_cases.hpp"

namespace wmr {
namespace {

class RobotDynamicsTest : public ::testing::Test {
 protected:
  RobotParams params;
  RobotDynamics model{params};
  std::mt19937_64 rng{12345};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
};

TEST_F(RobotDynamicsTest, InertiaAddsTheOffsetTermOfEq13) {
  // I = I_c + m d² = 3.6e-5 + 0.65 · 0.03² = 3.6e-5 + 5.85e-4 = 6.21e-4 kg·m²
  EXPECT_NEAR(params.inertia(), 6.21e-4, 1e-15);
}

TEST_F(RobotDynamicsTest, ConstraintIsAnnihilatedByTheKinematicMatrix) {
  for (int i = 0; i < 100; ++i) {
    const Pose q(uniform(-5, 5), uniform(-5, 5), uniform(-10, 10));
    const Eigen::RowVector2d product = RobotDynamics::constraintMatrixT(q).transpose() * RobotDynamics::kinematicMatrix(q);
    EXPECT_NEAR(product.norm(), 0.0, 1e-15);
  }
}

TEST_F(RobotDynamicsTest, ReducedMatricesEqualTheHandDerivedOnes) {
  const double m = params.mass_kg, d = params.com_offset_m, r = params.wheel_radius_m, L = params.half_track_m;
  const double I = params.inertia();
  for (int i = 0; i < 100; ++i) {
    const Pose q(uniform(-5, 5), uniform(-5, 5), uniform(-10, 10));
    const BodyVelocity V(uniform(-2, 2), uniform(-5, 5));
    const ReducedMatrices red = model.reduce(q, V);
    Eigen::Matrix2d m_bar, v_bar, b_bar;
    m_bar << m, 0, 0, I;                         // SᵀMS = diag(m, I)
    v_bar << 0, m * d * V[1], -m * d * V[1], 0;  // Sᵀ(MṠ + V_m S)
    b_bar << 1 / r, 1 / r, L / r, -L / r;        // SᵀB
    EXPECT_LT((red.m_bar - m_bar).norm(), 1e-14);
    EXPECT_LT((red.v_bar - v_bar).norm(), 1e-14);
    EXPECT_LT((red.b_bar - b_bar).norm(), 1e-12);
  }
}

TEST_F(RobotDynamicsTest, ClosedFormAccelerationSolvesTheReducedModelFromTheFullMatrices) {
  for (int i = 0; i < 100; ++i) {
    const Pose q(uniform(-5, 5), uniform(-5, 5), uniform(-10, 10));
    const BodyVelocity V(uniform(-2, 2), uniform(-5, 5));
    const WheelTorque tau(uniform(-0.1, 0.1), uniform(-0.1, 0.1));
    const ReducedMatrices red = model.reduce(q, V);
    const Eigen::Vector2d expected = red.m_bar.inverse() * (red.b_bar * tau - red.v_bar * V);
    EXPECT_LT((model.acceleration(V, tau) - expected).norm(), 1e-9 * (1 + expected.norm()));
    PlantState s;
    s << q, V, 0.0;
    EXPECT_LT((model.derivative(s, tau).segment<2>(state_index::kV) - expected).norm(), 1e-9 * (1 + expected.norm()));
    const Eigen::Vector3d q_dot = RobotDynamics::kinematicMatrix(q) * V;
    EXPECT_LT((model.derivative(s, tau).head<3>() - q_dot).norm(), 1e-15);
  }
}

TEST_F(RobotDynamicsTest, ComputedTorqueProducesTheRequestedAcceleration) {
  for (int i = 0; i < 100; ++i) {
    const BodyVelocity V(uniform(-2, 2), uniform(-5, 5));
    const Eigen::Vector2d u(uniform(-3, 3), uniform(-30, 30));
    const WheelTorque tau = model.computedTorque(V, u);  // eq. (38)
    EXPECT_LT((model.acceleration(V, tau) - u).norm(), 1e-10 * (1 + u.norm()));
  }
}

TEST_F(RobotDynamicsTest, DisturbanceEntersThroughSTransposed) {
  // A pure x force of 1 N on a robot heading 60° pushes forward by cos 60° = 0.5 N: v̇ = −0.5/m.
  const Eigen::Vector3d tau_d(1.0, 0.0, 0.0);
  const BodyVelocity a = model.acceleration(BodyVelocity::Zero(), WheelTorque::Zero(), tau_d, M_PI / 3);
  EXPECT_NEAR(a[0], -0.5 / params.mass_kg, 1e-12);
  EXPECT_NEAR(a[1], 0.0, 1e-15);
}

TEST_F(RobotDynamicsTest, InvalidParametersNameTheField) {
  RobotParams bad;
  bad.mass_kg = -1;
  EXPECT_EQ(testing::invalidArgumentMessage([&] { RobotDynamics{bad}; }),
            "robot.mass_kg: expected a number > 0, got -1");
  bad = RobotParams{};
  bad.wheel_radius_m = std::nan("");
  EXPECT_THROW(RobotDynamics{bad}, std::invalid_argument);
  bad = RobotParams{};
  bad.com_offset_m = 0.0;
  EXPECT_THROW(RobotDynamics{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace wmr
