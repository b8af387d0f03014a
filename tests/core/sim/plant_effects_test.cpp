// Simulations on a plant with effects (docs/model.md §10) against hand-derived values.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "control/backstepping_law.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "model/plant.hpp"
#include "scenario/case_run.hpp"
#include "support/paper_cases.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr {
namespace {

using testing::kPaperCaseNames;
using testing::loadPaperCase;
using testing::simulate;
using namespace state_index;

/// line-1's reference, the robot on it at its start, at rest, heading along it.
Scenario onTheLine() {
  Scenario s = loadPaperCase("line-1");
  s.initial = {1.0, 2.0, 0.463, 0.0, 0.0};
  return s;
}

TEST(PlantEffectsTest, EveryEffectSetToNothingLeavesTheSixCasesBitIdentical) {
  for (const std::string& name : kPaperCaseNames) {
    const Scenario ideal = loadPaperCase(name);
    Scenario neutral = ideal;
    neutral.plant.robot = ideal.robot;
    neutral.plant.friction = FrictionParams{};
    neutral.plant.disturbance = DisturbanceParams{};
    neutral.plant.actuator = ActuatorLimits{1e300, std::nullopt};
    neutral.plant.sensing = SensingParams{};
    RunLog a, b;
    const RunSummary ra = simulate(ideal, &a), rb = simulate(neutral, &b);
    ASSERT_EQ(a.samples.size(), b.samples.size()) << name;
    for (std::size_t k = 0; k < a.samples.size(); ++k)
      ASSERT_EQ(sampleValues(a.samples[k]), sampleValues(b.samples[k])) << name << " sample " << k;
    EXPECT_EQ(ra.metrics.mse_theta, rb.metrics.mse_theta) << name;
    EXPECT_EQ(rb.saturated_samples, 0u) << name;
    // A sensor alone keeps the paper's plant and its right-hand side: the errors and V* are then
    // computed again from the true state, to the same numbers as the law's.
    Scenario sensed = ideal;
    sensed.plant.sensing = SensingParams{};
    RunLog c;
    simulate(sensed, &c);
    ASSERT_EQ(a.samples.size(), c.samples.size()) << name;
    for (std::size_t k = 0; k < a.samples.size(); ++k)
      ASSERT_EQ(sampleValues(a.samples[k]), sampleValues(c.samples[k])) << name << " sample " << k;
  }
}

// With Kp only, a constant force F against the motion leaves a steady lag: m v̇ = m Kp k4 k1 e1 − F
// = 0 gives e1 = F / (m Kp k1 k4). An integral (Ki > 0) removes it.
TEST(PlantEffectsTest, AConstantDisturbanceLeavesTheHandDerivedOffsetUnderPAndNoneUnderPi) {
  Scenario s = onTheLine();
  s.simulation.duration_s = 120.0;
  const double force = 0.05;
  DisturbanceParams d;
  d.force_N.constant = force;
  s.plant.disturbance = d;
  RunLog log;
  ASSERT_EQ(simulate(s, &log).status, RunStatus::Ok);
  const Gains& g = s.gains;
  const double expected = force / (s.robot.mass_kg * g.Kp * g.k1 * g.k4);  // 0.0513 m
  EXPECT_NEAR(log.samples.back().e1, expected, 1e-6 * expected);
  EXPECT_NEAR(log.samples.back().e2, 0.0, 1e-9);

  s.gains.Ki = 0.5;
  ASSERT_EQ(simulate(s, &log).status, RunStatus::Ok);
  EXPECT_LT(std::abs(log.samples.back().e1), 1e-4 * expected);
}

TEST(PlantEffectsTest, TheDrivesLimitHoldsInEverySampleAndItsTimeIsScored) {
  for (const std::string name : {"line-1", "line-2", "circle-1"}) {
    Scenario s = loadPaperCase(name);
    s.plant.actuator = ActuatorLimits{0.004, 20.0};
    const Plant plant(s.robot, s.plant, s.simulation.duration_s);
    RunLog log;
    const RunSummary r = simulate(s, &log);
    std::size_t clamped = 0;
    for (const Sample& k : log.samples) {
      PlantState at = PlantState::Zero();
      at[kV] = k.v;
      at[kOmega] = k.omega;
      const WheelSpeeds w = plant.wheelSpeeds(at);
      for (int i = 0; i < 2; ++i) {
        const auto [lo, hi] = plant.torqueRange(w[i]);
        const double tau = i == 0 ? k.tau_r : k.tau_l;
        ASSERT_GE(tau, lo) << name << " t " << k.t;
        ASSERT_LE(tau, hi) << name << " t " << k.t;
        ASSERT_LE(std::abs(tau), 0.004) << name << " t " << k.t;
      }
      if (k.tau_r != k.tau_r_cmd || k.tau_l != k.tau_l_cmd) ++clamped;
    }
    EXPECT_EQ(r.saturated_samples, clamped) << name;
    EXPECT_GT(clamped, 0u) << name;
    EXPECT_DOUBLE_EQ(r.saturationFraction(), static_cast<double>(clamped) / static_cast<double>(r.samples)) << name;
  }
}

TEST(PlantEffectsTest, AntiWindupKeepsTheIntegralOfASaturatedSample) {
  const RobotDynamics model{RobotParams{}};
  Gains g;
  g.Ki = 2.0;
  const auto controller = makeController("paper-pid", g, model);
  const Scenario s = loadPaperCase("line-2");
  const auto trajectory = s.trajectory.make();
  const PlantState start = s.initial.toPlantState();
  // Two samples with the second saturated, against one: the integral ends the same.
  auto a = controller->makeState();
  controller->compute(trajectory->at(0.0), start, 0.1, *a);
  const Eigen::Vector2d after_one = static_cast<PidState&>(*a).integral;
  controller->compute(trajectory->at(0.1), start, 0.1, *a);
  EXPECT_NE(static_cast<PidState&>(*a).integral, after_one);
  controller->onSaturated(*a);
  EXPECT_EQ(static_cast<PidState&>(*a).integral, after_one);
}

TEST(PlantEffectsTest, SensorNoiseHasItsStatisticsAndTheScoresUseTheTrueState) {
  Scenario s = loadPaperCase("circle-1");
  s.simulation.duration_s = 2000.0;  // 20 001 samples
  SensingParams sensing;
  sensing.noise_x_m = 0.01;
  sensing.noise_theta_rad = 0.02;
  sensing.noise_v_mps = 0.005;
  s.plant.sensing = sensing;
  RunLog log;
  const RunSummary r = simulate(s, &log);
  ASSERT_EQ(r.status, RunStatus::Ok);
  const double n = static_cast<double>(log.samples.size());
  double mx = 0, sx = 0, mt = 0, st = 0, mv = 0, sv = 0, cross = 0;
  for (const Sample& k : log.samples) {
    const double ex = k.x_meas - k.x, et = k.theta_meas - k.theta, ev = k.v_meas - k.v;
    mx += ex, sx += ex * ex, mt += et, st += et * et, mv += ev, sv += ev * ev, cross += ex * et;
    EXPECT_EQ(k.y_meas, k.y);  // no noise asked on y
  }
  EXPECT_NEAR(mx / n, 0.0, 4 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sx / n), 0.01, 0.01 * 0.03);
  EXPECT_NEAR(std::sqrt(st / n), 0.02, 0.02 * 0.03);
  EXPECT_NEAR(std::sqrt(sv / n), 0.005, 0.005 * 0.03);
  EXPECT_NEAR(cross / n / (0.01 * 0.02), 0.0, 4 / std::sqrt(n));  // independent channels
  // The scores are the true state's: the log's errors e1 … e3 (and so MSE θ) from x, y, θ, not
  // from what the controller read, and MSE x from x, not x_meas.
  for (const Sample& k : log.samples) {
    ReferenceSample ref;
    ref.x = k.x_r, ref.y = k.y_r, ref.theta = k.theta_r;
    const TrackingError truth = trackingError(ref, k.x, k.y, k.theta);
    ASSERT_EQ(k.e3, truth.e3) << k.t;
    ASSERT_EQ(k.e1, truth.e1) << k.t;
  }
  const TrackingMetrics from_log = computeMetrics(log, s.simulation.sample_period_s);
  EXPECT_EQ(from_log.mse_x, r.metrics.mse_x);
  double true_sq = 0;
  for (const Sample& k : log.samples) true_sq += (k.x_r - k.x) * (k.x_r - k.x);
  EXPECT_NEAR(r.metrics.mse_x, true_sq / n, 1e-12);
  // Deterministic: the same seed, the same run.
  RunLog again;
  simulate(s, &again);
  EXPECT_EQ(again.samples.back().x, log.samples.back().x);
}

