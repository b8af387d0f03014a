#include "scenario/parameter_paths.hpp"

#include <cmath>
#include <limits>

#include "common/demand.hpp"
#include "common/random.hpp"
#include "control/parameters.hpp"

namespace wmr {

bool ValueRange::contains(double value) const {
  if (!std::isfinite(value)) return false;
  if (lower_open ? !(value > lower) : !(value >= lower)) return false;
  if (upper_open ? !(value < upper) : !(value <= upper)) return false;
  return !whole || value == std::floor(value);
}

std::string ValueRange::text() const {
  const std::string kind = whole ? "a whole number" : "a number";
  const bool low = std::isfinite(lower), high = std::isfinite(upper);
  if (low && high) {
    if (!lower_open && !upper_open) return kind + " " + formatNumber(lower) + " … " + formatNumber(upper);
    return kind + " in " + (lower_open ? "(" : "[") + formatNumber(lower) + ", " + formatNumber(upper) +
           (upper_open ? ")" : "]");
  }
  if (low) return kind + (lower_open ? " > " : " >= ") + formatNumber(lower);
  if (high) return kind + (upper_open ? " < " : " <= ") + formatNumber(upper);
  return "a finite number";
}

ValueRange ValueRange::of(ValueRule rule) {
  ValueRange r;
  switch (rule) {
    case ValueRule::Finite: break;
    case ValueRule::NonNegative: r.lower = 0.0, r.lower_open = false; break;
    case ValueRule::Positive: r.lower = 0.0; break;
    case ValueRule::FractionalOrder: r.lower = 0.0, r.upper = 2.0; break;
  }
  return r;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const ValueRange kAny = ValueRange::of(ValueRule::Finite);
const ValueRange kPositive = ValueRange::of(ValueRule::Positive);
const ValueRange kNonNegative = ValueRange::of(ValueRule::NonNegative);
ValueRange wholeRange(double lower, double upper, bool upper_open = false) {
  return ValueRange{lower, upper, false, upper_open, true};
}

/// A parameter held at `member` of the part `part(scenario)` returns (nullptr: absent).
template <typename Part, typename Member>
ScenarioParameter member(ParameterInfo info, std::function<const Part*(const Scenario&)> part,
                         std::function<Part*(Scenario&)> mutable_part, Member Part::*field) {
  ScenarioParameter p;
  p.info = std::move(info);
  p.get = [part, field](const Scenario& s) -> std::optional<double> {
    const Part* q = part(s);
    if (!q) return std::nullopt;
    return static_cast<double>(q->*field);
  };
  const std::string key = p.info.key;
  p.set = [mutable_part, field, key](Scenario& s, double value) {
    Part* q = mutable_part(s);
    WMR_DEMAND(q != nullptr && "a parameter set where the scenario lacks its part");
    q->*field = static_cast<Member>(value);
  };
  return p;
}

ParameterInfo info(std::string key, std::string label, std::string unit, ValueRange range, bool sampled) {
  return ParameterInfo{std::move(key), std::move(label), std::move(unit), range, sampled};
}

void addRobot(std::vector<ScenarioParameter>& out, const std::string& prefix, const std::string& whose, bool plant) {
  struct Field {
    const char* key;
    const char* label;
    const char* unit;
    double RobotParams::*member;
  };
  static const Field fields[] = {{"mass_kg", "mass", "kg", &RobotParams::mass_kg},
                                 {"inertia_c_kgm2", "inertia I_c", "kg·m²", &RobotParams::inertia_c_kgm2},
                                 {"half_track_m", "half axle L", "m", &RobotParams::half_track_m},
                                 {"wheel_radius_m", "wheel radius r", "m", &RobotParams::wheel_radius_m},
                                 {"com_offset_m", "centre-of-mass offset d", "m", &RobotParams::com_offset_m}};
  for (const Field& f : fields) {
    ParameterInfo i = info(prefix + f.key, whose + f.label, f.unit, kPositive, true);
    if (!plant) {
      out.push_back(member<RobotParams>(
          std::move(i), [](const Scenario& s) { return &s.robot; }, [](Scenario& s) { return &s.robot; }, f.member));
      continue;
    }
    // plant.robot.KEY: the nominal robot's where the plant has none; set, a copy of it changed.
    out.push_back(member<RobotParams>(
        std::move(i), [](const Scenario& s) { return s.plant.robot ? &*s.plant.robot : &s.robot; },
        [](Scenario& s) {
          if (!s.plant.robot) s.plant.robot = s.robot;
          return &*s.plant.robot;
        },
        f.member));
  }
}

void addProfile(std::vector<ScenarioParameter>& out, const std::string& channel, const char* unit,
                DisturbanceProfile DisturbanceParams::*which) {
  const std::string k = "plant.disturbance." + channel + ".";
  const std::string label = channel == "force_N" ? "disturbance force " : "disturbance torque ";
  const auto profile = [which](const Scenario& s) -> const DisturbanceProfile* {
    return s.plant.disturbance ? &(*s.plant.disturbance.*which) : nullptr;
  };
  const auto mutable_profile = [which](Scenario& s) -> DisturbanceProfile* {
    return s.plant.disturbance ? &(*s.plant.disturbance.*which) : nullptr;
  };
  out.push_back(member<DisturbanceProfile>(info(k + "constant", label + "constant", unit, kAny, true), profile,
                                           mutable_profile, &DisturbanceProfile::constant));
  // The optional parts, each present only where the profile has it.
  const auto part = [&](auto DisturbanceProfile::*optional, auto... fields) {
    using Part = typename std::remove_reference_t<decltype(std::declval<DisturbanceProfile>().*optional)>::value_type;
    const auto get = [profile, optional](const Scenario& s) -> const Part* {
      const DisturbanceProfile* p = profile(s);
      return p && (p->*optional) ? &*(p->*optional) : nullptr;
    };
    const auto put = [mutable_profile, optional](Scenario& s) -> Part* {
      DisturbanceProfile* p = mutable_profile(s);
      return p && (p->*optional) ? &*(p->*optional) : nullptr;
    };
    (out.push_back(member<Part>(std::move(fields.first), get, put, fields.second)), ...);
  };
  using Step = DisturbanceProfile::Step;
  using Sine = DisturbanceProfile::Sine;
  using Noise = DisturbanceProfile::Noise;
  part(&DisturbanceProfile::step, std::pair{info(k + "step.at_s", label + "step time", "s", kNonNegative, true), &Step::at_s},
       std::pair{info(k + "step.value", label + "step", unit, kAny, true), &Step::value});
  part(&DisturbanceProfile::sine,
       std::pair{info(k + "sine.amplitude", label + "sine amplitude", unit, kAny, true), &Sine::amplitude},
       std::pair{info(k + "sine.frequency_hz", label + "sine frequency", "Hz", kNonNegative, true), &Sine::frequency_hz},
       std::pair{info(k + "sine.phase_rad", label + "sine phase", "rad", kAny, true), &Sine::phase_rad});
  part(&DisturbanceProfile::noise, std::pair{info(k + "noise.std", label + "noise σ", unit, kNonNegative, true), &Noise::std},
       std::pair{info(k + "noise.bandwidth_hz", label + "noise bandwidth", "Hz",
                      ValueRange{0.0, kMaxNoiseBandwidthHz, true, false, false}, true),
                 &Noise::bandwidth_hz});
}

/// An optional<double> member of an optional part, present when both are.
template <typename Part>
ScenarioParameter optionalMember(ParameterInfo i, std::optional<Part> PlantSettings::*part,
                                 std::optional<double> Part::*field) {
  ScenarioParameter p;
  p.info = std::move(i);
  p.get = [part, field](const Scenario& s) -> std::optional<double> {
    const std::optional<Part>& q = s.plant.*part;
    return q ? (*q).*field : std::nullopt;
  };
  p.set = [part, field](Scenario& s, double value) {
    std::optional<Part>& q = s.plant.*part;
    WMR_DEMAND(q && ((*q).*field) && "a parameter set where the scenario lacks it");
    (*q).*field = value;
  };
  return p;
}

template <typename Part, typename Member>
ScenarioParameter plantMember(ParameterInfo i, std::optional<Part> PlantSettings::*part, Member Part::*field) {
  return member<Part>(
      std::move(i), [part](const Scenario& s) { return (s.plant.*part) ? &*(s.plant.*part) : nullptr; },
      [part](Scenario& s) { return (s.plant.*part) ? &*(s.plant.*part) : nullptr; }, field);
}

template <typename Part, typename Member>
ScenarioParameter ofPart(ParameterInfo i, Part Scenario::*part, Member Part::*field) {
  return member<Part>(
      std::move(i), [part](const Scenario& s) { return &(s.*part); }, [part](Scenario& s) { return &(s.*part); }, field);
}

ScenarioParameter channel(ParameterInfo i, std::optional<ChannelValues> Scenario::*part, double ChannelValues::*field) {
  return member<ChannelValues>(
      std::move(i), [part](const Scenario& s) { return (s.*part) ? &*(s.*part) : nullptr; },
      [part](Scenario& s) { return (s.*part) ? &*(s.*part) : nullptr; }, field);
}

}  // namespace

std::vector<ScenarioParameter> scenarioParameters(const Scenario& s) {
  std::vector<ScenarioParameter> all;
  addRobot(all, "robot.", "", false);
  // plant: as plantJson writes its parts (robot, friction, disturbance, actuator, sensing, seed).
  addRobot(all, "plant.robot.", "plant ", true);
  all.push_back(plantMember(info("plant.friction.viscous_Nms", "viscous friction b", "N·m·s/rad", kNonNegative, true),
                            &PlantSettings::friction, &FrictionParams::viscous_Nms));
  all.push_back(plantMember(info("plant.friction.coulomb_Nm", "Coulomb friction c", "N·m", kNonNegative, true),
                            &PlantSettings::friction, &FrictionParams::coulomb_Nm));
  all.push_back(plantMember(info("plant.friction.smoothing_radps", "friction smoothing ε", "rad/s", kPositive, true),
                            &PlantSettings::friction, &FrictionParams::smoothing_radps));
  addProfile(all, "force_N", "N", &DisturbanceParams::force_N);
  addProfile(all, "torque_Nm", "N·m", &DisturbanceParams::torque_Nm);
  all.push_back(plantMember(info("plant.actuator.max_torque_Nm", "stall torque τ_max", "N·m", kPositive, true),
                            &PlantSettings::actuator, &ActuatorLimits::max_torque_Nm));
  all.push_back(optionalMember(info("plant.actuator.no_load_speed_radps", "no-load speed φ̇₀", "rad/s", kPositive, true),
                               &PlantSettings::actuator, &ActuatorLimits::no_load_speed_radps));
  {
    struct Noise {
      const char* key;
      const char* label;
      const char* unit;
      double SensingParams::*member;
    };
    static const Noise noises[] = {{"x_m", "x", "m", &SensingParams::noise_x_m},
                                   {"y_m", "y", "m", &SensingParams::noise_y_m},
                                   {"theta_rad", "θ", "rad", &SensingParams::noise_theta_rad},
                                   {"v_mps", "v", "m/s", &SensingParams::noise_v_mps},
                                   {"omega_radps", "ω", "rad/s", &SensingParams::noise_omega_radps}};
    for (const Noise& n : noises)
      all.push_back(plantMember(info(std::string("plant.sensing.noise.") + n.key, std::string("sensor noise σ ") + n.label,
                                     n.unit, kNonNegative, true),
                                &PlantSettings::sensing, n.member));
  }
  all.push_back(plantMember(info("plant.sensing.delay_s", "sensing delay", "s", kNonNegative, true),
                            &PlantSettings::sensing, &SensingParams::delay_s));
  all.push_back(optionalMember(info("plant.sensing.encoder_counts_per_rev", "encoder counts per revolution", "-",
                                    wholeRange(1.0, kMaxEncoderCounts), true),
                               &PlantSettings::sensing, &SensingParams::encoder_counts_per_rev));
  // The module effects the plant has (model/plant_effect.hpp): their types' fields, by name.
  for (const EffectSpec& e : s.plant.effects)
    for (const NumberField& f : e.type->fields) {
      ScenarioParameter p;
      p.info = info("plant." + e.name() + "." + f.key, e.type->title + " " + f.label, f.unit, ValueRange::of(f.rule), true);
      const std::string name = e.name();
      const std::size_t i = static_cast<std::size_t>(&f - e.type->fields.data());
      p.get = [name, i](const Scenario& x) -> std::optional<double> {
        const EffectSpec* spec = x.plant.effect(name);
        if (!spec) return std::nullopt;
        return spec->values[i];
      };
      p.set = [name, i](Scenario& x, double value) {
        EffectSpec* spec = x.plant.effect(name);
        WMR_DEMAND(spec != nullptr && "a module effect's number set where the plant lacks it");
        spec->values[i] = value;
      };
      all.push_back(std::move(p));
    }
  {
    ScenarioParameter seed;
    seed.info = info("plant.seed", "plant seed", "-", wholeRange(0.0, kMaxSeed, true), false);
    seed.get = [](const Scenario& x) -> std::optional<double> {
      if (!x.plant.any()) return std::nullopt;  // a file writes no plant, so no seed, for the ideal robot
      return static_cast<double>(x.plant.seed);
    };
    seed.set = [](Scenario& x, double value) {
      WMR_DEMAND(x.plant.any() && "plant.seed set on the ideal robot");
      x.plant.seed = static_cast<std::uint64_t>(value);
    };
    all.push_back(std::move(seed));
  }
  // trajectory: its type's fields, by name (a scenario's type is fixed while its numbers change).
  for (const TrajectoryField& f : s.trajectory.type->fields) {
    ScenarioParameter p;
    p.info = info("trajectory." + f.key, "reference " + f.label, f.unit, ValueRange::of(f.rule), true);
    const std::string key = f.key;
    p.get = [key](const Scenario& x) -> std::optional<double> {
      const std::optional<std::size_t> i = x.trajectory.type->fieldIndex(key);
      if (!i) return std::nullopt;
      return x.trajectory.values[*i];
    };
    p.set = [key](Scenario& x, double value) {
      WMR_DEMAND(x.trajectory.type->fieldIndex(key).has_value() && "a trajectory field set on another type");
      x.trajectory.set(key, value);
    };
    all.push_back(std::move(p));
  }
  all.push_back(ofPart(info("initial.x_m", "initial x", "m", kAny, true), &Scenario::initial, &InitialState::x_m));
  all.push_back(ofPart(info("initial.y_m", "initial y", "m", kAny, true), &Scenario::initial, &InitialState::y_m));
  all.push_back(
      ofPart(info("initial.theta_rad", "initial θ", "rad", kAny, true), &Scenario::initial, &InitialState::theta_rad));
  all.push_back(ofPart(info("initial.v_mps", "initial v", "m/s", kAny, true), &Scenario::initial, &InitialState::v_mps));
  all.push_back(ofPart(info("initial.omega_radps", "initial ω", "rad/s", kAny, true), &Scenario::initial,
                       &InitialState::omega_radps));
  all.push_back(ofPart(info("simulation.duration_s", "duration", "s", kPositive, false), &Scenario::simulation,
                       &SimulationSettings::duration_s));
  all.push_back(ofPart(info("simulation.sample_period_s", "sample period T0", "s", kPositive, false),
                       &Scenario::simulation, &SimulationSettings::sample_period_s));
  all.push_back(ofPart(info("simulation.step_s", "integrator step", "s", kPositive, false), &Scenario::simulation,
                       &SimulationSettings::step_s));
  {
    // RK45's floors (1e-13, 1e-15) couple a tolerance to the integrator: Scenario::validate's.
    const auto tolerance = [](const Scenario& x) { return &x.simulation.tolerance; };
    const auto mutable_tolerance = [](Scenario& x) { return &x.simulation.tolerance; };
    all.push_back(member<AdaptiveTolerance>(info("simulation.rel_tol", "relative tolerance", "-", kPositive, false),
                                            tolerance, mutable_tolerance, &AdaptiveTolerance::rel));
    all.push_back(member<AdaptiveTolerance>(info("simulation.abs_tol", "absolute tolerance", "-", kPositive, false),
                                            tolerance, mutable_tolerance, &AdaptiveTolerance::abs));
    const auto limits = [](const Scenario& x) { return &x.simulation.limits; };
    const auto mutable_limits = [](Scenario& x) { return &x.simulation.limits; };
    all.push_back(member<DivergenceLimits>(
        info("simulation.divergence.max_position_error_m", "divergence: position error", "m", kPositive, false), limits,
        mutable_limits, &DivergenceLimits::max_position_error_m));
    all.push_back(member<DivergenceLimits>(info("simulation.divergence.max_speed_mps", "divergence: speed", "m/s",
                                                kPositive, false),
                                           limits, mutable_limits, &DivergenceLimits::max_speed_mps));
    all.push_back(member<DivergenceLimits>(info("simulation.divergence.max_yaw_rate_radps", "divergence: yaw rate",
                                                "rad/s", kPositive, false),
                                           limits, mutable_limits, &DivergenceLimits::max_yaw_rate_radps));
  }
  for (std::size_t g = 0; g < Gains::kCount; ++g) {
    const ParameterSpec& spec = kParameters[g];
    ScenarioParameter p;
    p.info = info("controller.gains." + std::string(spec.name), std::string(spec.label), std::string(spec.unit),
                  ValueRange::of(spec.rule), false);
    p.get = [g](const Scenario& x) -> std::optional<double> { return x.gains[g]; };
    p.set = [g](Scenario& x, double value) { x.gains[g] = value; };
    all.push_back(std::move(p));
  }
  {
    // Where the file writes them: for a controller that reads them, or when they differ from the defaults.
    const auto written = [](const Scenario& x) {
      return x.controller->fractional || !(x.fractional == FractionalParams{});
    };
    for (std::size_t k : {std::size_t{ControllerParams::kLambda}, std::size_t{ControllerParams::kMu}}) {
      const ParameterSpec& spec = kParameters[k];
      ScenarioParameter p;
      p.info = info("controller.fractional." + std::string(spec.name), std::string(spec.label), std::string(spec.unit),
                    ValueRange::of(spec.rule), false);
      const bool lambda = k == ControllerParams::kLambda;
      p.get = [written, lambda](const Scenario& x) -> std::optional<double> {
        if (!written(x)) return std::nullopt;
        return lambda ? x.fractional.lambda : x.fractional.mu;
      };
      p.set = [lambda](Scenario& x, double value) { (lambda ? x.fractional.lambda : x.fractional.mu) = value; };
      all.push_back(std::move(p));
    }
    ScenarioParameter memory;
    memory.info = info("controller.fractional.memory", "FOPID memory", "samples",
                       wholeRange(1.0, static_cast<double>(FractionalParams::kMaxMemory)), false);
    memory.get = [written](const Scenario& x) -> std::optional<double> {
      if (!written(x)) return std::nullopt;
      return static_cast<double>(x.fractional.memory);
    };
    memory.set = [](Scenario& x, double value) { x.fractional.memory = static_cast<std::size_t>(value); };
    all.push_back(std::move(memory));
  }
  for (auto [part, name] : {std::pair{&Scenario::paper_mse, "paper_mse"}, std::pair{&Scenario::target_mse, "target_mse"}}) {
    const ValueRange range = part == &Scenario::paper_mse ? kNonNegative : kPositive;
    const std::string what = part == &Scenario::paper_mse ? "paper's MSE " : "target MSE ";
    all.push_back(channel(info(std::string(name) + ".x", what + "x", "m²", range, false), part, &ChannelValues::x));
    all.push_back(channel(info(std::string(name) + ".y", what + "y", "m²", range, false), part, &ChannelValues::y));
    all.push_back(
        channel(info(std::string(name) + ".theta", what + "θ", "rad²", range, false), part, &ChannelValues::theta));
  }
  std::vector<ScenarioParameter> present;
  present.reserve(all.size());
  for (ScenarioParameter& p : all)
    if (p.get(s)) present.push_back(std::move(p));
  return present;
}

std::optional<ScenarioParameter> findParameter(const Scenario& scenario, std::string_view key) {
  const std::vector<ScenarioParameter> table = scenarioParameters(scenario);
  if (const ScenarioParameter* p = findParameter(table, key)) return *p;
  return std::nullopt;
}

const ScenarioParameter* findParameter(const std::vector<ScenarioParameter>& table, std::string_view key) {
  for (const ScenarioParameter& p : table)
    if (p.info.key == key) return &p;
  return nullptr;
}

std::vector<std::string> sampledKeys(const Scenario& scenario) {
  std::vector<std::string> keys;
  for (const ScenarioParameter& p : scenarioParameters(scenario))
    if (p.info.sampled) keys.push_back(p.info.key);
  return keys;
}

}  // namespace wmr
