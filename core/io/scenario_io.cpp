#include "io/scenario_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "io/json_reader.hpp"
#include "scenario/parameter_paths.hpp"
#include "io/recorded_csv.hpp"
#include "common/value_check.hpp"

namespace wmr {

namespace {

// The largest whole seed below kMaxSeed (2^53 − 1: a double holds it exactly).
constexpr std::uint64_t kHighestSeed = static_cast<std::uint64_t>(kMaxSeed) - 1;

// The fractional orders' keys are their parameter names.
const std::string kLambdaKey(kParameters[ControllerParams::kLambda].name);
const std::string kMuKey(kParameters[ControllerParams::kMu].name);

/// A path's points from the scenario file: [[x, y], …] or [[t, x, y], …] (the numbers' ranges are
/// TrajectorySpec::validate()'s).
std::vector<PathPoint> readPoints(const nlohmann::json& value, const std::string& path, bool samples) {
  const char* shape = samples ? "[t, x, y]" : "[x, y]";
  if (!value.is_array())
    throwInvalid(path, std::string("an array of ") + (samples ? "samples " : "points ") + shape, describeJson(value));
  std::vector<PathPoint> points;
  points.reserve(value.size());
  const std::size_t width = samples ? 3 : 2;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const nlohmann::json& item = value[i];
    const bool numbers = item.is_array() && item.size() == width &&
                         std::all_of(item.begin(), item.end(), [](const nlohmann::json& v) { return v.is_number(); });
    if (!numbers)
      throwInvalid(path + "[" + std::to_string(i) + "]", std::string(shape) + " (" + std::to_string(width) + " numbers)",
                   describeJson(item));
    PathPoint p;
    if (samples) p.t = item[0].get<double>();
    p.x = item[width - 2].get<double>();
    p.y = item[width - 1].get<double>();
    points.push_back(p);
  }
  return points;
}

TrajectorySpec readTrajectory(JsonObjectReader r, const Registry& registry, const std::filesystem::path& base_dir) {
  const std::string type = r.string("type");
  TrajectorySpec spec = TrajectorySpec::defaults(registry.trajectory(type, r.pathOf("type")));
  for (std::size_t i = 0; i < spec.values.size(); ++i) spec.values[i] = r.number(spec.type->fields[i].key);
  if (spec.type->points != PathPoints::None) {
    const std::string key = spec.pointsKey();
    const bool samples = spec.type->points == PathPoints::Samples;
    const nlohmann::json* inline_points = r.optionalValue(key);
    const auto file = samples ? r.optionalString("file") : std::nullopt;
    if (inline_points && file)
      throwInvalid(r.pathOf("file"), "either samples or a file, not both", "both");
    if (file) {
      spec.points = readRecordedCsv(base_dir / *file, r.pathOf("file") + ": " + *file);
    } else if (inline_points) {
      spec.points = readPoints(*inline_points, r.pathOf(key), samples);
    } else {
      throwInvalid(r.pathOf(key),
                   samples ? "the samples [[t, x, y], …] or a CSV file (trajectory.file)" : "the waypoints [[x, y], …]",
                   "none");
    }
  }
  r.finish();
  // A user's path is fitted here, so that a path no spline can follow (a reversal, a stop) is
  // refused with the file, not at its first run; its runs reuse this fit (TrajectorySpec::shared).
  if (spec.type->points != PathPoints::None) (void)spec.shared();
  return spec;
}

nlohmann::json trajectoryJson(const TrajectorySpec& spec) {
  nlohmann::json j = {{"type", spec.typeName()}};
  for (std::size_t i = 0; i < spec.values.size(); ++i) j[spec.type->fields[i].key] = spec.values[i];
  if (spec.type->points != PathPoints::None) {
    nlohmann::json points = nlohmann::json::array();
    for (const PathPoint& p : spec.points)
      points.push_back(spec.type->points == PathPoints::Samples ? nlohmann::json{p.t, p.x, p.y} : nlohmann::json{p.x, p.y});
    j[spec.pointsKey()] = std::move(points);
  }
  return j;
}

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

// docs/model.md §10: every part is optional and on when present; a key left out takes its default
// (for plant.robot: the nominal robot's value).
PlantSettings readPlant(JsonObjectReader r, const RobotParams& nominal) {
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
  j["seed"] = p.seed;
  return j;
}

Distribution readDistribution(JsonObjectReader& r) {
  Distribution d;
  const int kinds = int(r.has("uniform")) + int(r.has("relative")) + int(r.has("normal"));
  if (kinds != 1)
    throwInvalid(r.path(), "exactly one of \"uniform\": [lower, upper], \"relative\": fraction or \"normal\": sigma",
                 std::to_string(kinds) + " of them");
  if (const nlohmann::json* range = r.optionalValue("uniform")) {
    d.kind = Distribution::Kind::Uniform;
    if (!range->is_array() || range->size() != 2 || !(*range)[0].is_number() || !(*range)[1].is_number())
      throwInvalid(r.pathOf("uniform"), "[lower, upper], two numbers", describeJson(*range));
    d.lower = (*range)[0].get<double>();
    d.upper = (*range)[1].get<double>();
  } else if (const auto fraction = r.optionalNumber("relative")) {
    d.kind = Distribution::Kind::Relative;
    d.fraction = *fraction;
  } else {
    d.kind = Distribution::Kind::Normal;
    d.sigma = r.number("normal");
    d.mean = r.optionalNumber("mean");
    d.lower = r.optionalNumber("lower");
    d.upper = r.optionalNumber("upper");
  }
  return d;
}

// docs/model.md §11.
UncertaintySettings readUncertainty(JsonObjectReader r) {
  UncertaintySettings u;
  if (const auto samples = r.optionalWholeNumber("samples", 1, kMaxSamples, "a whole number 1 … " + std::to_string(kMaxSamples)))
    u.samples = static_cast<std::size_t>(*samples);
  if (const auto seed = r.optionalWholeNumber("seed", 0, kHighestSeed, "a whole number 0 … 2^53")) u.seed = *seed;
  if (const auto sampling = r.optionalString("sampling")) u.sampling = parseSamplingMethod(*sampling, r.pathOf("sampling"));
  const nlohmann::json* list = r.optionalValue("parameters");
  if (!list) throwInvalid(r.pathOf("parameters"), "a list of {\"key\": …, and a distribution}", "none");
  if (!list->is_array()) throwInvalid(r.pathOf("parameters"), "a list", describeJson(*list));
  for (std::size_t i = 0; i < list->size(); ++i) {
    JsonObjectReader p((*list)[i], r.pathOf("parameters") + "[" + std::to_string(i) + "]");
    UncertainParameter parameter;
    parameter.key = p.string("key");
    parameter.distribution = readDistribution(p);
    p.finish();
    u.parameters.push_back(std::move(parameter));
  }
  r.finish();
  return u;
}

}  // namespace

