#include "sim/simulation_settings.hpp"

#include <cmath>

#include "common/demand.hpp"
#include "common/value_check.hpp"

namespace wmr {

namespace {
constexpr double kMaxSamples = 1e7;  // 10 million samples × 192 B is a 1.9 GB log: refuse more
constexpr double kMaxSteps = 1e9;
}

std::string integratorName(Integrator integrator) {
  switch (integrator) {
    case Integrator::Rk4: return "rk4";
    case Integrator::Rk45: return "rk45";
  }
  WMR_DEMAND(false);
  return {};
}

Integrator parseIntegrator(const std::string& name, const std::string& field) {
  if (name == "rk4") return Integrator::Rk4;
  if (name == "rk45") return Integrator::Rk45;
  throwInvalid(field, "rk4 or rk45", "'" + name + "'");
}

void SimulationSettings::validate() const {
  requirePositive("simulation.duration_s", duration_s);
  requirePositive("simulation.sample_period_s", sample_period_s);
  if (sample_period_s > duration_s)
    throwInvalid("simulation.sample_period_s", "a number <= duration_s (" + formatNumber(duration_s) + ")",
                 formatNumber(sample_period_s));
  if (duration_s / sample_period_s > kMaxSamples)
    throwInvalid("simulation.duration_s",
                 "at most 1e7 samples: a number <= " + formatNumber(kMaxSamples * sample_period_s) +
                     " s at sample_period_s " + formatNumber(sample_period_s) + " s",
                 formatNumber(duration_s));
  requirePositive("simulation.step_s", step_s);
  if (step_s > sample_period_s)
    throwInvalid("simulation.step_s", "a number <= sample_period_s (" + formatNumber(sample_period_s) + ")",
                 formatNumber(step_s));
  if (sample_period_s / step_s > 1e6)
    throwInvalid("simulation.step_s", "at most 1e6 steps per sample period", formatNumber(step_s));
  // A bound on the run's time whatever the values: at most kMaxSteps fixed steps in all (about a
  // minute at 70 ns a step), and RK45 tolerances within what doubles resolve.
  if (integrator == Integrator::Rk4 && duration_s / step_s > kMaxSteps)
    throwInvalid("simulation.step_s", "at most 1e9 integrator steps in the run (duration_s / step_s)",
                 formatNumber(step_s));
  requirePositive("simulation.rel_tol", tolerance.rel);
  requirePositive("simulation.abs_tol", tolerance.abs);
  if (integrator == Integrator::Rk45 && tolerance.rel < 1e-13)
    throwInvalid("simulation.rel_tol", "a number >= 1e-13 (doubles resolve about 1e-16)", formatNumber(tolerance.rel));
  if (integrator == Integrator::Rk45 && tolerance.abs < 1e-15)
    throwInvalid("simulation.abs_tol", "a number >= 1e-15", formatNumber(tolerance.abs));
  requirePositive("simulation.divergence.max_position_error_m", limits.max_position_error_m);
  requirePositive("simulation.divergence.max_speed_mps", limits.max_speed_mps);
  requirePositive("simulation.divergence.max_yaw_rate_radps", limits.max_yaw_rate_radps);
}

std::size_t SimulationSettings::sampleCount() const {
  return static_cast<std::size_t>(std::llround(duration_s / sample_period_s));
}

std::size_t SimulationSettings::substeps() const {
  // The 1e-9 slack makes T0 = 0.1, h = 0.01 give n = 10 despite 0.1/0.01 = 10.000000000000002.
  const double ratio = sample_period_s / step_s;
  return static_cast<std::size_t>(std::max(1.0, std::ceil(ratio - 1e-9)));
}

}  // namespace wmr
