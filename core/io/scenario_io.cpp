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
#include "io/plant_io.hpp"
#include "io/uncertainty_io.hpp"
#include "scenario/parameter_paths.hpp"
#include "io/recorded_csv.hpp"
#include "common/value_check.hpp"

namespace wmr {

namespace {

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

}  // namespace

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
  if (auto plant = top.optionalObject("plant")) s.plant = readPlant(*plant, s.robot, registry);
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

}  // namespace wmr
