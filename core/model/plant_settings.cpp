#include "model/plant_settings.hpp"

#include <cmath>

#include "common/value_check.hpp"

namespace wmr {

void FrictionParams::validate(const std::string& path) const {
  requireNonNegative(path + ".viscous_Nms", viscous_Nms);
  requireNonNegative(path + ".coulomb_Nm", coulomb_Nm);
  requirePositive(path + ".smoothing_radps", smoothing_radps);
}

void DisturbanceProfile::validate(const std::string& path) const {
  requireFinite(path + ".constant", constant);
  if (step) {
    requireNonNegative(path + ".step.at_s", step->at_s);
    requireFinite(path + ".step.value", step->value);
  }
  if (sine) {
    requireFinite(path + ".sine.amplitude", sine->amplitude);
    requireNonNegative(path + ".sine.frequency_hz", sine->frequency_hz);
    requireFinite(path + ".sine.phase_rad", sine->phase_rad);
  }
  if (noise) {
    requireNonNegative(path + ".noise.std", noise->std);
    requirePositive(path + ".noise.bandwidth_hz", noise->bandwidth_hz);
    if (noise->bandwidth_hz > kMaxNoiseBandwidthHz)
      throwInvalid(path + ".noise.bandwidth_hz", "a number ≤ " + formatNumber(kMaxNoiseBandwidthHz),
                   formatNumber(noise->bandwidth_hz));
  }
}

void DisturbanceParams::validate(const std::string& path) const {
  force_N.validate(path + ".force_N");
  torque_Nm.validate(path + ".torque_Nm");
}

void ActuatorLimits::validate(const std::string& path) const {
  requirePositive(path + ".max_torque_Nm", max_torque_Nm);
  if (no_load_speed_radps) requirePositive(path + ".no_load_speed_radps", *no_load_speed_radps);
}

void SensingParams::validate(const std::string& path) const {
  requireNonNegative(path + ".noise.x_m", noise_x_m);
  requireNonNegative(path + ".noise.y_m", noise_y_m);
  requireNonNegative(path + ".noise.theta_rad", noise_theta_rad);
  requireNonNegative(path + ".noise.v_mps", noise_v_mps);
  requireNonNegative(path + ".noise.omega_radps", noise_omega_radps);
  if (encoder_counts_per_rev) {
    const double c = *encoder_counts_per_rev;
    if (!std::isfinite(c) || c < 1.0 || c > kMaxEncoderCounts || c != std::floor(c))
      throwInvalid(path + ".encoder_counts_per_rev", "a whole number 1 … 1e9", formatNumber(c));
  }
  requireNonNegative(path + ".delay_s", delay_s);
}

std::size_t noiseKnotCount(const DisturbanceProfile::Noise& noise, double duration_s) {
  const double knots = std::ceil(2.0 * noise.bandwidth_hz * std::max(0.0, duration_s)) + 2.0;
  return knots > static_cast<double>(kMaxNoiseKnots) ? kMaxNoiseKnots + 1 : static_cast<std::size_t>(knots);
}

void PlantSettings::validate() const {
  if (robot) robot->validate("plant.robot");
  if (friction) friction->validate("plant.friction");
  if (disturbance) disturbance->validate("plant.disturbance");
  if (actuator) actuator->validate("plant.actuator");
  if (sensing) sensing->validate("plant.sensing");
  for (std::size_t i = 0; i < effects.size(); ++i) {
    effects[i].validate();
    for (std::size_t j = 0; j < i; ++j)
      if (effects[j].name() == effects[i].name()) throwInvalid("plant." + effects[i].name(), "one of a kind", "two");
  }
  if (static_cast<double>(seed) >= kMaxSeed) throwInvalid("plant.seed", "a whole number 0 … 2^53", std::to_string(seed));
}

const EffectSpec* PlantSettings::effect(std::string_view name) const {
  for (const EffectSpec& e : effects)
    if (e.name() == name) return &e;
  return nullptr;
}

EffectSpec* PlantSettings::effect(std::string_view name) {
  for (EffectSpec& e : effects)
    if (e.name() == name) return &e;
  return nullptr;
}

void PlantSettings::validateFor(double duration_s, double sample_period_s) const {
  validate();
  if (sensing && sensing->delay_s > sample_period_s)
    throwInvalid("plant.sensing.delay_s", "at most one sample period, " + formatNumber(sample_period_s) + " s",
                 formatNumber(sensing->delay_s));
  if (!disturbance) return;
  const auto knots = [&](const DisturbanceProfile& p, const std::string& path) {
    if (p.noise && p.noise->std > 0.0 && noiseKnotCount(*p.noise, duration_s) > kMaxNoiseKnots)
      throwInvalid(path + ".noise.bandwidth_hz",
                   "at most " + std::to_string(kMaxNoiseKnots) + " knots over the run (2 × bandwidth × duration)",
                   formatNumber(p.noise->bandwidth_hz));
  };
  knots(disturbance->force_N, "plant.disturbance.force_N");
  knots(disturbance->torque_Nm, "plant.disturbance.torque_Nm");
}

std::vector<EffectLine> PlantSettings::lines(const RobotParams& nominal) const {
  std::vector<EffectLine> out;
  if (actuator) out.push_back({EffectLine::Signal::WheelTorques, "drive limit ±τ_max", actuator->max_torque_Nm, true});
  for (const EffectSpec& e : effects)
    for (EffectLine& line : e.lines(robot ? *robot : nominal)) out.push_back(std::move(line));
  return out;
}

}  // namespace wmr
