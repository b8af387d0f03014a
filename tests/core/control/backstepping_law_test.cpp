#include "control/backstepping_law.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace wmr {
namespace {

TEST(BacksteppingLawTest, WrapAngleMapsIntoMinusPiToPi) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapAngle(std::numbers::pi), std::numbers::pi);
  EXPECT_DOUBLE_EQ(wrapAngle(-std::numbers::pi), std::numbers::pi);  // (−π, π]
  EXPECT_NEAR(wrapAngle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(wrapAngle(7.0), 7.0 - 2 * std::numbers::pi, 1e-15);
  EXPECT_NEAR(wrapAngle(-20.0), -20.0 + 6 * std::numbers::pi, 1e-14);
}

TEST(BacksteppingLawTest, WrapAngleInsideMinusPiToPiIsBitForBitTheRemainder) {
  // wrapAngle returns angles within (−π, π) without calling std::remainder: the numbers must be
  // the remainder's, bit for bit, up to the edges and beyond them.
  const auto by_remainder = [](double a) {
    double w = std::remainder(a, 2.0 * std::numbers::pi);
    if (w <= -std::numbers::pi) w += 2.0 * std::numbers::pi;
    return w;
  };
  const double pi = std::numbers::pi;
  std::vector<double> angles = {0.0, -0.0, 1e-300, -1e-300, std::nextafter(pi, 0.0), -std::nextafter(pi, 0.0), pi, -pi,
                                std::nextafter(pi, 4.0), -std::nextafter(pi, 4.0), 2 * pi, -2 * pi, 1e6, -1e6};
  for (int k = -4000; k <= 4000; ++k) angles.push_back(k * 1.7e-3 + 1e-7 * k * k);  // ±6.8 rad and beyond
  for (const double a : angles)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(wrapAngle(a)), std::bit_cast<std::uint64_t>(by_remainder(a))) << a;
}

TEST(BacksteppingLawTest, TheLawsCosineIsTheOneTheLyapunovFunctionTakes) {
  ReferenceSample ref;
  ref.x = 0.4;
  ref.y = -0.2;
  ref.theta = 2.9;
  ref.v = 0.1;
  const BacksteppingOutput law = backstepping(Gains{}, ref, 0.1, 0.3, -2.8, 0.05, 0.2);
  EXPECT_EQ(law.cos_e3, std::cos(law.error.e3));
  EXPECT_EQ(lyapunov(law.error, 3.0, law.cos_e3), lyapunov(law.error, 3.0));
}

TEST(BacksteppingLawTest, TrackingErrorIsThePoseErrorInTheRobotFrame) {
  // Robot at the origin facing +y (θ = π/2); reference 1 m ahead (at (0, 1)) and 2 m to the
  // robot's right (x = +2): e1 = 1 (ahead), e2 = −2 (right is −y of the robot frame).
  ReferenceSample ref;
  ref.x = 2.0;
  ref.y = 1.0;
  ref.theta = std::numbers::pi / 2 + 0.25;
  const TrackingError e = trackingError(ref, 0.0, 0.0, std::numbers::pi / 2);
  EXPECT_NEAR(e.e1, 1.0, 1e-15);
  EXPECT_NEAR(e.e2, -2.0, 1e-15);
  EXPECT_NEAR(e.e3, 0.25, 1e-15);
}

TEST(BacksteppingLawTest, ZeroErrorCommandsTheReferenceVelocities) {
  ReferenceSample ref;
  ref.x = 1.0;
  ref.y = 2.0;
  ref.theta = 0.7;
  ref.v = 0.13;
  ref.omega = -0.4;
  const Gains g;
  const BacksteppingOutput out = backstepping(g, ref, 1.0, 2.0, 0.7 + 2 * std::numbers::pi, 0.13, -0.4);
  EXPECT_NEAR(out.v_c[0], 0.13, 1e-15);
  EXPECT_NEAR(out.v_c[1], -0.4, 1e-15);
  EXPECT_NEAR(out.u1.norm(), 0.0, 1e-14);  // V = V_c and V̇_c = 0 for a steady reference
}

TEST(BacksteppingLawTest, CommandAndAccelerationMatchAHandComputation) {
  Gains g;
  g.k1 = 2.0;
  g.k2 = 3.0;
  g.k3 = 4.0;
  g.k4 = 5.0;
  ReferenceSample ref;  // reference at (1, 0) heading 0, robot at the origin heading 0
  ref.x = 1.0;
  ref.v = 0.5;
  ref.omega = 0.2;
  ref.v_dot = 0.1;
  ref.omega_dot = 0.05;
  const double v = 0.3, w = 0.1;
  const BacksteppingOutput out = backstepping(g, ref, 0.0, 0.0, 0.0, v, w);
  // e = (1, 0, 0): v_c = 0.5·1 + 2·1 = 2.5; ω_c = 0.2 + 0 + 0 = 0.2             eq. (22)
  EXPECT_DOUBLE_EQ(out.v_c[0], 2.5);
  EXPECT_DOUBLE_EQ(out.v_c[1], 0.2);
  // ė1 = ω e2 − v + v_r cos e3 = 0 − 0.3 + 0.5 = 0.2; ė2 = −ω e1 + 0 = −0.1; ė3 = 0.2 − 0.1 = 0.1
  // v̇_c = v̇_r − 0 + k1 ė1 = 0.1 + 0.4 = 0.5
  // ω̇_c = ω̇_r + k2 (v̇_r e2 + v_r ė2) + k3 (v̇_r sin e3 + v_r cos e3 ė3) = 0.05 − 0.15 + 0.2 = 0.1
  EXPECT_NEAR(out.v_c_dot[0], 0.5, 1e-15);
  EXPECT_NEAR(out.v_c_dot[1], 0.1, 1e-15);
  // u1 = V̇_c + k4 (V_c − V) = (0.5 + 5·2.2, 0.1 + 5·0.1) = (11.5, 0.6)           eq. (23)
  EXPECT_NEAR(out.u1[0], 11.5, 1e-14);
  EXPECT_NEAR(out.u1[1], 0.6, 1e-15);
}

TEST(BacksteppingLawTest, OrientationErrorIsWrappedSoAFullTurnIsNoError) {
  ReferenceSample ref;
  ref.theta = 0.1 + 4 * std::numbers::pi;
  EXPECT_NEAR(trackingError(ref, 0, 0, 0.1).e3, 0.0, 1e-14);
  ref.theta = std::numbers::pi - 0.05;
  EXPECT_NEAR(trackingError(ref, 0, 0, -std::numbers::pi + 0.05).e3, -0.1, 1e-14);
}

TEST(BacksteppingLawTest, LyapunovFunctionIsHalfTheSquaredDistancePlusTheHeadingTerm) {
  // ½(0.3² + 0.4²) + (1 − cos 0.5)/2 = 0.125 + 0.0612087…
  EXPECT_NEAR(lyapunov({0.3, 0.4, 0.5}, 2.0), 0.125 + (1 - std::cos(0.5)) / 2, 1e-16);
  EXPECT_DOUBLE_EQ(lyapunov({0, 0, 0}, 2.0), 0.0);
}

}  // namespace
}  // namespace wmr
