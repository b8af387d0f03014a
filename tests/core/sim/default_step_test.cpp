// The measurement behind kDefaultStep (sim/simulation_settings.hpp), kept as a test: the default
// RK4 step is the coarsest step of the 1-2-5 series dividing T0 (T0/1, T0/2, T0/5, T0/10, …)
// whose MSE x, y, θ agree with a 0.1 ms run to 1e-6 relative on all six paper cases (default
// gains, T0 = 0.1 s, the scenario durations).
//
// Measured here (worst relative deviation over the 18 MSE values): T0/5 = 20 ms 9.2e-6,
// T0/10 = 10 ms 6.7e-7. The off-series T0/9 = 11.1 ms passes too, by a hair (9.98e-7): we keep
// 10 ms, a step users can type, with a 1.5× margin.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "support/paper_cases.hpp"

namespace wmr {
namespace {

using testing::kPaperCaseNames;
using testing::loadPaperCase;
using testing::simulate;

constexpr double kTolerance = 1e-6;

double worstRelativeDeviation(double step, const std::vector<TrackingMetrics>& reference) {
  double worst = 0.0;
  for (std::size_t i = 0; i < kPaperCaseNames.size(); ++i) {
    Scenario s = loadPaperCase(kPaperCaseNames[i]);
    s.simulation.step_s = step;
    const RunSummary r = simulate(s);
    if (r.status != RunStatus::Ok) return INFINITY;
    const TrackingMetrics& ref = reference[i];
    worst = std::max({worst, std::abs(r.metrics.mse_x - ref.mse_x) / ref.mse_x,
                      std::abs(r.metrics.mse_y - ref.mse_y) / ref.mse_y,
                      std::abs(r.metrics.mse_theta - ref.mse_theta) / ref.mse_theta});
  }
  return worst;
}

TEST(DefaultStepTest, DefaultStepIsTheCoarsestThatMatchesATenthOfAMillisecond) {
  std::vector<TrackingMetrics> reference;
  for (const std::string& name : kPaperCaseNames) {
    Scenario s = loadPaperCase(name);
    s.simulation.step_s = 1e-4;
    const RunSummary r = simulate(s);
    ASSERT_EQ(r.status, RunStatus::Ok) << name;
    reference.push_back(r.metrics);
  }
  SimulationSettings defaults;
  const std::size_t n = defaults.substeps();
  ASSERT_EQ(n, 10u);  // 10 substeps of 10 ms per 0.1 s sample
  const double at_default = worstRelativeDeviation(defaults.effectiveStep(), reference);
  const std::size_t coarser_n = 5;  // the next coarser step of the 1-2-5 series
  const double coarser = worstRelativeDeviation(defaults.sample_period_s / static_cast<double>(coarser_n), reference);
  std::printf("worst relative MSE deviation from h = 0.1 ms: %.3g at h = T0/%zu, %.3g at h = T0/%zu\n", at_default, n,
              coarser, coarser_n);
  EXPECT_LT(at_default, kTolerance);
  EXPECT_GE(coarser, kTolerance) << "a coarser step would do: kDefaultStep should grow";
}

}  // namespace
}  // namespace wmr
