#pragma once
// The paper's circle (section 5.1): x_r = c_x + R cos(2πt/P), y_r = c_y + R sin(2πt/P),
// counter-clockwise; θ_r = π/2 + 2πt/P, v_r = 2πR/P, ω_r = 2π/P.
// Paper values: centre (1, 0), R = 1 m, P = 20π s (v_r = 0.1 m/s, ω_r = 0.1 rad/s).

#include "trajectory/trajectory.hpp"
#include "trajectory/trajectory_type.hpp"

namespace wmr {

struct CircleParams {
  double center_x_m = 1.0;
  double center_y_m = 0.0;
  double radius_m = 1.0;
  double period_s = 62.83185307179586;  ///< 20π s: one lap at 0.1 rad/s
};

class Circle final : public Trajectory {
 public:
  explicit Circle(const CircleParams& params);  ///< radius and period > 0 (WMR_DEMAND)
  std::string type() const override { return "circle"; }
  ReferenceSample at(double t) const override;
  const CircleParams& params() const { return params_; }

 private:
  CircleParams params_;
  double rate_;  // 2π/P [rad/s]
};

/// Its registry entry (registered in Registry::builtin()).
TrajectoryType circleType();

}  // namespace wmr
