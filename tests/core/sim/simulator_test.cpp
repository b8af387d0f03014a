#include "sim/simulator.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "control/controller.hpp"
#include "support/paper_cases.hpp"

namespace wmr {
namespace {

using testing::kPaperCaseNames;
using testing::loadPaperCase;
using testing::simulate;

bool allFinite(const RunLog& log) {
  for (const Sample& s : log.samples)
    for (double v : sampleValues(s))
      if (!std::isfinite(v)) return false;
  return true;
}

TEST(SimulatorTest, EveryPaperCaseRunsToOkWithTheDefaultGains) {
  for (const std::string& name : kPaperCaseNames) {
    const Scenario s = loadPaperCase(name);
    EXPECT_EQ(s.gains, Gains{}) << name << " ships the documented default gains";
    RunLog log;
    const RunSummary r = simulate(s, &log);
    EXPECT_EQ(r.status, RunStatus::Ok) << name;
    EXPECT_EQ(r.samples, s.simulation.sampleCount() + 1) << name;
    EXPECT_TRUE(allFinite(log)) << name;
    // The controller must actually track: the error at the end is far below the initial one.
    const Sample& last = log.samples.back();
    EXPECT_LT(std::hypot(last.x_r - last.x, last.y_r - last.y), 0.05) << name;
  }
}

TEST(SimulatorTest, LogStartsAtTheInitialStateAndSamplesAreExactMultiplesOfT0) {
  const Scenario s = loadPaperCase("circle-1");
  RunLog log;
  simulate(s, &log);
  ASSERT_EQ(log.samples.size(), 629u);  // N = round(20π / 0.1) = 628, k = 0 … 628
  const Sample& first = log.samples.front();
  EXPECT_EQ(first.t, 0.0);
  EXPECT_EQ(first.x, 2.5);
  EXPECT_EQ(first.theta, M_PI);
  EXPECT_EQ(first.v, 0.0);
  EXPECT_EQ(first.x_r, 2.0);
  // e at t = 0: robot at (2.5, 0) facing −x, reference at (2, 0): 0.5 m straight ahead.
  EXPECT_NEAR(first.e1, 0.5, 1e-15);
  EXPECT_NEAR(first.e2, 0.0, 1e-15);
  EXPECT_NEAR(first.e3, -M_PI / 2, 1e-15);
  for (std::size_t k = 0; k < log.samples.size(); ++k) EXPECT_EQ(log.samples[k].t, static_cast<double>(k) * 0.1);
}

TEST(SimulatorTest, LogIsReservedUpFrontSoSteppingDoesNotReallocate) {
  const Scenario s = loadPaperCase("line-1");
  RunLog log;
  simulate(s, &log);
  EXPECT_EQ(log.samples.capacity(), s.simulation.sampleCount() + 1);
  EXPECT_EQ(log.samples.size(), log.samples.capacity());
}

double worstLyapunovRise(const std::string& name, double sample_period_s, RunLog* log_out = nullptr) {
  Scenario s = loadPaperCase(name);
  s.controller = builtinRegistry().controller("kinematic");
  s.simulation.sample_period_s = sample_period_s;
  s.simulation.step_s = sample_period_s;
  RunLog log;
  EXPECT_EQ(simulate(s, &log).status, RunStatus::Ok) << name;
  double worst_rise = 0.0;
  for (std::size_t k = 1; k < log.samples.size(); ++k)
    worst_rise = std::max(worst_rise, log.samples[k].lyapunov - log.samples[k - 1].lyapunov);
  if (log_out != nullptr) *log_out = std::move(log);
  return worst_rise;
}

TEST(SimulatorTest, LyapunovFunctionNeverRisesUnderTheKinematicController) {
  // V̇* = −k1 e1² − (k3/k2) v_r sin² e3 ≤ 0 under perfect velocity tracking (docs/model.md §4). A held
  // command satisfies that only up to the hold's own defect, which vanishes like T0³ (the next
  // test), so at T0 = 1 ms any rise is below 1e-10 of V*(0); a wrong sign in eq. (21-22) makes
  // V* rise by order one.
  for (const std::string& name : kPaperCaseNames) {
    RunLog log;
    const double rise = worstLyapunovRise(name, 0.001, &log);
    ASSERT_FALSE(log.samples.empty());
    EXPECT_LE(rise, 1e-10 * log.samples.front().lyapunov) << name;
    EXPECT_LT(log.samples.back().lyapunov, 0.01 * log.samples.front().lyapunov) << name;
  }
}

TEST(SimulatorTest, LyapunovRiseIsTheHoldDefectAndVanishesWithT0) {
  // Measured: 3.9e-9 at T0 = 10 ms, 3.8e-12 at 1 ms on infinity-1 (the only case with a rise):
  // O(T0³), the zero-order hold's defect, not a flaw of the law.
  const double coarse = worstLyapunovRise("infinity-1", 0.01);
  const double fine = worstLyapunovRise("infinity-1", 0.001);
  EXPECT_GT(coarse, 0.0);
  EXPECT_GT(coarse, 100.0 * fine);
}

TEST(SimulatorTest, DivergingGainsAreReportedDivergedWithTheirTimeAndNoNaN) {
  Scenario s = loadPaperCase("line-1");
  s.gains.k1 = 5.0;  // 5 · 2.2 m = 11 m/s commanded: the yaw coupling of docs/model.md §8 blows up
  RunLog log;
  const RunSummary r = simulate(s, &log);
  ASSERT_EQ(r.status, RunStatus::Diverged);
  ASSERT_TRUE(r.diverged_at_s.has_value());
  EXPECT_GT(*r.diverged_at_s, 0.0);
  EXPECT_LT(*r.diverged_at_s, s.simulation.duration_s);
  EXPECT_TRUE(allFinite(log));
  EXPECT_LE(log.samples.back().t, *r.diverged_at_s);
  EXPECT_EQ(r.samples, log.samples.size());
}

TEST(SimulatorTest, NonFiniteInitialStateIsDivergedAtTimeZero) {
  Scenario s = loadPaperCase("circle-1");
  const RobotDynamics model(s.robot);
  const auto traj = s.trajectory.make();
  const auto ctrl = makeController("paper-pid", s.gains, model);
  const Simulator sim(*traj, *ctrl, s.simulation);
  PlantState q = s.initial.toPlantState();
  q[0] = std::numeric_limits<double>::quiet_NaN();
  RunLog log;
  const RunSummary r = sim.run(q, &log);
  EXPECT_EQ(r.status, RunStatus::Diverged);
  EXPECT_EQ(r.diverged_at_s, 0.0);
  EXPECT_TRUE(log.samples.empty());
}

TEST(SimulatorTest, OnlineMetricsEqualMetricsOfTheLog) {
  const Scenario s = loadPaperCase("infinity-2");
  RunLog log;
  const RunSummary r = simulate(s, &log);
  const TrackingMetrics m = computeMetrics(log, s.simulation.sample_period_s);
  EXPECT_EQ(r.metrics.mse_x, m.mse_x);
  EXPECT_EQ(r.metrics.itae, m.itae);
  EXPECT_EQ(r.metrics.control_effort, m.control_effort);
  RunSummary without_log = simulate(s, nullptr);
  EXPECT_EQ(without_log.metrics.mse_theta, m.mse_theta);
}

TEST(SimulatorTest, Rk45AndRk4AgreeOnACase) {
  for (const char* name : {"circle-1", "line-2"}) {
    Scenario s = loadPaperCase(name);
    const RunSummary rk4 = simulate(s);
    s.simulation.integrator = Integrator::Rk45;
    s.simulation.tolerance = {1e-10, 1e-12};
    const RunSummary rk45 = simulate(s);
    ASSERT_EQ(rk45.status, RunStatus::Ok);
    EXPECT_NEAR(rk45.metrics.mse_x, rk4.metrics.mse_x, 1e-6 * rk4.metrics.mse_x) << name;
    EXPECT_NEAR(rk45.metrics.mse_y, rk4.metrics.mse_y, 1e-6 * rk4.metrics.mse_y) << name;
    EXPECT_NEAR(rk45.metrics.mse_theta, rk4.metrics.mse_theta, 1e-6 * rk4.metrics.mse_theta) << name;
  }
}

TEST(SimulatorTest, KinematicControllerHoldsTheCommandedVelocity) {
  Scenario s = loadPaperCase("circle-2");
  s.controller = builtinRegistry().controller("kinematic");
  RunLog log;
  ASSERT_EQ(simulate(s, &log).status, RunStatus::Ok);
  for (std::size_t k = 1; k < log.samples.size(); ++k) {
    EXPECT_DOUBLE_EQ(log.samples[k].v, log.samples[k - 1].v_c);
    EXPECT_DOUBLE_EQ(log.samples[k].omega, log.samples[k - 1].omega_c);
    EXPECT_EQ(log.samples[k].tau_r, 0.0);
  }
}

TEST(SimulatorTest, InvalidSettingsNameTheField) {
  SimulationSettings bad;
  bad.step_s = 0.5;
  EXPECT_EQ(testing::invalidArgumentMessage([&] { bad.validate(); }),
            "simulation.step_s: expected a number <= sample_period_s (0.1), got 0.5");
  bad = SimulationSettings{};
  bad.duration_s = -1;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = SimulationSettings{};
  bad.sample_period_s = std::nan("");
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  // Too many samples: the message names the longest duration at this T0.
  bad = SimulationSettings{};
  bad.duration_s = 1e9;
  EXPECT_EQ(testing::invalidArgumentMessage([&] { bad.validate(); }),
            "simulation.duration_s: expected at most 1e7 samples: a number <= 1e+06 s at sample_period_s 0.1 s, got 1e+09");
}

TEST(SimulatorTest, Rk4StepIsTheLargestDivisorOfT0NotAboveTheSetting) {
  SimulationSettings s;
  s.sample_period_s = 0.1;
  s.step_s = 0.01;
  EXPECT_EQ(s.substeps(), 10u);
  s.step_s = 0.03;  // 0.1/4 = 0.025 ≤ 0.03 < 0.1/3
  EXPECT_EQ(s.substeps(), 4u);
  EXPECT_DOUBLE_EQ(s.effectiveStep(), 0.025);
  s.step_s = 0.1;
  EXPECT_EQ(s.substeps(), 1u);
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

TEST(SimulatorTest, AStopRequestEndsTheRunEarlyAndMarksItCancelled) {
  const Scenario s = testing::loadPaperCase("circle-1");
  const RobotDynamics model(s.robot);
  const auto trajectory = s.trajectory.make();
  const auto controller = makeController(s.controllerName(), s.gains, model);
  const Simulator simulator(*trajectory, *controller, s.simulation);
  std::stop_source stop;
  stop.request_stop();
  RunLog log;
  const RunSummary cut = simulator.run(s.initial.toPlantState(), &log, stop.get_token());
  EXPECT_TRUE(cut.cancelled);
  EXPECT_EQ(cut.samples, 255u);  // checked every 256 samples
  EXPECT_EQ(log.samples.size(), 255u);
  const RunSummary whole = simulator.run(s.initial.toPlantState(), nullptr, std::stop_source().get_token());
  EXPECT_FALSE(whole.cancelled);
  EXPECT_EQ(whole.samples, s.simulation.sampleCount() + 1);
}

}  // namespace
}  // namespace wmr
