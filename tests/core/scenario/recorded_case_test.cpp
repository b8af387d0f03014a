// A logged run's samples as a case's reference: what is taken from the case, what is reset, and
// which uncertainty keys are left out (and said).

#include "scenario/recorded_case.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/paper_cases.hpp"

namespace wmr {
namespace {

UncertainParameter relative(const std::string& key) {
  UncertainParameter p;
  p.key = key;
  p.distribution.fraction = 0.1;
  return p;
}

TEST(RecordedCaseTest, TheSamplesBecomeTheReferenceTheRobotStartsAtRestOnItAndKeysOfTheOldPathAreDropped) {
  Scenario circle = testing::loadPaperCase("circle-1");
  UncertaintySettings u;
  u.parameters = {relative("robot.mass_kg"), relative("trajectory.radius_m"), relative("initial.theta_rad")};
  UncertainParameter start_x;
  start_x.key = "initial.x_m";
  start_x.distribution.kind = Distribution::Kind::Uniform;
  start_x.distribution.lower = -0.1;
  start_x.distribution.upper = 0.1;
  u.parameters.push_back(start_x);
  circle.uncertainty = u;
  // A quarter circle of radius 2 about (0, 2), from (0, 0) heading +x, 0.2 m/s, sampled at 10 Hz.
  std::vector<PathPoint> samples;
  for (int k = 0; k <= 150; ++k) {
    const double t = 0.1 * k, a = 0.1 * t;
    samples.push_back({t + 3.0, 2.0 * std::sin(a), 2.0 - 2.0 * std::cos(a)});  // the log's clock starts at 3 s
  }
  const RecordedCase r = recordedCase(circle, samples, "robot-log.v2.csv", builtinRegistry());
  const Scenario& s = r.scenario;
  EXPECT_EQ(s.name, "robot-log.v2");
  EXPECT_EQ(s.description, "The recorded path robot-log.v2.csv.");
  EXPECT_EQ(s.trajectory.typeName(), "recorded");
  EXPECT_EQ(s.trajectory.points, samples);
  EXPECT_DOUBLE_EQ(s.simulation.duration_s, 15.0);
  EXPECT_NEAR(s.initial.x_m, 0.0, 1e-9);
  EXPECT_NEAR(s.initial.y_m, 0.0, 1e-9);
  EXPECT_NEAR(s.initial.theta_rad, 0.0, 1e-3);  // facing along the path's start
  EXPECT_EQ(s.initial.v_mps, 0.0);
  EXPECT_EQ(s.initial.omega_radps, 0.0);
  EXPECT_FALSE(s.paper_mse);
  EXPECT_FALSE(s.target_mse);
  EXPECT_EQ(s.robot.mass_kg, circle.robot.mass_kg);  // the robot, the gains and the timing are the case's
  EXPECT_EQ(s.gains.k1, circle.gains.k1);
  EXPECT_EQ(s.simulation.sample_period_s, circle.simulation.sample_period_s);
  EXPECT_EQ(r.dropped, (std::vector<std::string>{"trajectory.radius_m", "initial.x_m"}));
  ASSERT_TRUE(s.uncertainty);
  ASSERT_EQ(s.uncertainty->parameters.size(), 2u);
  EXPECT_EQ(s.uncertainty->parameters[0].key, "robot.mass_kg");
  EXPECT_EQ(s.uncertainty->parameters[1].key, "initial.theta_rad");  // relative: drawn around the new start

  // Nothing left to sample: no uncertainty.
  circle.uncertainty->parameters = {relative("trajectory.radius_m")};
  EXPECT_FALSE(recordedCase(circle, samples, "a.csv", builtinRegistry()).scenario.uncertainty);
  // Samples no spline follows (two at one instant) are refused, naming them.
  samples[5].t = samples[4].t;
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)recordedCase(circle, samples, "a.csv", builtinRegistry()); }),
            "trajectory.samples[5].t: expected a time after samples[4]'s 3.4 s, got 3.4");
}

}  // namespace
}  // namespace wmr
