#include "io/plant_io.hpp"

#include <cstdint>

#include "common/random.hpp"

namespace wmr {

namespace {

DisturbanceProfile readProfile(JsonObjectReader r) {
  DisturbanceProfile p;
  p.constant = r.optionalNumber("constant").value_or(0.0);
  if (auto step = r.optionalObject("step")) {
    p.step = DisturbanceProfile::Step{step->number("at_s"), step->number("value")};
    step->finish();
  }
  if (auto sine = r.optionalObject("sine")) {
    p.sine = DisturbanceProfile::Sine{sine->number("amplitude"), sine->number("frequency_hz"),
                                      sine->optionalNumber("phase_rad").value_or(0.0)};
    sine->finish();
  }
  if (auto noise = r.optionalObject("noise")) {
    DisturbanceProfile::Noise n;
    n.std = noise->number("std");
    n.bandwidth_hz = noise->optionalNumber("bandwidth_hz").value_or(n.bandwidth_hz);
    p.noise = n;
    noise->finish();
  }
  r.finish();
  return p;
}

nlohmann::json profileJson(const DisturbanceProfile& p) {
  nlohmann::json j = nlohmann::json::object();
  if (p.constant != 0.0) j["constant"] = p.constant;
  if (p.step) j["step"] = {{"at_s", p.step->at_s}, {"value", p.step->value}};
  if (p.sine)
    j["sine"] = {{"amplitude", p.sine->amplitude}, {"frequency_hz", p.sine->frequency_hz}, {"phase_rad", p.sine->phase_rad}};
  if (p.noise) j["noise"] = {{"std", p.noise->std}, {"bandwidth_hz", p.noise->bandwidth_hz}};
  return j;
}

}  // namespace

// docs/model.md §10: every part is optional and on when present; a key left out takes its default
// (for plant.robot: the nominal robot's value).
PlantSettings readPlant(JsonObjectReader r, const RobotParams& nominal, const Registry& registry) {
  PlantSettings p;
  if (auto robot = r.optionalObject("robot")) {
    RobotParams q = nominal;
    q.mass_kg = robot->optionalNumber("mass_kg").value_or(q.mass_kg);
    q.inertia_c_kgm2 = robot->optionalNumber("inertia_c_kgm2").value_or(q.inertia_c_kgm2);
    q.half_track_m = robot->optionalNumber("half_track_m").value_or(q.half_track_m);
    q.wheel_radius_m = robot->optionalNumber("wheel_radius_m").value_or(q.wheel_radius_m);
    q.com_offset_m = robot->optionalNumber("com_offset_m").value_or(q.com_offset_m);
    robot->finish();
    p.robot = q;
  }
  if (auto f = r.optionalObject("friction")) {
    FrictionParams fp;
    fp.viscous_Nms = f->optionalNumber("viscous_Nms").value_or(fp.viscous_Nms);
    fp.coulomb_Nm = f->optionalNumber("coulomb_Nm").value_or(fp.coulomb_Nm);
    fp.smoothing_radps = f->optionalNumber("smoothing_radps").value_or(fp.smoothing_radps);
    f->finish();
    p.friction = fp;
  }
  if (auto d = r.optionalObject("disturbance")) {
    DisturbanceParams dp;
    if (auto force = d->optionalObject("force_N")) dp.force_N = readProfile(*force);
    if (auto torque = d->optionalObject("torque_Nm")) dp.torque_Nm = readProfile(*torque);
    d->finish();
    p.disturbance = dp;
  }
  if (auto a = r.optionalObject("actuator")) {
    ActuatorLimits al;
    al.max_torque_Nm = a->number("max_torque_Nm");
    al.no_load_speed_radps = a->optionalNumber("no_load_speed_radps");
    a->finish();
    p.actuator = al;
  }
  if (auto sn = r.optionalObject("sensing")) {
    SensingParams sp;
    if (auto noise = sn->optionalObject("noise")) {
      sp.noise_x_m = noise->optionalNumber("x_m").value_or(0.0);
      sp.noise_y_m = noise->optionalNumber("y_m").value_or(0.0);
      sp.noise_theta_rad = noise->optionalNumber("theta_rad").value_or(0.0);
      sp.noise_v_mps = noise->optionalNumber("v_mps").value_or(0.0);
      sp.noise_omega_radps = noise->optionalNumber("omega_radps").value_or(0.0);
      noise->finish();
    }
    sp.encoder_counts_per_rev = sn->optionalNumber("encoder_counts_per_rev");
    sp.delay_s = sn->optionalNumber("delay_s").value_or(0.0);
    sn->finish();
    p.sensing = sp;
  }
  for (const std::shared_ptr<const PlantEffectType>& type : registry.plantEffects())
    if (auto e = r.optionalObject(type->name)) {
      EffectSpec spec = EffectSpec::defaults(type);
      for (std::size_t i = 0; i < spec.values.size(); ++i)
        spec.values[i] = e->optionalNumber(type->fields[i].key).value_or(spec.values[i]);
      e->finish();
      p.effects.push_back(std::move(spec));
    }
  if (const auto seed = r.optionalWholeNumber("seed", 0, kHighestSeed, "a whole number 0 … 2^53")) p.seed = *seed;
  r.finish();
  return p;
}

nlohmann::json robotJson(const RobotParams& robot) {
  return {{"mass_kg", robot.mass_kg},
          {"inertia_c_kgm2", robot.inertia_c_kgm2},
          {"half_track_m", robot.half_track_m},
          {"wheel_radius_m", robot.wheel_radius_m},
          {"com_offset_m", robot.com_offset_m}};
}

nlohmann::json plantJson(const PlantSettings& p) {
  nlohmann::json j = nlohmann::json::object();
  if (p.robot) j["robot"] = robotJson(*p.robot);
  if (p.friction)
    j["friction"] = {{"viscous_Nms", p.friction->viscous_Nms},
                     {"coulomb_Nm", p.friction->coulomb_Nm},
                     {"smoothing_radps", p.friction->smoothing_radps}};
  if (p.disturbance)
    j["disturbance"] = {{"force_N", profileJson(p.disturbance->force_N)},
                        {"torque_Nm", profileJson(p.disturbance->torque_Nm)}};
  if (p.actuator) {
    j["actuator"] = {{"max_torque_Nm", p.actuator->max_torque_Nm}};
    if (p.actuator->no_load_speed_radps) j["actuator"]["no_load_speed_radps"] = *p.actuator->no_load_speed_radps;
  }
  if (p.sensing) {
    const SensingParams& sn = *p.sensing;
    j["sensing"] = {{"noise",
                     {{"x_m", sn.noise_x_m},
                      {"y_m", sn.noise_y_m},
                      {"theta_rad", sn.noise_theta_rad},
                      {"v_mps", sn.noise_v_mps},
                      {"omega_radps", sn.noise_omega_radps}}},
                    {"delay_s", sn.delay_s}};
    if (sn.encoder_counts_per_rev) j["sensing"]["encoder_counts_per_rev"] = *sn.encoder_counts_per_rev;
  }
  for (const EffectSpec& e : p.effects) {
    nlohmann::json fields = nlohmann::json::object();
    for (std::size_t i = 0; i < e.values.size(); ++i) fields[e.type->fields[i].key] = e.values[i];
    j[e.name()] = std::move(fields);
  }
  j["seed"] = p.seed;
  return j;
}

}  // namespace wmr