nlohmann::json uncertaintyJson(const UncertaintySettings& u) {
  nlohmann::json list = nlohmann::json::array();
  for (const UncertainParameter& p : u.parameters) {
    nlohmann::json j = {{"key", p.key}};
    const Distribution& d = p.distribution;
    switch (d.kind) {
      case Distribution::Kind::Uniform: j["uniform"] = {*d.lower, *d.upper}; break;
      case Distribution::Kind::Relative: j["relative"] = d.fraction; break;
      case Distribution::Kind::Normal:
        j["normal"] = d.sigma;
        if (d.mean) j["mean"] = *d.mean;
        if (d.lower) j["lower"] = *d.lower;
        if (d.upper) j["upper"] = *d.upper;
        break;
    }
    list.push_back(std::move(j));
  }
  return {{"samples", u.samples}, {"seed", u.seed}, {"sampling", samplingName(u.sampling)}, {"parameters", list}};
}

UncertaintySettings uncertaintyFromJson(const nlohmann::json& json) {
  UncertaintySettings u = readUncertainty(JsonObjectReader(json, "uncertainty"));
  u.validate();
  return u;
}

const std::vector<std::string>& uncertainRoots() {
  static const std::vector<std::string> roots = {"robot", "plant", "trajectory", "initial"};
  return roots;
}

