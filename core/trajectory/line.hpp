#pragma once
// The paper's straight line (sections 5.4 and 5.5, eq. 48): from (x0, y0) along the constant heading θ_r at speed
// v_r, eq. (16-17): x_r = x0 + v_r cos(θ_r) t, y_r = y0 + v_r sin(θ_r) t, ω_r = 0.
// Paper values: start (1, 2), θ_r = 0.463 rad. docs/model.md §2, a choice: v_r = 0.1 m/s (the paper gives
// none). The paper prints the direction as (0.894, 0.4475); we read those as cos θ_r, sin θ_r of
// eq. (16-17) (cos 0.463 = 0.8947, sin 0.463 = 0.4466), so that θ_r is the direction of motion.

#include "trajectory/trajectory.hpp"
#include "trajectory/trajectory_type.hpp"

namespace wmr {

struct LineParams {
  double start_x_m = 1.0;
  double start_y_m = 2.0;
  double heading_rad = 0.463;
  double speed_mps = 0.1;
};

class Line final : public Trajectory {
 public:
  explicit Line(const LineParams& params);
  std::string type() const override { return "line"; }
  ReferenceSample at(double t) const override;
  const LineParams& params() const { return params_; }

 private:
  LineParams params_;
  double vx_, vy_;  // [m/s]
};

/// Its registry entry (registered in Registry::builtin()).
TrajectoryType lineType();

}  // namespace wmr
