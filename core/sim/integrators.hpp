#pragma once
// Integrators for the plant between two controller samples (docs/model.md §7): the torque is held,
// so the right-hand side depends on the state only.

#include <cstddef>

#include "model/robot_dynamics.hpp"

namespace wmr {

/// One classical Runge-Kutta step of size h [s] from time t of a right-hand side f(t, y), its first
/// stage k1 = f(t, y) already known. The time is the disturbance's (docs/model.md §10); a plant
/// without one ignores it.
template <class Rhs>
PlantState rk4StepFrom(const Rhs& f, double t, const PlantState& y, const PlantState& k1, double h) {
  const PlantState k2 = f(t + 0.5 * h, y + (0.5 * h) * k1);
  const PlantState k3 = f(t + 0.5 * h, y + (0.5 * h) * k2);
  const PlantState k4 = f(t + h, y + h * k3);
  return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// The same step, k1 computed here.
template <class Rhs>
PlantState rk4StepAt(const Rhs& f, double t, const PlantState& y, double h) {
  return rk4StepFrom(f, t, y, f(t, y), h);
}

/// One classical Runge-Kutta step of an autonomous f(y).
template <class Rhs>
PlantState rk4Step(const Rhs& f, const PlantState& y, double h) {
  return rk4StepAt([&f](double, const PlantState& s) { return f(s); }, 0.0, y, h);
}

/// Settings of the adaptive Dormand-Prince 5(4) integrator (the pair of MATLAB's ode45).
struct AdaptiveTolerance {
  double rel = 1e-8;   ///< relative tolerance [-]
  double abs = 1e-10;  ///< absolute tolerance, in the state's units
};

/// Adaptive Dormand-Prince 5(4), local extrapolation, step control on the max-norm of the
/// scaled error. Keeps its proposed step between calls so that consecutive sample intervals
/// start with the step the previous one ended with.
class DormandPrince {
 public:
  explicit DormandPrince(const AdaptiveTolerance& tol, double initial_step_s);

  /// Integrates y of f(t, y) from t_start over span and lands exactly at t_start + span. Returns
  /// false if the step size collapsed (the solution is blowing up or not finite): the caller
  /// reports divergence. The error is measured on the first five components only: the sixth, the
  /// distance rolled, is a quadrature of v that nothing reads back.
  template <class Rhs>
  bool integrateAt(const Rhs& f, PlantState& y, double t_start, double span);
  /// The same for an autonomous f(y) over [0, span].
  template <class Rhs>
  bool integrate(const Rhs& f, PlantState& y, double span) {
    return integrateAt([&f](double, const PlantState& s) { return f(s); }, y, 0.0, span);
  }

  std::size_t evaluations() const { return evaluations_; }
  std::size_t rejected() const { return rejected_; }

 private:
  AdaptiveTolerance tol_;
  double proposal_;  // next step to try [s]
  std::size_t evaluations_ = 0;
  std::size_t rejected_ = 0;
};

}  // namespace wmr

#include "sim/integrators_impl.hpp"