TEST(PlantEffectsTest, EncodersMeasureWholeCountsPerPeriod) {
  Scenario s = loadPaperCase("circle-1");
  SensingParams sensing;
  sensing.encoder_counts_per_rev = 48;
  s.plant.sensing = sensing;
  RunLog log;
  ASSERT_EQ(simulate(s, &log).status, RunStatus::Ok);
  const double r = s.robot.wheel_radius_m, L = s.robot.half_track_m, T0 = s.simulation.sample_period_s;
  double worst = 0;
  for (std::size_t k = 1; k < log.samples.size(); ++k) {
    const Sample& x = log.samples[k];
    for (const double wheel : {(x.v_meas + L * x.omega_meas) / r, (x.v_meas - L * x.omega_meas) / r}) {
      const double counts = wheel * T0 * 48 / (2 * std::numbers::pi);
      worst = std::max(worst, std::abs(counts - std::round(counts)));
    }
  }
  EXPECT_LT(worst, 1e-9);
  // A fine encoder measures the mean speed of the last period: close to the mean of its ends.
  sensing.encoder_counts_per_rev = 1e9;
  s.plant.sensing = sensing;
  ASSERT_EQ(simulate(s, &log).status, RunStatus::Ok);
  for (std::size_t k = 300; k < log.samples.size(); ++k) {  // after the transient
    const double mean = 0.5 * (log.samples[k].v + log.samples[k - 1].v);
    ASSERT_NEAR(log.samples[k].v_meas, mean, 2e-4) << k;
  }
}

