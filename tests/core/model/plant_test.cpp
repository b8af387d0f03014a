// The plant's effects of docs/model.md §10 against hand-derived values.
#include "model/plant.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "sim/integrators.hpp"

namespace wmr {
namespace {

using namespace state_index;

PlantState movingAt(double v, double omega) {
  PlantState s = PlantState::Zero();
  s[kV] = v;
  s[kOmega] = omega;
  return s;
}

TEST(PlantTest, TheIdealPlantIsThePapersDynamicsBitForBit) {
  const RobotParams robot;
  const Plant plant(robot);
  const RobotDynamics model(robot);
  PlantState s;
  s << 0.3, -0.2, 0.5, 0.15, 0.4, 1.0;
  const WheelTorque tau(0.004, 0.001);
  EXPECT_EQ(plant.derivative(1.0, s, tau), model.derivative(s, tau));
  EXPECT_FALSE(plant.hasForces());
  EXPECT_FALSE(plant.limited());
  bool clamped = true;
  EXPECT_EQ(plant.saturate(WheelTorque(1e9, -1e9), s, clamped), WheelTorque(1e9, -1e9));
  EXPECT_FALSE(clamped);
}

TEST(PlantTest, WheelSpeedsAndFrictionAreTheDocumentedFormulas) {
  PlantSettings settings;
  settings.friction = FrictionParams{1e-4, 2e-3, 0.01};
  const RobotParams robot;
  const Plant plant(robot, settings, 10.0);
  const WheelSpeeds w = plant.wheelSpeeds(movingAt(0.1, 0.5));
  EXPECT_DOUBLE_EQ(w[0], (0.1 + 0.105 * 0.5) / 0.033);
  EXPECT_DOUBLE_EQ(w[1], (0.1 - 0.105 * 0.5) / 0.033);
  const WheelTorque f = plant.friction(w);
  EXPECT_DOUBLE_EQ(f[0], 1e-4 * w[0] + 2e-3 * std::tanh(w[0] / 0.01));
  // Through the geometry: m v̇ = −(τ_fr + τ_fl)/r, I ω̇ = −L (τ_fr − τ_fl)/r (plus the paper's terms).
  const PlantState d = plant.derivative(0.0, movingAt(0.1, 0.5), WheelTorque::Zero());
  const double m = robot.mass_kg, I = robot.inertia(), r = robot.wheel_radius_m, L = robot.half_track_m, dd = robot.com_offset_m;
  EXPECT_NEAR(d[kV], -(f[0] + f[1]) / (m * r) - dd * 0.25, 1e-15);
  EXPECT_NEAR(d[kOmega], -L * (f[0] - f[1]) / (I * r) + m * dd / I * 0.1 * 0.5, 1e-12);
}

// Coulomb friction alone stops a robot rolling straight at v0 with deceleration 2c/(m r), so
// after v0² m r / (4c): integrated as the simulator does, through the stiff zero-speed region.
TEST(PlantTest, CoulombFrictionStopsTheRobotInTheHandDerivedDistance) {
  for (const double eps : {1e-5, 1e-3}) {
    PlantSettings settings;
    settings.friction = FrictionParams{0.0, 2e-3, eps};
    const RobotParams robot;
    const Plant plant(robot, settings, 10.0);
    const double v0 = 0.2;
    PlantState s = movingAt(v0, 0.0);
    const double h = 1e-3;
    const auto rhs = [&](double t, const PlantState& y) { return plant.derivative(t, y, WheelTorque::Zero()); };
    const auto smooth = [&](double t, const PlantState& y) {
      return plant.derivativeWithoutFriction(t, y, WheelTorque::Zero());
    };
    std::size_t stiff_steps = 0;
    for (int k = 0; k < 3000; ++k) {  // 3 s; it stops after 0.168 s
      const PlantState rate = rhs(k * h, s);
      if (plant.frictionStiff(s, rate, h)) {
        ++stiff_steps;
        s = rk4StepAt(smooth, k * h, s, h / 2);
        plant.frictionImplicitStep(s, h);
        s = rk4StepAt(smooth, k * h + h / 2, s, h / 2);
      } else {
        s = rk4StepFrom(rhs, k * h, s, rate, h);
      }
    }
    const double expected = v0 * v0 * robot.mass_kg * robot.wheel_radius_m / (4 * 2e-3);
    EXPECT_NEAR(s[kDistance], expected, 1e-3 * expected) << "eps " << eps;
    EXPECT_NEAR(s[kX], expected, 1e-3 * expected) << "eps " << eps;
    EXPECT_LT(std::abs(s[kV]), 10 * eps * robot.wheel_radius_m) << "it stays stopped, eps " << eps;
    EXPECT_GT(stiff_steps, 1500u) << "the stopped wheels are stepped implicitly";
  }
}

TEST(PlantTest, TheImplicitFrictionStepHoldsAStuckWheelAndMatchesTheFlowAwayFromZero) {
  PlantSettings settings;
  settings.friction = FrictionParams{1e-4, 2e-3, 1e-5};
  const Plant plant(RobotParams{}, settings, 10.0);
  // Backward Euler from zero speed with no torque stays at zero.
  PlantState s = movingAt(0.0, 0.0);
  plant.frictionImplicitStep(s, 0.01);
  EXPECT_EQ(s[kV], 0.0);
  EXPECT_EQ(s[kOmega], 0.0);
  // A robot turning slowly on the spot: one step of 10 ms takes both wheels to zero (their
  // friction could stop them within it) and not beyond.
  s = movingAt(0.0, 0.01);
  plant.frictionImplicitStep(s, 0.01);
  EXPECT_LT(std::abs(s[kOmega]), 1e-4);
  // Fast wheels: one tiny step is the explicit flow to first order.
  s = movingAt(0.1, 0.2);
  const PlantState d = plant.derivative(0.0, s, WheelTorque::Zero()) -
                       plant.derivativeWithoutFriction(0.0, s, WheelTorque::Zero());
  PlantState next = s;
  plant.frictionImplicitStep(next, 1e-6);
  EXPECT_NEAR((next[kV] - s[kV]) / 1e-6, d[kV], 1e-5 * std::abs(d[kV]));
  EXPECT_NEAR((next[kOmega] - s[kOmega]) / 1e-6, d[kOmega], 1e-5 * std::abs(d[kOmega]));
}

TEST(PlantTest, DisturbanceProfilesAddUpAsDocumented) {
  PlantSettings settings;
  DisturbanceParams d;
  d.force_N.constant = 0.05;
  d.force_N.step = DisturbanceProfile::Step{2.0, 0.1};
  d.torque_Nm.sine = DisturbanceProfile::Sine{0.002, 0.5, 0.25};
  settings.disturbance = d;
  const RobotParams robot;
  const Plant plant(robot, settings, 10.0);
  EXPECT_DOUBLE_EQ(plant.disturbance(1.999)[0], 0.05);
  EXPECT_DOUBLE_EQ(plant.disturbance(2.0)[0], 0.15);
  EXPECT_DOUBLE_EQ(plant.disturbance(3.0)[1], 0.002 * std::sin(2 * std::numbers::pi * 0.5 * 3.0 + 0.25));
  // eq. (14): M̄ V̇ = B̄τ − V̄V − Sᵀτ_d, so at rest v̇ = −F/m and ω̇ = −T/I.
  const PlantState rate = plant.derivative(3.0, movingAt(0, 0), WheelTorque::Zero());
  EXPECT_DOUBLE_EQ(rate[kV], -0.15 / robot.mass_kg);
  EXPECT_DOUBLE_EQ(rate[kOmega], -plant.disturbance(3.0)[1] / robot.inertia());
}

TEST(PlantTest, NoiseIsGaussianWithItsDeviationAtEveryInstantAndFixedBySeed) {
  PlantSettings settings;
  DisturbanceParams d;
  d.force_N.noise = DisturbanceProfile::Noise{0.02, 5.0};
  settings.disturbance = d;
  const double duration = 4000.0;  // 40 000 knots
  const Plant plant(RobotParams{}, settings, duration);
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (double t = 0.0137; t < duration; t += 0.0371, ++n) {  // off the knot grid
    const double v = plant.disturbance(t)[0];
    sum += v;
    sum2 += v * v;
  }
  const double count = static_cast<double>(n);
  const double mean = sum / count, sd = std::sqrt(sum2 / count - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * 0.02 / std::sqrt(40000.0));
  EXPECT_NEAR(sd, 0.02, 0.02 * 0.03);
  // Band-limited: values a small fraction of a knot apart are close (a continuous signal).
  EXPECT_NEAR(plant.disturbance(10.0)[0], plant.disturbance(10.0 + 1e-6)[0], 1e-5);
  // Reproducible, and a pure function of time: another plant with the seed gives the same values,
  // another seed others.
  const Plant same(RobotParams{}, settings, duration);
  settings.seed = 2;
  const Plant other(RobotParams{}, settings, duration);
  EXPECT_EQ(same.disturbance(123.456)[0], plant.disturbance(123.456)[0]);
  EXPECT_NE(other.disturbance(123.456)[0], plant.disturbance(123.456)[0]);
}

TEST(PlantTest, TheDriveEnvelopeIsTheDcMotorsLine) {
  PlantSettings settings;
  settings.actuator = ActuatorLimits{0.2, 33.0};
  const Plant plant(RobotParams{}, settings, 10.0);
  EXPECT_EQ(plant.torqueRange(0.0), std::make_pair(-0.2, 0.2));
  EXPECT_DOUBLE_EQ(plant.torqueRange(16.5).second, 0.1);   // half the no-load speed: half the torque
  EXPECT_DOUBLE_EQ(plant.torqueRange(16.5).first, -0.2);   // braking: the current limit
  EXPECT_DOUBLE_EQ(plant.torqueRange(33.0).second, 0.0);   // no torque forward at the no-load speed
  EXPECT_DOUBLE_EQ(plant.torqueRange(-33.0).first, 0.0);
  EXPECT_DOUBLE_EQ(plant.torqueRange(49.5).second, -0.1);  // beyond it the motor brakes
  bool clamped = false;
  // Wheel speeds (0.1 ± 0)/0.033 = 3.03 rad/s: τ ≤ 0.2 (1 − 3.03/33).
  const WheelTorque tau = plant.saturate(WheelTorque(1.0, -0.05), movingAt(0.1, 0.0), clamped);
  EXPECT_TRUE(clamped);
  EXPECT_DOUBLE_EQ(tau[0], 0.2 * (1 - 0.1 / 0.033 / 33.0));
  EXPECT_EQ(tau[1], -0.05);
  plant.saturate(WheelTorque(0.01, -0.01), movingAt(0.1, 0.0), clamped);
  EXPECT_FALSE(clamped);
}

TEST(PlantTest, ModelErrorChangesOnlyThePlant) {
  PlantSettings settings;
  RobotParams heavy;
  heavy.mass_kg = 1.3;
  settings.robot = heavy;
  const RobotParams nominal;
  const Plant plant(nominal, settings, 10.0);
  EXPECT_EQ(plant.dynamics().params().mass_kg, 1.3);
  // Twice the mass: half the forward acceleration from the same torques (ω = 0).
  const PlantState d = plant.derivative(0.0, movingAt(0.1, 0.0), WheelTorque(0.01, 0.01));
  EXPECT_DOUBLE_EQ(d[kV], 0.02 / (1.3 * 0.033));
}

TEST(PlantTest, SettingsOutOfRangeNameTheirKey) {
  const auto message = [](PlantSettings s) {
    try {
      s.validateFor(10.0, 0.1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no exception)");
  };
  PlantSettings s;
  s.friction = FrictionParams{0, 1e-3, 0};
  EXPECT_EQ(message(s), "plant.friction.smoothing_radps: expected a number > 0, got 0");
  s = {};
  s.actuator = ActuatorLimits{-1, std::nullopt};
  EXPECT_EQ(message(s), "plant.actuator.max_torque_Nm: expected a number > 0, got -1");
  s = {};
  s.sensing = SensingParams{};
  s.sensing->encoder_counts_per_rev = 12.5;
  EXPECT_EQ(message(s), "plant.sensing.encoder_counts_per_rev: expected a whole number 1 … 1e9, got 12.5");
  s = {};
  DisturbanceParams d;
  d.torque_Nm.noise = DisturbanceProfile::Noise{0.1, 2000};
  s.disturbance = d;
  EXPECT_EQ(message(s), "plant.disturbance.torque_Nm.noise.bandwidth_hz: expected a number ≤ 1000, got 2000");
  d.torque_Nm.noise = DisturbanceProfile::Noise{0.1, 1000};
  s.disturbance = d;
  try {
    s.validateFor(1e5, 0.1);  // 2e8 knots
    ADD_FAILURE() << "too many knots accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plant.disturbance.torque_Nm.noise.bandwidth_hz: expected at most"),
              std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wmr
