#include "control/fopid.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/paper_cases.hpp"
#include "io/scenario_io.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr {
namespace {

using testing::kPaperCaseNames;
using testing::loadPaperCase;
using testing::simulate;

/// T0^(−α) Σ_j w_j f(t_(k−j)) for f sampled at t_i = i T0, i = 0 … k (history before 0 is zero).
double grunwaldLetnikov(double alpha, double T0, const std::vector<double>& f) {
  const std::vector<double> w = grunwaldLetnikovWeights(alpha, f.size());
  double sum = 0.0;
  for (std::size_t j = 0; j < f.size(); ++j) sum += w[j] * f[f.size() - 1 - j];
  return sum * std::pow(T0, -alpha);
}

TEST(FopidTest, WeightsMatchTheClosedFormForHalfOrder) {
  // w_j = (−1)^j C(α, j) = Γ(j − α) / (Γ(−α) Γ(j + 1)); for α = 0.5: 1, −1/2, −1/8, −1/16, −5/128.
  const std::vector<double> w = grunwaldLetnikovWeights(0.5, 12);
  EXPECT_DOUBLE_EQ(w[0], 1.0);
  EXPECT_DOUBLE_EQ(w[1], -0.5);
  EXPECT_DOUBLE_EQ(w[2], -0.125);
  EXPECT_DOUBLE_EQ(w[3], -0.0625);
  EXPECT_DOUBLE_EQ(w[4], -5.0 / 128.0);
  for (const std::size_t j : {5u, 8u, 11u})
    EXPECT_NEAR(w[j], std::tgamma(static_cast<double>(j) - 0.5) / (std::tgamma(-0.5) * std::tgamma(static_cast<double>(j) + 1.0)), 1e-15) << j;
  // Order −1 sums (integral), order 1 differences: the PID's rules.
  for (double v : grunwaldLetnikovWeights(-1.0, 5)) EXPECT_EQ(v, 1.0);
  EXPECT_EQ(grunwaldLetnikovWeights(1.0, 4), (std::vector<double>{1.0, -1.0, 0.0, 0.0}));
}

TEST(FopidTest, FractionalIntegralOfAConstantAndDerivativeOfTMatchTheGammaFormulas) {
  const double T0 = 1e-3;
  const std::size_t k = 1000;  // t = 1 s
  std::vector<double> one(k + 1, 1.0), ramp(k + 1);
  for (std::size_t i = 0; i <= k; ++i) ramp[i] = static_cast<double>(i) * T0;
  for (const double order : {0.3, 0.5, 0.9, 1.4}) {
    // D^(−λ) 1 = t^λ / Γ(λ + 1); the rectangle-like GL sum is first order in T0.
    EXPECT_NEAR(grunwaldLetnikov(-order, T0, one), 1.0 / std::tgamma(order + 1.0), 2e-3) << order;
    // D^μ t = t^(1−μ) / Γ(2 − μ).
    EXPECT_NEAR(grunwaldLetnikov(order, T0, ramp), 1.0 / std::tgamma(2.0 - order), 2e-3) << order;
  }
}

TEST(FopidTest, OrdersOfOneGiveThePapersPidToRounding) {
  for (const std::string name : {"circle-1", "infinity-2", "line-1"}) {
    Scenario s = loadPaperCase(name);
    s.gains.Ki = 0.2;  // all three stay ok with these (line-1 diverges with Ki = 0.4, Kd = 0.02)
    s.gains.Kd = 0.01;
    RunLog pid, fopid;
    ASSERT_EQ(simulate(s, &pid, "paper-pid").status, RunStatus::Ok);
    s.controller = builtinRegistry().controller("fopid");
    s.fractional = FractionalParams{1.0, 1.0, 1000};  // covers the 601 samples of the longest case
    ASSERT_EQ(simulate(s, &fopid, "fopid").status, RunStatus::Ok);
    ASSERT_EQ(pid.samples.size(), fopid.samples.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < pid.samples.size(); ++k) {
      worst = std::max({worst, std::abs(pid.samples[k].x - fopid.samples[k].x), std::abs(pid.samples[k].tau_r - fopid.samples[k].tau_r)});
    }
    EXPECT_LT(worst, 1e-9) << name;
  }
}

TEST(FopidTest, OtherOrdersChangeTheRun) {
  Scenario s = loadPaperCase("circle-2");
  s.gains.Ki = 0.4;
  s.gains.Kd = 0.02;
  s.controller = builtinRegistry().controller("fopid");
  RunLog one, other;
  simulate(s, &one);
  s.fractional.lambda = 0.7;
  simulate(s, &other);
  EXPECT_NE(one.samples.back().x, other.samples.back().x);
}

TEST(FopidTest, InvalidOrdersAndMemoryAreRejectedByName) {
  const RobotDynamics model{RobotParams{}};
  EXPECT_EQ(testing::invalidArgumentMessage([&] { makeController("fopid", Gains{}, model, {2.0, 1.0, 100}); }),
            "controller.fractional.lambda: expected a number in (0, 2), got 2");
  EXPECT_EQ(testing::invalidArgumentMessage([&] { makeController("fopid", Gains{}, model, {1.0, 0.0, 100}); }),
            "controller.fractional.mu: expected a number in (0, 2), got 0");
  EXPECT_EQ(testing::invalidArgumentMessage([&] { makeController("fopid", Gains{}, model, {1.0, 1.0, 0}); }),
            "controller.fractional.memory: expected a whole number of samples from 1 to 1000000, got 0");
  nlohmann::json j = scenarioToJson(loadPaperCase("circle-1"));
  j["controller"]["name"] = "fopid";
  j["controller"]["fractional"] = {{"lambda", 0.5}, {"mu", std::nan("")}};
  EXPECT_THROW(scenarioFromJson(j), std::invalid_argument);
  j["controller"]["fractional"] = {{"memory", 12.5}};
  EXPECT_EQ(testing::invalidArgumentMessage([&] { scenarioFromJson(j); }),
            "controller.fractional.memory: expected a whole number of samples from 1 to 1000000, got 12.5");
  j["controller"]["fractional"] = {{"lambda", 0.8}, {"mu", 1.2}, {"memory", 50}};
  const Scenario ok = scenarioFromJson(j);
  EXPECT_EQ(ok.fractional, (FractionalParams{0.8, 1.2, 50}));
}

TEST(FopidTest, ATunedFopidIsFiniteAndOkOnEveryPaperCase) {
  PsoOptions pso;
  pso.particles = 12;
  pso.iterations = 5;
  pso.threads = 2;
  for (const std::string& name : kPaperCaseNames) {
    Scenario s = loadPaperCase(name);
    s.controller = builtinRegistry().controller("fopid");
    const TuningRecord r = tuneGains({s}, testing::requestWith(pso));
    EXPECT_EQ(r.tuned.size(), 9u) << name << ": λ and μ are tuned with the gains";
    s.gains = r.best.gains;
    s.fractional = r.best.fractional;
    RunLog log;
    const RunSummary run = simulate(s, &log);
    EXPECT_EQ(run.status, RunStatus::Ok) << name;
    EXPECT_TRUE(std::isfinite(run.metrics.mse_x) && std::isfinite(run.metrics.mse_theta)) << name;
    EXPECT_GT(s.fractional.lambda, 0.0);
    EXPECT_LT(s.fractional.mu, 2.0);
  }
}

}  // namespace
}  // namespace wmr
