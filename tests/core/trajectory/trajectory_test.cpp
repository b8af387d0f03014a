#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "trajectory/trajectory_type.hpp"

#include "support/paper_cases.hpp"

#include "trajectory/circle.hpp"
#include "trajectory/lemniscate.hpp"
#include "trajectory/line.hpp"

namespace wmr {
namespace {

std::vector<std::shared_ptr<Trajectory>> paperTrajectories() {
  return {std::make_shared<Circle>(CircleParams{}), std::make_shared<Lemniscate>(LemniscateParams{}),
          std::make_shared<Line>(LineParams{})};
}

double central(const std::function<double(double)>& f, double t, double h) { return (f(t + h) - f(t - h)) / (2 * h); }

TEST(TrajectoryTest, AnalyticDerivativesAgreeWithFiniteDifferences) {
  const double h = 1e-4;
  for (const auto& traj : paperTrajectories()) {
    for (double t = 0.3; t < 120.0; t += 0.77) {
      const ReferenceSample s = traj->at(t);
      const double xd = central([&](double u) { return traj->at(u).x; }, t, h);
      const double yd = central([&](double u) { return traj->at(u).y; }, t, h);
      SCOPED_TRACE(traj->type() + " at t=" + std::to_string(t));
      // eq. (16-17): ẋ_r = v_r cos θ_r, ẏ_r = v_r sin θ_r
      EXPECT_NEAR(xd, s.v * std::cos(s.theta), 1e-8);
      EXPECT_NEAR(yd, s.v * std::sin(s.theta), 1e-8);
      EXPECT_NEAR(central([&](double u) { return traj->at(u).theta; }, t, h), s.omega, 1e-7);  // eq. (18)
      EXPECT_NEAR(central([&](double u) { return traj->at(u).v; }, t, h), s.v_dot, 1e-8);
      EXPECT_NEAR(central([&](double u) { return traj->at(u).omega; }, t, h), s.omega_dot, 1e-7);
    }
  }
}

TEST(TrajectoryTest, HeadingHasNoJumps) {
  for (const auto& traj : paperTrajectories()) {
    double previous = traj->at(0.0).theta;
    double largest_step = 0.0;
    for (double t = 0.01; t < 200.0; t += 0.01) {
      const double theta = traj->at(t).theta;
      largest_step = std::max(largest_step, std::abs(theta - previous));
      previous = theta;
    }
    // The fastest turn of the paper's shapes is the lemniscate's ≈ 0.74 rad/s: 0.0074 rad per 10 ms.
    EXPECT_LT(largest_step, 0.01) << traj->type();
  }
}

TEST(TrajectoryTest, CircleHasThePapersSpeedAndStart) {
  const ReferenceSample s = Circle(CircleParams{}).at(0.0);
  EXPECT_DOUBLE_EQ(s.x, 2.0);  // q_r(0) = [2, 0, π/2]
  EXPECT_DOUBLE_EQ(s.y, 0.0);
  EXPECT_DOUBLE_EQ(s.theta, std::numbers::pi / 2);
  EXPECT_NEAR(s.v, 0.1, 1e-15);      // R · 2π/P = 1 · 2π/(20π)
  EXPECT_NEAR(s.omega, 0.1, 1e-15);  // 2π/(20π)
  const ReferenceSample lap = Circle(CircleParams{}).at(20 * std::numbers::pi);
  EXPECT_NEAR(lap.x, 2.0, 1e-12);
  EXPECT_NEAR(lap.theta, std::numbers::pi / 2 + 2 * std::numbers::pi, 1e-12);  // unwrapped
}

TEST(TrajectoryTest, LemniscateStartsAtAtanTwoAndRepeatsEveryLap) {
  const Lemniscate lem{LemniscateParams{}};
  const ReferenceSample s = lem.at(0.0);
  EXPECT_DOUBLE_EQ(s.x, 0.75);
  EXPECT_DOUBLE_EQ(s.y, 0.0);
  EXPECT_NEAR(s.theta, std::atan(2.0), 1e-15);  // ẏ/ẋ = 2b·α/(a·α) = 2
  // v_r(0) = α √(a² + 4b²) = (2π/50) · 0.75 · √5
  EXPECT_NEAR(s.v, 2 * std::numbers::pi / 50 * 0.75 * std::sqrt(5.0), 1e-15);
  for (double t = 0.0; t < 50.0; t += 1.3) EXPECT_NEAR(lem.at(t + 50.0).theta, lem.at(t).theta, 1e-9) << t;
}

TEST(TrajectoryTest, LineMovesAlongItsHeading) {
  const ReferenceSample s = Line(LineParams{}).at(10.0);
  EXPECT_NEAR(s.x, 1.0 + 0.1 * std::cos(0.463) * 10.0, 1e-15);  // 1 + 0.8947 v_r t
  EXPECT_NEAR(s.y, 2.0 + 0.1 * std::sin(0.463) * 10.0, 1e-15);  // 2 + 0.4466 v_r t
  EXPECT_DOUBLE_EQ(s.theta, 0.463);
  EXPECT_DOUBLE_EQ(s.omega, 0.0);
}

TEST(TrajectoryTest, InvalidParametersNameTheFieldByTheTypesFieldTable) {
  TrajectorySpec c = TrajectorySpec::defaults(std::make_shared<const TrajectoryType>(circleType()));
  c.set("period_s", -3);
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)c.make(); }), "trajectory.period_s: expected a number > 0, got -3");
  TrajectorySpec l = TrajectorySpec::defaults(std::make_shared<const TrajectoryType>(lemniscateType()));
  l.set("size_y_m", 0);
  EXPECT_EQ(testing::invalidArgumentMessage([&] { l.validate(); }), "trajectory.size_y_m: expected a number > 0, got 0");
  TrajectorySpec n = TrajectorySpec::defaults(std::make_shared<const TrajectoryType>(lineType()));
  n.set("speed_mps", std::nan(""));
  EXPECT_EQ(testing::invalidArgumentMessage([&] { n.validate(); }), "trajectory.speed_mps: expected a number > 0, got nan");
  n.set("heading_rad", std::numeric_limits<double>::infinity());
  EXPECT_EQ(testing::invalidArgumentMessage([&] { n.validate(); }), "trajectory.heading_rad: expected a finite number, got inf");
}

TEST(TrajectoryTest, EachTypesFactoryBuildsItsShapeFromTheFieldValuesInOrder) {
  for (const auto& type : {circleType(), lemniscateType(), lineType()}) {
    const TrajectorySpec spec = TrajectorySpec::defaults(std::make_shared<const TrajectoryType>(type));
    EXPECT_EQ(spec.make()->type(), type.name);
  }
  // The circle's factory reads the fields in the table's order: centre (2, 3), radius 0.5.
  TrajectorySpec c = TrajectorySpec::defaults(std::make_shared<const TrajectoryType>(circleType()));
  c.set("center_x_m", 2.0);
  c.set("center_y_m", 3.0);
  c.set("radius_m", 0.5);
  const ReferenceSample s = c.make()->at(0.0);
  EXPECT_DOUBLE_EQ(s.x, 2.5);  // c_x + R cos 0
  EXPECT_DOUBLE_EQ(s.y, 3.0);  // c_y + R sin 0
  EXPECT_THROW((void)Circle(CircleParams{0, 0, -1, 1}), std::logic_error);  // the class demands a valid spec
}

}  // namespace
}  // namespace wmr
