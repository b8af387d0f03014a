#include "trajectory/circle.hpp"

#include <cmath>
#include <numbers>

#include "common/value_check.hpp"

namespace wmr {

void CircleParams::validate() const {
  requireFinite("trajectory.center_x_m", center_x_m);
  requireFinite("trajectory.center_y_m", center_y_m);
  requirePositive("trajectory.radius_m", radius_m);
  requirePositive("trajectory.period_s", period_s);
}

Circle::Circle(const CircleParams& params) : params_(params) {
  params_.validate();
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

}  // namespace wmr
