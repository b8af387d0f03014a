#pragma once
// Scores of a run over its samples k = 0 … N (docs/model.md §5 and §7). With e_x = x_r − x,
// e_y = y_r − y and e3 the wrapped orientation error of eq. (21):
//   MSE_c  = 1/(N+1) Σ e_c²                        (what the paper reports)
//   ITAE   = Σ t_k (|e_x| + |e_y| + |e3|) T0       (the paper's objective, rectangle rule)
//   IAE    = Σ (|e_x| + |e_y| + |e3|) T0
//   ISE    = Σ (e_x² + e_y² + e3²) T0
//   effort = Σ (τ_r² + τ_l²) T0                    [N²·m²·s]
//   peaks  = max_k |v_k|, max_k |ω_k|, max_k max(|τ_r|, |τ_l|)   over the logged samples (the
//            CSV's rows), so that they equal the time series' maxima
// Units mix metres and radians exactly as the paper's sums do.

#include <cstddef>

#include "sim/run_log.hpp"

namespace wmr {

struct TrackingMetrics {
  std::size_t samples = 0;
  double mse_x = 0.0, mse_y = 0.0, mse_theta = 0.0;     ///< [m², m², rad²]
  double itae = 0.0, iae = 0.0, ise = 0.0;
  double max_error_x = 0.0, max_error_y = 0.0, max_error_theta = 0.0;  ///< max |e| [m, m, rad]
  double control_effort = 0.0;
  double peak_v = 0.0, peak_omega = 0.0, peak_tau = 0.0;  ///< how hard the gains drive the robot [m/s, rad/s, N·m]
  double mseSum() const { return mse_x + mse_y + mse_theta; }
};

/// Accumulates the scores sample by sample, so a simulation can score itself without a log.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(double sample_period_s) : period_(sample_period_s) {}
  void add(const Sample& s);
  TrackingMetrics result() const;

 private:
  double period_;
  TrackingMetrics sums_;  // the MSE fields hold sums of squares until result()
};

/// The same scores computed from a log.
TrackingMetrics computeMetrics(const RunLog& log, double sample_period_s);

}  // namespace wmr