std::optional<double> scenarioNumberAt(const nlohmann::json& scenario, const std::string& key) {
  const nlohmann::json* node = &scenario;
  std::size_t start = 0;
  while (start <= key.size()) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || !node->contains(part)) {
      // plant.robot.KEY left out is the nominal robot's (docs/model.md §10).
      if (key.rfind("plant.robot.", 0) == 0) return scenarioNumberAt(scenario, key.substr(6));
      return std::nullopt;
    }
    node = &(*node)[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (!node->is_number()) return std::nullopt;
  return node->get<double>();
}

void setScenarioNumber(nlohmann::json& scenario, const std::string& key, double value) {
  nlohmann::json* node = &scenario;
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; start = dot + 1, dot = key.find('.', start)) {
    nlohmann::json& child = (*node)[key.substr(start, dot - start)];
    if (child.is_null()) child = nlohmann::json::object();  // plant.robot when the plant has none
    node = &child;
  }
  (*node)[key.substr(start)] = value;
}

std::vector<std::string> uncertainKeys(const Scenario& scenario) { return sampledKeys(scenario); }

namespace {

/// What a key that names no number of the scenario names instead, for its message: "a number
/// this scenario sets (trajectory.points is a list, not sampled; the numbers of trajectory: …)".
std::string noNumberAt(const nlohmann::json& scenario, const std::string& key) {
  const auto numbers = [](const nlohmann::json& object, const std::string& path) {
    std::string list;
    for (auto it = object.begin(); it != object.end(); ++it)
      if (it.value().is_number() && path + "." + it.key() != "plant.seed") list += (list.empty() ? "" : ", ") + it.key();
    return list.empty() ? path + " has no numbers of its own" : "the numbers of " + path + ": " + list;
  };
  const std::string prefix = "a number this scenario sets (";
  const nlohmann::json* node = &scenario;
  std::string path;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const std::string bare = part.substr(0, part.find('['));
    const std::string here = path.empty() ? bare : path + "." + bare;
    if (!node->is_object())
      return prefix + path + (node->is_number() ? " is a number, with nothing inside it)" : " is not an object)");
    if (!node->contains(bare)) {
      // A plant's parts (docs/model.md §10), which a scenario may leave out.
      static const std::vector<std::string> parts = {"robot", "friction", "disturbance", "actuator", "sensing"};
      if (here == "plant" || (path == "plant" && std::find(parts.begin(), parts.end(), bare) != parts.end()))
        return prefix + "it has no " + here + ": add it first, with --plant or --set " + here + ".KEY=VALUE)";
      if (path == "plant") return prefix + "a plant has no " + bare + "; its parts: robot, friction, disturbance, actuator, sensing)";
      return prefix + path + " has no " + bare + "; " + numbers(*node, path) + ")";
    }
    const nlohmann::json& child = (*node)[bare];
    if (child.is_array() || bare != part)
      return prefix + here + " is a list, not sampled; " + numbers(*node, path) + ")";
    if (dot == std::string::npos) {
      if (child.is_object()) return prefix + here + " is an object; " + numbers(child, here) + ")";
      return prefix + here + " is not a number)";
    }
    node = &child;
    path = here;
    start = dot + 1;
  }
}

}  // namespace

void checkUncertainKeys(const Scenario& scenario, const UncertaintySettings& uncertainty) {
  std::optional<nlohmann::json> as_file;  // only for a message
  for (const UncertainParameter& p : uncertainty.parameters) {
    const std::string path = "uncertainty.parameters." + p.key;
    const std::string root = p.key.substr(0, p.key.find('.'));
    if (std::find(uncertainRoots().begin(), uncertainRoots().end(), root) == uncertainRoots().end())
      throwInvalid(path, "a number under robot, plant, trajectory or initial (the timing and the gains are not sampled)",
                   "'" + p.key + "'");
    if (p.key == "plant.seed")
      throwInvalid(path, "a physical quantity (each sample draws its own noise seed)", "'plant.seed'");
    const std::optional<ScenarioParameter> parameter = findParameter(scenario, p.key);
    if (parameter && parameter->info.sampled) continue;
    if (!as_file) as_file = scenarioToJson(scenario);
    throwInvalid(path, noNumberAt(*as_file, p.key), "'" + p.key + "'");
  }
}

