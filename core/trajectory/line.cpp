#include "trajectory/line.hpp"

#include <cmath>

#include "common/value_check.hpp"

namespace wmr {

void LineParams::validate() const {
  requireFinite("trajectory.start_x_m", start_x_m);
  requireFinite("trajectory.start_y_m", start_y_m);
  requireFinite("trajectory.heading_rad", heading_rad);
  requirePositive("trajectory.speed_mps", speed_mps);  // eq. (16-20) need v_r > 0
}

Line::Line(const LineParams& params) : params_(params) {
  params_.validate();
  vx_ = params_.speed_mps * std::cos(params_.heading_rad);
  vy_ = params_.speed_mps * std::sin(params_.heading_rad);
}

ReferenceSample Line::at(double t) const {
  ReferenceSample s;
  s.x = params_.start_x_m + vx_ * t;  // eq. (16)
  s.y = params_.start_y_m + vy_ * t;  // eq. (17)
  s.theta = params_.heading_rad;
  s.v = params_.speed_mps;
  return s;
}

}  // namespace wmr
