#include "sim/tracking_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace wmr {

void MetricsAccumulator::add(const Sample& s) {
  const double ex = s.x_r - s.x, ey = s.y_r - s.y, eth = s.e3;
  const double abs_sum = std::abs(ex) + std::abs(ey) + std::abs(eth);
  sums_.samples += 1;
  sums_.mse_x += ex * ex;
  sums_.mse_y += ey * ey;
  sums_.mse_theta += eth * eth;
  sums_.itae += s.t * abs_sum * period_;
  sums_.iae += abs_sum * period_;
  sums_.ise += (ex * ex + ey * ey + eth * eth) * period_;
  sums_.max_error_x = std::max(sums_.max_error_x, std::abs(ex));
  sums_.max_error_y = std::max(sums_.max_error_y, std::abs(ey));
  sums_.max_error_theta = std::max(sums_.max_error_theta, std::abs(eth));
  sums_.control_effort += (s.tau_r * s.tau_r + s.tau_l * s.tau_l) * period_;
  sums_.peak_v = std::max(sums_.peak_v, std::abs(s.v));
  sums_.peak_omega = std::max(sums_.peak_omega, std::abs(s.omega));
  sums_.peak_tau = std::max({sums_.peak_tau, std::abs(s.tau_r), std::abs(s.tau_l)});
}

TrackingMetrics MetricsAccumulator::result() const {
  TrackingMetrics out = sums_;
  if (out.samples > 0) {
    const double count = static_cast<double>(out.samples);
    out.mse_x /= count;
    out.mse_y /= count;
    out.mse_theta /= count;
  }
  return out;
}

TrackingMetrics computeMetrics(const RunLog& log, double sample_period_s) {
  MetricsAccumulator acc(sample_period_s);
  for (const Sample& s : log.samples) acc.add(s);
  return acc.result();
}

}  // namespace wmr