Scenario scenarioFromJson(const nlohmann::json& json, const Registry& registry, const std::filesystem::path& base_dir) {
  JsonObjectReader top(json, "");
  Scenario s;
  s.name = top.string("name");
  s.description = top.optionalString("description").value_or("");

  {
    JsonObjectReader r = top.object("robot");
    s.robot.mass_kg = r.number("mass_kg");
    s.robot.inertia_c_kgm2 = r.number("inertia_c_kgm2");
    s.robot.half_track_m = r.number("half_track_m");
    s.robot.wheel_radius_m = r.number("wheel_radius_m");
    s.robot.com_offset_m = r.number("com_offset_m");
    r.finish();
  }
  if (auto plant = top.optionalObject("plant")) s.plant = readPlant(*plant, s.robot);
  s.trajectory = readTrajectory(top.object("trajectory"), registry, base_dir);
  {
    JsonObjectReader r = top.object("initial");
    s.initial.x_m = r.number("x_m");
    s.initial.y_m = r.number("y_m");
    s.initial.theta_rad = r.number("theta_rad");
    s.initial.v_mps = r.number("v_mps");
    s.initial.omega_radps = r.number("omega_radps");
    r.finish();
  }
  {
    JsonObjectReader r = top.object("simulation");
    SimulationSettings& sim = s.simulation;
    sim.duration_s = r.number("duration_s");
    sim.sample_period_s = r.number("sample_period_s");
    sim.integrator = parseIntegrator(r.string("integrator"), r.pathOf("integrator"));
    sim.step_s = r.optionalNumber("step_s").value_or(kDefaultStep);
    sim.tolerance.rel = r.optionalNumber("rel_tol").value_or(sim.tolerance.rel);
    sim.tolerance.abs = r.optionalNumber("abs_tol").value_or(sim.tolerance.abs);
    if (auto d = r.optionalObject("divergence")) {
      DivergenceLimits& lim = sim.limits;
      lim.max_position_error_m = d->optionalNumber("max_position_error_m").value_or(lim.max_position_error_m);
      lim.max_speed_mps = d->optionalNumber("max_speed_mps").value_or(lim.max_speed_mps);
      lim.max_yaw_rate_radps = d->optionalNumber("max_yaw_rate_radps").value_or(lim.max_yaw_rate_radps);
      d->finish();
    }
    r.finish();
  }
  {
    JsonObjectReader r = top.object("controller");
    s.controller = registry.controller(r.string("name"), r.pathOf("name"));
    JsonObjectReader g = r.object("gains");
    for (std::size_t i = 0; i < Gains::kCount; ++i) s.gains[i] = g.number(std::string(kParameters[i].name));
    g.finish();
    if (auto f = r.optionalObject("fractional")) {
      s.fractional.lambda = f->optionalNumber(kLambdaKey).value_or(s.fractional.lambda);
      s.fractional.mu = f->optionalNumber(kMuKey).value_or(s.fractional.mu);
      if (const auto memory = f->optionalNumber("memory"))
        s.fractional.memory = FractionalParams::memoryFrom(*memory, f->pathOf("memory"));
      f->finish();
    }
    r.finish();
  }
  const auto channels = [&](const std::string& key) -> std::optional<ChannelValues> {
    auto r = top.optionalObject(key);
    if (!r) return std::nullopt;
    ChannelValues v;
    v.x = r->number("x");
    v.y = r->number("y");
    v.theta = r->number("theta");
    r->finish();
    return v;
  };
  s.paper_mse = channels("paper_mse");
  s.target_mse = channels("target_mse");
  if (auto u = top.optionalObject("uncertainty")) s.uncertainty = readUncertainty(*u);
  top.finish();
  s.validate();
  if (s.uncertainty) checkUncertainKeys(s, *s.uncertainty);
  return s;
}

nlohmann::json gainsToJson(const Gains& gains) {
  nlohmann::json j;
  for (std::size_t i = 0; i < Gains::kCount; ++i) j[std::string(kParameters[i].name)] = gains[i];
  return j;
}

