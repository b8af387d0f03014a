#pragma once
// How a run is simulated: duration, controller sample period, plant integrator (docs/model.md §7).

#include <cstddef>
#include <string>

#include "sim/integrators.hpp"

namespace wmr {

enum class Integrator { Rk4, Rk45 };
std::string integratorName(Integrator integrator);  ///< "rk4", "rk45"
/// Throws std::invalid_argument "FIELD: expected rk4 or rk45, got 'NAME'".
Integrator parseIntegrator(const std::string& name, const std::string& field);

/// The default RK4 step [s]. Chosen by measurement (tests/core/sim/default_step_test.cpp): the
/// coarsest step of the 1-2-5 series dividing T0 = 0.1 s whose MSE x, y, θ agree with a 0.1 ms
/// run to 1e-6 relative on all six paper cases with the default gains (6.7e-7; 20 ms gives 9.2e-6).
inline constexpr double kDefaultStep = 0.01;

/// A run is diverged when any of these is exceeded (or the state is not finite).
struct DivergenceLimits {
  double max_position_error_m = 100.0;   ///< |x_r − x| or |y_r − y| [m]
  double max_speed_mps = 100.0;          ///< |v| [m/s]
  double max_yaw_rate_radps = 1000.0;    ///< |ω| [rad/s]
};

struct SimulationSettings {
  double duration_s = 62.83185307179586;  ///< simulated time [s]
  double sample_period_s = 0.1;           ///< T0, the zero-order-hold controller period [s]
  Integrator integrator = Integrator::Rk4;
  /// RK4: the step is the largest h ≤ step_s that divides T0 (h = T0/n). RK45: the first trial step.
  double step_s = kDefaultStep;
  AdaptiveTolerance tolerance;  ///< RK45 only
  DivergenceLimits limits;

  /// Throws std::invalid_argument naming "simulation.<field>" and the value.
  void validate() const;
  /// N = round(duration / T0); samples k = 0 … N.
  std::size_t sampleCount() const;
  /// RK4 substeps per sample, n = ⌈T0 / step_s⌉ (so h = T0/n ≤ step_s).
  std::size_t substeps() const;
  /// The RK4 step actually used, T0/n [s].
  double effectiveStep() const { return sample_period_s / static_cast<double>(substeps()); }
};

}  // namespace wmr