// On the line at rest the first command pushes both wheels equally (ω stays 0): with a delay δ it
// acts for T0 − δ of the first period, so v(T0) = (τ_r + τ_l)/(m r) · (T0 − δ), exactly under RK4.
TEST(PlantEffectsTest, ADelayShortensTheFirstPushByItsLength) {
  for (const double delay : {0.0, 0.03, 0.1}) {
    Scenario s = onTheLine();
    SensingParams sensing;
    sensing.delay_s = delay;
    s.plant.sensing = sensing;
    RunLog log;
    ASSERT_EQ(simulate(s, &log).status, RunStatus::Ok);
    const Sample& first = log.samples[0];
    ASSERT_EQ(first.tau_r, first.tau_l);
    const double push = (first.tau_r + first.tau_l) / (s.robot.mass_kg * s.robot.wheel_radius_m);
    EXPECT_NEAR(log.samples[1].v, push * (0.1 - delay), 1e-15) << delay;
    EXPECT_EQ(log.samples[1].omega, 0.0) << delay;
  }
}

TEST(PlantEffectsTest, ModelErrorScalesTheFirstPushByTheMassRatio) {
  Scenario s = onTheLine();
  RunLog nominal, heavy;
  simulate(s, &nominal);
  RobotParams plant = s.robot;
  plant.mass_kg = 1.3;  // twice the nominal
  s.plant.robot = plant;
  simulate(s, &heavy);
  EXPECT_EQ(heavy.samples[0].tau_r, nominal.samples[0].tau_r);  // the controller is unchanged
  EXPECT_NEAR(heavy.samples[1].v, 0.5 * nominal.samples[1].v, 1e-16);
}

// docs/model.md §10: at the default width, ten times narrower changes no MSE by more than 1e-6.
TEST(PlantEffectsTest, TheFrictionsSmoothingWidthDoesNotChangeTheMseAtTheDefault) {
  const FrictionParams defaults;
  for (const std::string& name : kPaperCaseNames) {
    Scenario s = loadPaperCase(name);
    s.plant.friction = FrictionParams{1e-4, 2e-3, defaults.smoothing_radps};
    const RunSummary wide = simulate(s);
    s.plant.friction->smoothing_radps /= 10;
    const RunSummary narrow = simulate(s);
    ASSERT_EQ(wide.status, RunStatus::Ok) << name;
    ASSERT_EQ(narrow.status, RunStatus::Ok) << name;
    EXPECT_NEAR(wide.metrics.mse_x, narrow.metrics.mse_x, 1e-6) << name;
    EXPECT_NEAR(wide.metrics.mse_y, narrow.metrics.mse_y, 1e-6) << name;
    EXPECT_NEAR(wide.metrics.mse_theta, narrow.metrics.mse_theta, 1e-6) << name;
  }
}

TEST(PlantEffectsTest, TuningANoisyPlantWithASeedIsDeterministicAtAnyThreadCount) {
  Scenario s = loadPaperCase("circle-1");
  s.simulation.duration_s = 20.0;
  const nlohmann::json plant = readJsonFile(std::string(WMR_SOURCE_SCENARIO_DIR) + "/../plants/realistic.json", "plant");
  s = applyScenarioSettings(s, {ScenarioSetting{{"plant"}, plant, "plant=realistic.json"}});
  ASSERT_TRUE(s.plant.sensing && s.plant.disturbance);
  PsoOptions pso = PsoOptions::preset(PsoPreset::Paper);
  pso.particles = 8;
  pso.iterations = 4;
  pso.threads = 1;
  const TuningRecord one = tuneGains({s}, testing::requestWith(pso, 3));
  pso.threads = 2;
  const TuningRecord two = tuneGains({s}, testing::requestWith(pso, 3));
  EXPECT_EQ(one.result.best_fitness, two.result.best_fitness);
  EXPECT_EQ(one.best.gains, two.best.gains);
  // And the plant is what it tunes on: the ideal plant scores the same gains differently.
  Scenario ideal = s;
  ideal.plant = {};
  const TuningRecord on_ideal = tuneGains({ideal}, testing::requestWith(pso, 3));
  EXPECT_NE(on_ideal.result.best_fitness, one.result.best_fitness);
}

}  // namespace
}  // namespace wmr