nlohmann::json scenarioToJson(const Scenario& s) {
  nlohmann::json j;
  j["name"] = s.name;
  if (!s.description.empty()) j["description"] = s.description;
  j["robot"] = robotJson(s.robot);
  if (s.plant.any()) j["plant"] = plantJson(s.plant);
  j["trajectory"] = trajectoryJson(s.trajectory);
  j["initial"] = {{"x_m", s.initial.x_m},
                  {"y_m", s.initial.y_m},
                  {"theta_rad", s.initial.theta_rad},
                  {"v_mps", s.initial.v_mps},
                  {"omega_radps", s.initial.omega_radps}};
  const SimulationSettings& sim = s.simulation;
  j["simulation"] = {{"duration_s", sim.duration_s},
                     {"sample_period_s", sim.sample_period_s},
                     {"integrator", integratorName(sim.integrator)},
                     {"step_s", sim.step_s},
                     {"rel_tol", sim.tolerance.rel},
                     {"abs_tol", sim.tolerance.abs},
                     {"divergence",
                      {{"max_position_error_m", sim.limits.max_position_error_m},
                       {"max_speed_mps", sim.limits.max_speed_mps},
                       {"max_yaw_rate_radps", sim.limits.max_yaw_rate_radps}}}};
  j["controller"] = {{"name", s.controllerName()}, {"gains", gainsToJson(s.gains)}};
  if (s.controller->fractional || !(s.fractional == FractionalParams{}))
    j["controller"]["fractional"] = {
        {kLambdaKey, s.fractional.lambda}, {kMuKey, s.fractional.mu}, {"memory", s.fractional.memory}};
  if (s.paper_mse) j["paper_mse"] = {{"x", s.paper_mse->x}, {"y", s.paper_mse->y}, {"theta", s.paper_mse->theta}};
  if (s.target_mse)
    j["target_mse"] = {{"x", s.target_mse->x}, {"y", s.target_mse->y}, {"theta", s.target_mse->theta}};
  if (s.uncertainty) j["uncertainty"] = uncertaintyJson(*s.uncertainty);
  return j;
}

namespace {

/// A report.json of this program (`{ program, version, cases }`, no `kind`): each case holds the
/// scenario it ran, with the gains as run.
bool isReport(const nlohmann::json& json) {
  return json.is_object() && json.contains("cases") && !json.contains("name") && json.contains("program");
}

std::vector<Scenario> scenariosOfReport(const nlohmann::json& json, const Registry& registry,
                                        const std::filesystem::path& base_dir) {
  if (const auto kind = json.find("kind"); kind != json.end())
    throwInvalid("kind", "a scenario or a report.json (whose cases re-run; a " +
                             (kind->is_string() ? kind->get<std::string>() : std::string("study")) +
                             " file's cases are in the report.json beside it)",
                 kind->is_string() ? "'" + shortened(kind->get<std::string>(), 40) + "'" : kind->dump());
  const nlohmann::json& cases = json["cases"];
  if (!cases.is_array() || cases.empty()) throwInvalid("cases", "a list of a report's cases, at least one", cases.dump().substr(0, 40));
  std::vector<Scenario> out;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string at = "cases[" + std::to_string(i) + "]";
    const nlohmann::json& c = cases[i];
    if (!c.is_object() || !c.contains("scenario") || !c["scenario"].is_object())
      throwInvalid(at + ".scenario", "the scenario the case ran, as a report writes it", "none");
    Scenario scenario;
    try {
      scenario = scenarioFromJson(c["scenario"], registry, base_dir);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(at + ".scenario." + e.what());
    }
    // The gains are written twice, at the case and in its scenario: an edit of one alone is
    // refused, not overruled in silence.
    if (c.contains("gains") && c["gains"] != gainsToJson(scenario.gains))
      throwInvalid(at + ".gains", "the gains of " + at + ".scenario.controller.gains (" + gainsToJson(scenario.gains).dump() +
                                      "; edit both, or only the scenario's and remove these)",
                   shortened(c["gains"].dump(), 120));
    out.push_back(std::move(scenario));
  }
  return out;
}

}  // namespace

std::vector<Scenario> loadScenarioSource(const std::filesystem::path& file, const Registry& registry) {
  const std::string name = shortened(file.string());
  const nlohmann::json json = readJsonFile(file, "scenario");
  try {
    if (isReport(json)) return scenariosOfReport(json, registry, file.parent_path());
    return {scenarioFromJson(json, registry, file.parent_path())};
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": " + e.what());
  }
}

