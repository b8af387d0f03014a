#pragma once
// The speed limit for the simulator benchmark: the same model and controller (paper-pid on the
// paper's circle) as one plain loop, with no logging, no virtual calls and no abstraction.

#include <cstddef>

namespace wmr::bench {

struct BareResult {
  double mse_x, mse_y, mse_theta;
  std::size_t rk4_steps;
};

/// circle-1 from rest with the given gains; substeps RK4 steps per T0 = 0.1 s sample.
BareResult bareCircleOne(double Kp, double Ki, double Kd, double k1, double k2, double k3, double k4,
                         std::size_t substeps);

}  // namespace wmr::bench
