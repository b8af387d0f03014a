#include "scenario/scenario.hpp"

#include "common/demand.hpp"
#include "common/value_check.hpp"

namespace wmr {

PlantState InitialState::toPlantState() const {
  PlantState s;
  s << x_m, y_m, theta_rad, v_mps, omega_radps, 0.0;  // nothing rolled yet
  return s;
}

void Scenario::validate() const {
  // The name becomes part of output file names: keep it to a portable set.
  const bool portable = !name.empty() && name.find_first_not_of(
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") == std::string::npos &&
      name[0] != '.';
  if (!portable) throwInvalid("name", "letters, digits, '.', '_' or '-' (not starting with '.')", "\"" + name + "\"");
  robot.validate();
  trajectory.validate();
  requireFinite("initial.x_m", initial.x_m);
  requireFinite("initial.y_m", initial.y_m);
  requireFinite("initial.theta_rad", initial.theta_rad);
  requireFinite("initial.v_mps", initial.v_mps);
  requireFinite("initial.omega_radps", initial.omega_radps);
  simulation.validate();
  plant.validateFor(simulation.duration_s, simulation.sample_period_s);
  gains.validate("controller.gains");
  fractional.validate("controller.fractional");
  WMR_DEMAND(controller != nullptr);
  (void)controller->make(params(), RobotDynamics(robot));  // the controller's own checks
  if (paper_mse) {
    requireNonNegative("paper_mse.x", paper_mse->x);
    requireNonNegative("paper_mse.y", paper_mse->y);
    requireNonNegative("paper_mse.theta", paper_mse->theta);
  }
  if (uncertainty) uncertainty->validate();
  if (target_mse) {
    requirePositive("target_mse.x", target_mse->x);
    requirePositive("target_mse.y", target_mse->y);
    requirePositive("target_mse.theta", target_mse->theta);
  }
}

std::vector<std::string> plantEffectNames(const PlantSettings& plant) {
  std::vector<std::string> names;
  if (plant.robot) names.push_back("model error");
  if (plant.friction) names.push_back("friction");
  if (plant.disturbance) names.push_back("disturbance");
  if (plant.actuator) names.push_back("actuator limits");
  if (plant.sensing) names.push_back("sensing");
  for (const EffectSpec& e : plant.effects) names.push_back(e.type->title);
  return names;
}

std::string plantSettingsText(const PlantSettings& plant) {
  std::vector<std::string> parts;
  const auto n = [](double v) { return formatNumber(v); };
  if (plant.robot) {
    const RobotParams& r = *plant.robot;
    parts.push_back("model error: the plant's m " + n(r.mass_kg) + " kg, I_c " + n(r.inertia_c_kgm2) + " kg·m², L " +
                    n(r.half_track_m) + " m, r " + n(r.wheel_radius_m) + " m, d " + n(r.com_offset_m) + " m");
  }
  if (plant.friction)
    parts.push_back("friction b " + n(plant.friction->viscous_Nms) + " N·m·s/rad, c " + n(plant.friction->coulomb_Nm) +
                    " N·m, ε " + n(plant.friction->smoothing_radps) + " rad/s per wheel");
  if (plant.disturbance) {
    const auto profile = [&](const DisturbanceProfile& p, const char* unit) {
      std::vector<std::string> q;
      if (p.constant != 0.0) q.push_back("constant " + n(p.constant) + " " + unit);
      if (p.step) q.push_back("step " + n(p.step->value) + " " + unit + " at " + n(p.step->at_s) + " s");
      if (p.sine)
        q.push_back("sine " + n(p.sine->amplitude) + " " + unit + " at " + n(p.sine->frequency_hz) + " Hz, phase " +
                    n(p.sine->phase_rad) + " rad");
      if (p.noise) q.push_back("noise σ " + n(p.noise->std) + " " + unit + " below " + n(p.noise->bandwidth_hz) + " Hz");
      std::string text;
      for (const std::string& x : q) text += (text.empty() ? "" : " + ") + x;
      return text.empty() ? std::string("none") : text;
    };
    parts.push_back("disturbance force " + profile(plant.disturbance->force_N, "N") + ", torque " +
                    profile(plant.disturbance->torque_Nm, "N·m"));
  }
  if (plant.actuator)
    parts.push_back("actuator limits τ_max " + n(plant.actuator->max_torque_Nm) + " N·m" +
                    (plant.actuator->no_load_speed_radps
                         ? ", no-load speed " + n(*plant.actuator->no_load_speed_radps) + " rad/s"
                         : std::string()));
  if (plant.sensing) {
    const SensingParams& s = *plant.sensing;
    std::string text = "sensing noise σ x " + n(s.noise_x_m) + " m, y " + n(s.noise_y_m) + " m, θ " +
                       n(s.noise_theta_rad) + " rad, v " + n(s.noise_v_mps) + " m/s, ω " + n(s.noise_omega_radps) +
                       " rad/s";
    if (s.encoder_counts_per_rev) text += ", encoders " + n(*s.encoder_counts_per_rev) + " counts/rev";
    text += ", delay " + n(s.delay_s) + " s";
    parts.push_back(text);
  }
  for (const EffectSpec& e : plant.effects) {
    std::string text = e.type->title;
    for (std::size_t i = 0; i < e.values.size(); ++i) {
      const NumberField& f = e.type->fields[i];
      text += (i == 0 ? " " : ", ") + f.label + " " + n(e.values[i]) + (f.unit.empty() || f.unit == "-" ? "" : " " + f.unit);
    }
    parts.push_back(text);
  }
  if (parts.empty()) return {};
  std::string text;
  for (const std::string& x : parts) text += x + "; ";
  return text + "seed " + std::to_string(plant.seed);
}

}  // namespace wmr
