#include "trajectory/lemniscate.hpp"

#include <cmath>
#include <numbers>

#include "common/demand.hpp"
#include "trajectory/trajectory_type.hpp"

namespace wmr {

Lemniscate::Lemniscate(const LemniscateParams& params) : params_(params) {
  WMR_DEMAND(params_.size_x_m > 0.0 && params_.size_y_m > 0.0 && params_.period_s > 0.0);
  rate_ = 2.0 * std::numbers::pi / params_.period_s;
}

ReferenceSample Lemniscate::at(double t) const {
  const double a = params_.size_x_m, b = params_.size_y_m, al = rate_;
  const double phi = al * t;
  const double s1 = std::sin(phi), c1 = std::cos(phi);
  const double s2 = std::sin(2.0 * phi), c2 = std::cos(2.0 * phi);

  // Derivatives of x_r = a sin(αt) and y_r = b sin(2αt) up to the third order.
  const double xd = a * al * c1, xdd = -a * al * al * s1, xddd = -a * al * al * al * c1;
  const double yd = 2.0 * b * al * c2, ydd = -4.0 * b * al * al * s2, yddd = -8.0 * b * al * al * al * c2;

  const double speed_sq = xd * xd + yd * yd;  // never 0: ẋ = 0 only where |ẏ| = 2bα
  const double speed = std::sqrt(speed_sq);
  const double cross = ydd * xd - xdd * yd;        // ÿẋ − ẍẏ
  const double cross_dot = yddd * xd - xddd * yd;  // its time derivative
  const double dot = xd * xdd + yd * ydd;          // ẋẍ + ẏÿ = v v̇

  ReferenceSample s;
  s.x = params_.center_x_m + a * s1;
  s.y = params_.center_y_m + b * s2;
  // The heading sweeps through ±π only on the left lobe (ẋ < 0), where ẏ ≥ 0 exactly on the
  // arc between the two branch-cut crossings; shifting that arc by −2π makes θ_r continuous,
  // with the same value every lap (the figure eight's total turning is zero).
  double heading = std::atan2(yd, xd);
  if (xd < 0.0 && heading > 0.0) heading -= 2.0 * std::numbers::pi;
  s.theta = heading;
  s.v = speed;                                          // eq. (19)
  s.omega = cross / speed_sq;                           // eq. (20)
  s.v_dot = dot / speed;
  s.omega_dot = (cross_dot * speed_sq - 2.0 * cross * dot) / (speed_sq * speed_sq);
  return s;
}

TrajectoryType lemniscateType() {
  const LemniscateParams d;
  return {"infinity",
          "the paper's infinity (sections 5.2-5.3): a lemniscate of Gerono, centre, sizes a and b, one lap per period",
          {{"center_x_m", "centre x", "m", d.center_x_m, ValueRule::Finite},
           {"center_y_m", "centre y", "m", d.center_y_m, ValueRule::Finite},
           {"size_x_m", "size a", "m", d.size_x_m, ValueRule::Positive},
           {"size_y_m", "size b", "m", d.size_y_m, ValueRule::Positive},
           {"period_s", "period", "s", d.period_s, ValueRule::Positive}},
          [](std::span<const double> v, std::span<const PathPoint>) {
            return std::make_unique<Lemniscate>(LemniscateParams{v[0], v[1], v[2], v[3], v[4]});
          }};
}

}  // namespace wmr
