#include "trajectory/line.hpp"

#include <cmath>

#include "common/demand.hpp"
#include "trajectory/trajectory_type.hpp"

namespace wmr {

Line::Line(const LineParams& params) : params_(params) {
  WMR_DEMAND(params_.speed_mps > 0.0);  // eq. (16-20) need v_r > 0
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

TrajectoryType lineType() {
  const LineParams d;
  return {"line",
          "the paper's straight line (sections 5.4-5.5, eq. 48): start, heading, constant speed",
          {{"start_x_m", "start x", "m", d.start_x_m, ValueRule::Finite},
           {"start_y_m", "start y", "m", d.start_y_m, ValueRule::Finite},
           {"heading_rad", "heading", "rad", d.heading_rad, ValueRule::Finite},
           {"speed_mps", "speed", "m/s", d.speed_mps, ValueRule::Positive}},
          [](std::span<const double> v, std::span<const PathPoint>) { return std::make_unique<Line>(LineParams{v[0], v[1], v[2], v[3]}); }};
}

}  // namespace wmr
