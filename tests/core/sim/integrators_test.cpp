#include "sim/integrators.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace wmr {
namespace {

// The plant under a held torque from a moving, turning start: the yaw coupling makes it nonlinear.
struct Plant {
  RobotDynamics model{RobotParams{}};
  WheelTorque tau{0.004, 0.001};
  PlantState operator()(const PlantState& s) const { return model.derivative(s, tau); }
};

PlantState start() {
  PlantState s;
  s << 0.3, -0.2, 0.5, 0.15, 0.4, 0.0;
  return s;
}

PlantState integrateRk4(const Plant& f, double span, int steps) {
  PlantState y = start();
  const double h = span / steps;
  for (int i = 0; i < steps; ++i) y = rk4Step(f, y, h);
  return y;
}

TEST(IntegratorsTest, Rk4ErrorFallsSixteenfoldWhenTheStepHalves) {
  const Plant f;
  const double span = 1.0;
  const PlantState exact = integrateRk4(f, span, 4096);
  const double e1 = (integrateRk4(f, span, 16) - exact).norm();
  const double e2 = (integrateRk4(f, span, 32) - exact).norm();
  const double e3 = (integrateRk4(f, span, 64) - exact).norm();
  EXPECT_NEAR(e1 / e2, 16.0, 2.0);
  EXPECT_NEAR(e2 / e3, 16.0, 2.0);
}

TEST(IntegratorsTest, Rk4IsExactForConstantAcceleration) {
  // ẍ = a: RK4 integrates polynomials of degree ≤ 4 in t exactly.
  const auto f = [](const PlantState& s) {
    PlantState d = PlantState::Zero();
    d[0] = s[3];
    d[3] = 2.0;
    return d;
  };
  PlantState y = PlantState::Zero();
  y = rk4Step(f, y, 0.5);
  EXPECT_DOUBLE_EQ(y[0], 0.25);  // x = t² at t = 0.5
  EXPECT_DOUBLE_EQ(y[3], 1.0);
}

TEST(IntegratorsTest, DormandPrinceMeetsItsToleranceAndLandsOnTheEnd) {
  const Plant f;
  const PlantState exact = integrateRk4(f, 1.0, 4096);
  for (const double tol : {1e-6, 1e-9}) {
    DormandPrince dp({tol, tol * 1e-2}, 0.1);
    PlantState y = start();
    ASSERT_TRUE(dp.integrate(f, y, 1.0));
    EXPECT_LT((y - exact).norm(), 100 * tol) << tol;
    EXPECT_GT(dp.evaluations(), 6u);
  }
}

TEST(IntegratorsTest, DormandPrinceGivesUpOnABlowUp) {
  const auto f = [](const PlantState& s) { return PlantState(s.cwiseProduct(s) * 1e3); };  // ẏ = 1000 y²
  DormandPrince dp({1e-8, 1e-10}, 0.01);
  PlantState y = PlantState::Constant(1.0);  // blows up at t = 1e-3
  EXPECT_FALSE(dp.integrate(f, y, 0.1));
}

TEST(IntegratorsTest, DormandPrinceEndsAnIntervalWhoseLastInstantJumps) {
  // v̇ = 0 before t = 1, 0.15 from it on, over [0, 1]: the last step's end stage sees the jump
  // whatever its length, so its error estimate is h · 0.15 / 40 and a tight tolerance rejects
  // every stretched last step. It was tried again forever (issue 28, item 3); now it shrinks
  // until the jump's share passes and the interval ends, with v as good as the tolerance.
  const auto f = [](double t, const PlantState& s) {
    PlantState d = PlantState::Zero();
    d[0] = s[3];
    d[3] = t >= 1.0 ? 0.15 : 0.0;
    return d;
  };
  DormandPrince dp({1e-13, 1e-15}, 0.01);
  PlantState y = PlantState::Zero();
  y[3] = 0.1;
  ASSERT_TRUE(dp.integrateAt(f, y, 0.0, 1.0));
  EXPECT_NEAR(y[3], 0.1, 1e-12);  // the jump acts over no time inside the interval
  EXPECT_NEAR(y[0], 0.1, 1e-12);
  EXPECT_LT(dp.evaluations(), 20000u);
}

}  // namespace
}  // namespace wmr
