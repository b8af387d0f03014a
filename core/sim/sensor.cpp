#include "sim/sensor.hpp"

#include <cmath>
#include <numbers>

#include "common/random.hpp"

namespace wmr {

namespace {
constexpr std::uint64_t kFirstSensorStream = 11;  // x, y, θ, v, ω: streams 11 … 15
}

Sensor::Sensor(const SensingParams* params, std::uint64_t seed, const RobotParams& nominal, const RobotParams& plant,
               const PlantState& initial, double sample_period_s)
    : params_(params), seed_(seed), nominal_(nominal), plant_(plant), theta0_(initial[state_index::kTheta]),
      period_(sample_period_s) {
  if (params_ != nullptr && params_->encoder_counts_per_rev) previous_ = counts(initial);
}

std::array<double, 2> Sensor::counts(const PlantState& s) const {
  // Wheel angles from the distance rolled and the heading turned: φ_r,l = (s ± L (θ − θ0)) / r.
  const double turned = plant_.half_track_m * (s[state_index::kTheta] - theta0_);
  const double per_rad = *params_->encoder_counts_per_rev / (2.0 * std::numbers::pi);
  const double rolled = s[state_index::kDistance];
  return {std::floor((rolled + turned) / plant_.wheel_radius_m * per_rad),
          std::floor((rolled - turned) / plant_.wheel_radius_m * per_rad)};
}

PlantState Sensor::measure(std::size_t k, const PlantState& truth) {
  if (params_ == nullptr) return truth;
  using namespace state_index;
  PlantState m = truth;
  if (params_->encoder_counts_per_rev && k > 0) {
    // Wheel speeds from the counts of the last period, converted with the nominal geometry. At
    // k = 0 there is no previous period: the controller knows the start (the initial velocities).
    const std::array<double, 2> now = counts(truth);
    const double rad_per_count_per_s = 2.0 * std::numbers::pi / (*params_->encoder_counts_per_rev * period_);
    const double right = (now[0] - previous_[0]) * rad_per_count_per_s;
    const double left = (now[1] - previous_[1]) * rad_per_count_per_s;
    previous_ = now;
    m[kV] = nominal_.wheel_radius_m * (right + left) / 2.0;
    m[kOmega] = nominal_.wheel_radius_m * (right - left) / (2.0 * nominal_.half_track_m);
  }
  const double sigma[5] = {params_->noise_x_m, params_->noise_y_m, params_->noise_theta_rad, params_->noise_v_mps,
                           params_->noise_omega_radps};
  for (int c = 0; c < 5; ++c)
    if (sigma[c] > 0.0) m[c] += sigma[c] * standardNormal(seed_, kFirstSensorStream + c, k);
  return m;
}

}  // namespace wmr
