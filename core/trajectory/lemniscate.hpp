#pragma once
// The paper's "infinity" trajectory (sections 5.2 and 5.3), a lemniscate of Gerono traced once
// per period:
//   x_r = c_x + a sin(2πt/P),   y_r = c_y + b sin(4πt/P),
// θ_r = atan2(ẏ_r, ẋ_r) kept continuous, v_r and ω_r from eq. (19-20) with analytic derivatives.
// Paper values: centre (0.75, 0), a = b = 0.75 m, P = 50 s; θ_r(0) = atan(2) = 1.1071 rad.

#include "trajectory/trajectory.hpp"
#include "trajectory/trajectory_type.hpp"

namespace wmr {

struct LemniscateParams {
  double center_x_m = 0.75;
  double center_y_m = 0.0;
  double size_x_m = 0.75;  ///< a [m]
  double size_y_m = 0.75;  ///< b [m]
  double period_s = 50.0;  ///< P [s], one lap
};

class Lemniscate final : public Trajectory {
 public:
  explicit Lemniscate(const LemniscateParams& params);
  std::string type() const override { return "infinity"; }
  ReferenceSample at(double t) const override;
  const LemniscateParams& params() const { return params_; }

 private:
  LemniscateParams params_;
  double rate_;  // α = 2π/P [rad/s]
};

/// Its registry entry (registered in Registry::builtin()).
TrajectoryType lemniscateType();

}  // namespace wmr