Scenario loadScenarioFile(const std::filesystem::path& file, const Registry& registry) {
  std::vector<Scenario> all = loadScenarioSource(file, registry);
  if (all.size() != 1) {
    std::string names;
    for (const Scenario& s : all) names += (names.empty() ? "" : ", ") + s.name;
    throw std::invalid_argument(shortened(file.string()) + ": expected one scenario, got a report of " +
                                std::to_string(all.size()) + " cases (" + shortened(names, 80) +
                                "; a headless --scenario runs them all)");
  }
  return std::move(all.front());
}

namespace {

constexpr std::size_t kMaxSettingDepth = 8;

bool isKey(const std::string& key) {
  if (key.empty() || key.size() > 64) return false;
  for (const char c : key)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

ScenarioSetting parseScenarioSetting(const std::string& text) {
  const auto refuse = [&](const std::string& why) {
    throwInvalid("--set", "KEY.PATH=VALUE (e.g. robot.mass_kg=0.8): " + why,
                 "'" + (text.size() > 80 ? text.substr(0, 80) + "…" : text) + "'");
  };
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) refuse("no '='");
  ScenarioSetting setting;
  setting.text = text;
  const std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = path.find('.', begin);
    const std::string key = path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (!isKey(key)) refuse("each key of KEY.PATH is letters, digits and '_'");
    setting.path.push_back(key);
    if (setting.path.size() > kMaxSettingDepth) refuse("at most " + std::to_string(kMaxSettingDepth) + " levels");
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  if (value.empty()) refuse("an empty VALUE");
  // A number is checked as typed first: JSON would read 1e-400 as 0 without a word.
  if (looksDecimal(value)) (void)parseDecimal("--set " + path, value);
  try {
    setting.value = parseJsonText(value);
    return setting;
  } catch (const std::invalid_argument& e) {
    const char first = value.front();
    if (first == '{' || first == '[' || first == '"')  // meant as JSON: say where it is wrong
      throw std::invalid_argument("--set " + path + ": the VALUE is " + e.what());
    if (std::isdigit(static_cast<unsigned char>(first)) || first == '-' || first == '+' || first == '.') {
      // A number JSON does not spell (.5, +0.5, 5.) is still a number, as --gains takes it.
      setting.value = parseDecimal("--set " + path, value);
      return setting;
    }
    setting.value = value;  // a bare word: rk45, fopid, a name
    return setting;
  }
}

namespace {

/// A flag whose argument is a built-in object by name, "none" of it, or a JSON file holding one.
ScenarioSetting builtinOrFile(const std::string& key, const std::string& flag, const std::string& name_or_file,
                              const char* builtin_json, const std::string& none_name) {
  ScenarioSetting setting;
  setting.path = {key};
  setting.text = name_or_file;
  setting.flag = flag;
  if (name_or_file == "realistic") {
    setting.value = parseJsonText(builtin_json);
  } else if (name_or_file == none_name) {
    setting.value = nullptr;
  } else {
    const char* article = std::string("aeiou").find(key.front()) != std::string::npos ? "an " : "a ";
    const std::string expected = "realistic, " + none_name + " or a JSON file holding " + article + key + " object";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(name_or_file, ec)) throwInvalid(flag, expected, "'" + name_or_file + "'");
    try {
      setting.value = readJsonFile(name_or_file, key);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(flag + ": " + e.what());
    }
    if (!setting.value.is_object())
      throwInvalid(flag + " " + name_or_file, "a JSON object (the scenario's \"" + key + "\")", describeJson(setting.value));
  }
  return setting;
}

}  // namespace

ScenarioSetting plantSetting(const std::string& name_or_file) {
  return builtinOrFile("plant", "--plant", name_or_file, realisticPlantJson(), "ideal");
}

ScenarioSetting uncertaintySetting(const std::string& name_or_file) {
  return builtinOrFile("uncertainty", "--uncertainty", name_or_file, realisticUncertaintyJson(), "none");
}

