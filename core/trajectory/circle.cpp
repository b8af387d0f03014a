#include "trajectory/circle.hpp"

#include <cmath>
#include <numbers>

#include "common/demand.hpp"
#include "trajectory/trajectory_type.hpp"

namespace wmr {

Circle::Circle(const CircleParams& params) : params_(params) {
  WMR_DEMAND(params_.radius_m > 0.0 && params_.period_s > 0.0);
  rate_ = 2.0 * std::numbers::pi / params_.period_s;
}

ReferenceSample Circle::at(double t) const {
  const double phase = rate_ * t;
  ReferenceSample s;
  s.x = params_.center_x_m + params_.radius_m * std::cos(phase);
  s.y = params_.center_y_m + params_.radius_m * std::sin(phase);
  s.theta = 0.5 * std::numbers::pi + phase;  // tangent of a counter-clockwise circle, unwrapped
  s.v = params_.radius_m * rate_;            // eq. (19)
  s.omega = rate_;                           // eq. (20): (ÿẋ − ẍẏ)/v² = R²Ω³/(R²Ω²)
  return s;
}

TrajectoryType circleType() {
  const CircleParams d;
  return {"circle",
          "the paper's circle (section 5.1): centre, radius, one lap per period, counter-clockwise",
          {{"center_x_m", "centre x", "m", d.center_x_m, ValueRule::Finite},
           {"center_y_m", "centre y", "m", d.center_y_m, ValueRule::Finite},
           {"radius_m", "radius", "m", d.radius_m, ValueRule::Positive},
           {"period_s", "period", "s", d.period_s, ValueRule::Positive}},
          [](std::span<const double> v, std::span<const PathPoint>) { return std::make_unique<Circle>(CircleParams{v[0], v[1], v[2], v[3]}); }};
}

}  // namespace wmr
