#include "sim/tracking_metrics.hpp"

#include <gtest/gtest.h>

namespace wmr {
namespace {

Sample at(double t, double ex, double ey, double e3, double tau_r, double tau_l) {
  Sample s{};
  s.t = t;
  s.x_r = 1.0 + ex;  // x = 1
  s.x = 1.0;
  s.y_r = ey;
  s.e3 = e3;
  s.tau_r = tau_r;
  s.tau_l = tau_l;
  return s;
}

TEST(TrackingMetricsTest, MatchesAHandComputationOverThreeSamples) {
  RunLog log;
  log.samples = {at(0.0, 0.5, -0.2, 0.1, 1.0, 0.0), at(0.1, -0.3, 0.1, -0.2, 0.0, 2.0),
                 at(0.2, 0.1, 0.0, 0.4, 1.0, 1.0)};
  const TrackingMetrics m = computeMetrics(log, 0.1);
  EXPECT_EQ(m.samples, 3u);
  EXPECT_NEAR(m.mse_x, (0.25 + 0.09 + 0.01) / 3, 1e-15);
  EXPECT_NEAR(m.mse_y, (0.04 + 0.01 + 0.0) / 3, 1e-15);
  EXPECT_NEAR(m.mse_theta, (0.01 + 0.04 + 0.16) / 3, 1e-15);
  // |e| sums: 0.8, 0.6, 0.5. ITAE = (0·0.8 + 0.1·0.6 + 0.2·0.5)·0.1 = 0.016
  EXPECT_NEAR(m.itae, 0.016, 1e-15);
  EXPECT_NEAR(m.iae, (0.8 + 0.6 + 0.5) * 0.1, 1e-15);
  EXPECT_NEAR(m.ise, (0.30 + 0.14 + 0.17) * 0.1, 1e-15);
  EXPECT_NEAR(m.max_error_x, 0.5, 1e-15);
  EXPECT_NEAR(m.max_error_y, 0.2, 1e-15);
  EXPECT_NEAR(m.max_error_theta, 0.4, 1e-15);
  EXPECT_NEAR(m.control_effort, (1.0 + 4.0 + 2.0) * 0.1, 1e-15);
  EXPECT_NEAR(m.mseSum(), m.mse_x + m.mse_y + m.mse_theta, 0.0);
  // Peaks: no velocities set, so |v| and |ω| are 0; the largest wheel torque is τ_l = 2.
  EXPECT_EQ(m.peak_v, 0.0);
  EXPECT_EQ(m.peak_omega, 0.0);
  EXPECT_EQ(m.peak_tau, 2.0);
}

TEST(TrackingMetricsTest, PeaksAreTheLargestMagnitudesOfEitherSign) {
  RunLog log;
  log.samples = {at(0.0, 0, 0, 0, -0.5, 0.25), at(0.1, 0, 0, 0, 0.3, -0.7), at(0.2, 0, 0, 0, 0.1, 0.1)};
  log.samples[0].v = 0.2;
  log.samples[1].v = -0.9;  // backwards counts
  log.samples[2].v = 0.4;
  log.samples[0].omega = -3.0;
  log.samples[2].omega = 2.5;
  const TrackingMetrics m = computeMetrics(log, 0.1);
  EXPECT_EQ(m.peak_v, 0.9);
  EXPECT_EQ(m.peak_omega, 3.0);
  EXPECT_EQ(m.peak_tau, 0.7);
}

TEST(TrackingMetricsTest, EmptyLogScoresZeroWithoutDividingByZero) {
  const TrackingMetrics m = computeMetrics(RunLog{}, 0.1);
  EXPECT_EQ(m.samples, 0u);
  EXPECT_EQ(m.mse_x, 0.0);
}

}  // namespace
}  // namespace wmr
