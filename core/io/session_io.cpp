#include "io/session_io.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "common/value_check.hpp"

namespace wmr {

namespace {

constexpr const char* kFormat = "wmr-tuner-session";
constexpr int kVersion = 1;

std::size_t paramIndex(const nlohmann::json& value, const std::string& path) {
  if (value.is_string())
    if (const auto i = ControllerParams::indexOf(value.get<std::string>())) return *i;
  throwInvalid(path, "a parameter name (Kp, Ki, Kd, k1, k2, k3, k4, lambda, mu)", describeJson(value));
}

std::size_t count(JsonObjectReader& r, const std::string& key, double min, double max) {
  const double v = r.number(key);
  if (v != std::floor(v) || v < min || v > max)
    throwInvalid(r.pathOf(key), "a whole number in [" + formatNumber(min) + ", " + formatNumber(max) + "]",
                 formatNumber(v));
  return static_cast<std::size_t>(v);
}

const nlohmann::json& array(const nlohmann::json* value, const std::string& path) {
  if (value == nullptr || !value->is_array()) throwInvalid(path, "an array", value ? describeJson(*value) : "nothing");
  return *value;
}

Scenario scenarioAt(const nlohmann::json& json, const std::string& path) {
  try {
    Scenario s = scenarioFromJson(json);
    s.validate();
    return s;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + "." + e.what());
  }
}

}  // namespace

void PsoSettings::usePreset(PsoPreset p) {
  preset = p;
  const PsoOptions o = PsoOptions::preset(p);
  c1 = o.c1;
  c2 = o.c2;
  inertia = o.inertia;
  inertia_end = o.inertia_end;
  constriction = o.constriction;
}

PsoOptions PsoSettings::psoOptions() const {
  PsoOptions o = PsoOptions::preset(preset);
  o.c1 = c1;
  o.c2 = c2;
  o.inertia = inertia;
  o.inertia_end = inertia_end;
  o.constriction = constriction;
  o.stall_iterations = stall_iterations;
  o.particles = particles;
  o.iterations = iterations;
  o.seed = seed;
  o.threads = threads;
  return o;
}

nlohmann::json sessionToJson(const Session& session) {
  const PsoSettings& p = session.pso;
  nlohmann::json tune = nlohmann::json::array(), bounds = nlohmann::json::object();
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    const std::string name(ControllerParams::kNames[i]);
    if (p.mask[i]) tune.push_back(name);
    bounds[name] = {p.bounds.lower[i], p.bounds.upper[i]};
  }
  return {
      {"format", kFormat},
      {"version", kVersion},
      {"scenario", scenarioToJson(session.scenario)},
      {"baseline", session.baseline ? scenarioToJson(*session.baseline) : nlohmann::json(nullptr)},
      {"pso",
       {{"preset", presetName(p.preset)},
        {"particles", p.particles},
        {"iterations", p.iterations},
        {"seed", p.seed},
        {"threads", p.threads},
        {"c1", p.c1},
        {"c2", p.c2},
        {"inertia", p.inertia},
        {"inertia_end", p.inertia_end},
        {"constriction", p.constriction},
        {"stall", p.stall_iterations},
        {"objective", objectiveName(p.objective)},
        {"tune", tune},
        {"bounds", bounds},
        {"joint_with", p.joint_with},
        {"cloud", {ControllerParams::kNames[p.cloud[0]], ControllerParams::kNames[p.cloud[1]]}}}},
  };
}

Session sessionFromJson(const nlohmann::json& json) {
  JsonObjectReader top(json, "");
  if (top.string("format") != kFormat) throwInvalid("format", std::string("\"") + kFormat + "\"", describeJson(json["format"]));
  if (top.number("version") != kVersion) throwInvalid("version", std::to_string(kVersion), describeJson(json["version"]));
  Session session;
  const nlohmann::json* scenario = top.optionalValue("scenario");
  if (scenario == nullptr) throw std::invalid_argument("scenario: missing (expected an object)");
  session.scenario = scenarioAt(*scenario, "scenario");
  if (const nlohmann::json* baseline = top.optionalValue("baseline"); baseline && !baseline->is_null())
    session.baseline = scenarioAt(*baseline, "baseline");

  JsonObjectReader pso = top.object("pso");
  PsoSettings& p = session.pso;
  p.preset = parsePreset(pso.string("preset"), "pso.preset");
  p.particles = count(pso, "particles", 1, 100000);
  p.iterations = count(pso, "iterations", 1, 100000);
  p.seed = static_cast<std::uint64_t>(count(pso, "seed", 0, 9007199254740992.0));
  p.threads = count(pso, "threads", 0, 1024);
  p.c1 = pso.number("c1");
  p.c2 = pso.number("c2");
  p.inertia = pso.number("inertia");
  p.inertia_end = pso.number("inertia_end");
  p.constriction = pso.number("constriction");
  p.stall_iterations = count(pso, "stall", 0, 100000);
  for (const auto& [key, value] : {std::pair{"c1", p.c1}, std::pair{"c2", p.c2}, std::pair{"inertia", p.inertia},
                                   std::pair{"inertia_end", p.inertia_end}})
    requireNonNegative(pso.pathOf(key), value);
  requirePositive(pso.pathOf("constriction"), p.constriction);
  p.objective = parseObjective(pso.string("objective"), "pso.objective");
  p.mask.fill(false);
  const nlohmann::json& tune = array(pso.optionalValue("tune"), "pso.tune");
  for (std::size_t i = 0; i < tune.size(); ++i) p.mask[paramIndex(tune[i], "pso.tune[" + std::to_string(i) + "]")] = true;
  JsonObjectReader bounds = pso.object("bounds");
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    const std::string name(ControllerParams::kNames[i]);
    const nlohmann::json* b = bounds.optionalValue(name);
    if (b == nullptr) continue;  // the default range
    const std::string path = bounds.pathOf(name);
    if (!b->is_array() || b->size() != 2 || !(*b)[0].is_number() || !(*b)[1].is_number())
      throwInvalid(path, "[lower, upper]", describeJson(*b));
    p.bounds.lower[i] = (*b)[0].get<double>();
    p.bounds.upper[i] = (*b)[1].get<double>();
  }
  bounds.finish();
  try {
    p.bounds.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("pso.") + e.what());
  }
  const nlohmann::json& joint = array(pso.optionalValue("joint_with"), "pso.joint_with");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < joint.size(); ++i) {
    const std::string path = "pso.joint_with[" + std::to_string(i) + "]";
    const nlohmann::json& name = joint[i];
    bool known = false;
    if (name.is_string())
      for (const std::string_view c : kPaperCases) known = known || c == name.get<std::string>();
    if (!known) throwInvalid(path, "one of the six built-in cases", describeJson(name));
    if (!seen.insert(name.get<std::string>()).second) throwInvalid(path, "a case not listed before", describeJson(name));
    p.joint_with.push_back(name.get<std::string>());
  }
  const nlohmann::json& cloud = array(pso.optionalValue("cloud"), "pso.cloud");
  if (cloud.size() != 2) throwInvalid("pso.cloud", "two parameter names", describeJson(cloud));
  for (std::size_t i = 0; i < 2; ++i) p.cloud[i] = paramIndex(cloud[i], "pso.cloud[" + std::to_string(i) + "]");
  pso.finish();
  top.finish();
  return session;
}

Session loadSessionFile(const std::filesystem::path& file) {
  const nlohmann::json json = readJsonFile(file, "session");
  try {
    return sessionFromJson(json);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  }
}

}  // namespace wmr
