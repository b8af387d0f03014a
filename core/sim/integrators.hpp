#pragma once
// Integrators for the plant between two controller samples (docs/model.md §7): the torque is held,
// so the right-hand side depends on the state only.

#include <cstddef>

#include "model/robot_dynamics.hpp"

namespace wmr {

/// One classical Runge-Kutta step of size h [s].
template <class Rhs>
PlantState rk4Step(const Rhs& f, const PlantState& y, double h) {
  const PlantState k1 = f(y);
  const PlantState k2 = f(y + (0.5 * h) * k1);
  const PlantState k3 = f(y + (0.5 * h) * k2);
  const PlantState k4 = f(y + h * k3);
  return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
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

  /// Integrates y over [0, span] and lands exactly at span. Returns false if the step size
  /// collapsed (the solution is blowing up or not finite): the caller reports divergence.
  template <class Rhs>
  bool integrate(const Rhs& f, PlantState& y, double span);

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