ScenarioSetting uncertainParametersSetting(const std::vector<std::string>& items) {
  ScenarioSetting setting;
  setting.path = {"uncertainty", "parameters"};
  setting.flag = "--uncertain";
  setting.value = nlohmann::json::array();
  for (const std::string& item : items) {
    setting.text += (setting.text.empty() ? "" : " --uncertain ") + item;
    const std::size_t eq = item.find('=');
    const std::string expected = "KEY=relative:F, KEY=uniform:LO:HI or KEY=normal:SIGMA[:LO:HI]";
    if (eq == std::string::npos || eq == 0) throwInvalid("--uncertain", expected, "'" + item + "'");
    nlohmann::json p = {{"key", item.substr(0, eq)}};
    std::vector<std::string> parts;  // empty fields kept: normal:0.02:-0.05: has no upper bound
    const std::string rest = item.substr(eq + 1);
    for (std::size_t start = 0;;) {
      const std::size_t colon = rest.find(':', start);
      parts.push_back(rest.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
    const auto number = [&](const std::string& text) {
      if (!looksDecimal(text)) throwInvalid("--uncertain " + item, "numbers in " + expected, "'" + text + "'");
      return parseDecimal("--uncertain " + item, text);
    };
    if (parts.size() == 2 && parts[0] == "relative") {
      p["relative"] = number(parts[1]);
    } else if (parts.size() == 3 && parts[0] == "uniform") {
      p["uniform"] = {number(parts[1]), number(parts[2])};
    } else if ((parts.size() == 2 || parts.size() == 4) && parts[0] == "normal") {
      p["normal"] = number(parts[1]);
      if (parts.size() == 4) {
        if (!parts[2].empty()) p["lower"] = number(parts[2]);
        if (!parts[3].empty()) p["upper"] = number(parts[3]);
      }
    } else {
      throwInvalid("--uncertain", expected, "'" + item + "'");
    }
    setting.value.push_back(std::move(p));
  }
  return setting;
}

Scenario applyScenarioSettings(const Scenario& scenario, const std::vector<ScenarioSetting>& settings,
                               const Registry& registry) {
  if (settings.empty()) return scenario;
  nlohmann::json j = scenarioToJson(scenario);
  for (const ScenarioSetting& setting : settings) {
    nlohmann::json* node = &j;
    std::string where;
    for (std::size_t i = 0; i + 1 < setting.path.size(); ++i) {
      where += (where.empty() ? "" : ".") + setting.path[i];
      nlohmann::json& child = (*node)[setting.path[i]];
      if (child.is_null()) child = nlohmann::json::object();  // a new object: the reader judges its key
      if (!child.is_object())
        throw std::invalid_argument(setting.flag + " " + setting.text + ": " + where + " is " + describeJson(child) +
                                    ", not an object with keys");
      node = &child;
    }
    // A recorded path's file replaces its samples (the scenario holds them inline), and back.
    if (setting.path.size() == 2 && setting.path[0] == "trajectory" &&
        (setting.path[1] == "file" || setting.path[1] == "samples") && j["trajectory"].is_object())
      j["trajectory"].erase(setting.path[1] == "file" ? "samples" : "file");
    if (setting.value.is_null())
      node->erase(setting.path.back());  // null removes a key: an optional one takes its default
    else
      (*node)[setting.path.back()] = setting.value;
  }
  try {
    return scenarioFromJson(j, registry);
  } catch (const std::invalid_argument& e) {
    // Name the setting behind the error: the last one on the key path the reader names (or above
    // or below it); all of them if none is.
    const std::string message = e.what();
    const std::string key = message.substr(0, message.find(':'));
    const auto related = [&](const ScenarioSetting& setting) {
      std::string dotted;  // KEY.PATH
      for (const std::string& part : setting.path) dotted += (dotted.empty() ? "" : ".") + part;
      const auto under = [](const std::string& a, const std::string& b) {
        return a == b || (a.size() > b.size() && a.compare(0, b.size(), b) == 0 && (a[b.size()] == '.' || a[b.size()] == '['));
      };
      return under(key, dotted) || under(dotted, key);
    };
    std::string named;
    for (auto it = settings.rbegin(); it != settings.rend() && named.empty(); ++it)
      if (related(*it)) named = it->flag + " " + it->text;
    if (named.empty())
      for (const ScenarioSetting& setting : settings) named += (named.empty() ? "" : ", ") + setting.flag + " " + setting.text;
    throw std::invalid_argument(named + ": " + message);
  }
}

}  // namespace wmr
