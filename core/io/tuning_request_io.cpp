#include "io/tuning_request_io.hpp"

#include <array>
#include <cmath>
#include <set>
#include <stdexcept>

#include "common/demand.hpp"
#include "common/value_check.hpp"
#include "scenario/scenario.hpp"
#include "tuning/objectives.hpp"
#include "tuning/optimisers.hpp"

namespace wmr {

namespace {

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

// The names of the options' values, written and read from one table each.
constexpr std::array<std::pair<BoundaryRule, const char*>, 2> kBoundaryNames = {{{BoundaryRule::Clamp, "clamp"},
                                                                                  {BoundaryRule::Reflect, "reflect"}}};
constexpr std::array<std::pair<Topology, const char*>, 2> kTopologyNames = {{{Topology::Global, "global"},
                                                                              {Topology::Ring, "ring"}}};

template <typename E, std::size_t N>
const char* nameOf(const std::array<std::pair<E, const char*>, N>& table, E value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  WMR_DEMAND(false);
  return "";
}

template <typename E, std::size_t N>
E valueOf(const std::array<std::pair<E, const char*>, N>& table, const std::string& name, const std::string& field) {
  std::vector<std::string> names;
  for (const auto& [value, value_name] : table) {
    if (name == value_name) return value;
    names.emplace_back(value_name);
  }
  throwInvalid(field, alternatives(names), "'" + name + "'");
}

}  // namespace

std::size_t parameterAt(const nlohmann::json& value, const std::string& path) {
  if (value.is_string())
    if (const auto i = parameterIndex(value.get<std::string>())) return *i;
  throwInvalid(path, "a parameter name (" + parameterNameList() + ")", describeJson(value));
}

nlohmann::json optimiserOptionsJson(const PsoOptions& o) {
  return {{"particles", o.particles},
          {"iterations", o.iterations},
          {"c1", o.c1},
          {"c2", o.c2},
          {"inertia", o.inertia},
          {"inertia_end", o.inertia_end},
          {"constriction", o.constriction},
          {"velocity_clamp", o.velocity_clamp},
          {"boundary", nameOf(kBoundaryNames, o.boundary)},
          {"topology", nameOf(kTopologyNames, o.topology)},
          {"stall", o.stall_iterations},
          {"threads", o.threads}};
}

void readOptimiserOptions(JsonObjectReader& r, PsoOptions& o) {
  o.particles = count(r, "particles", 1, 100000);
  o.iterations = count(r, "iterations", 1, 100000);
  o.threads = count(r, "threads", 0, 1024);
  o.c1 = r.number("c1");
  o.c2 = r.number("c2");
  o.inertia = r.number("inertia");
  o.inertia_end = r.number("inertia_end");
  o.constriction = r.number("constriction");
  o.stall_iterations = count(r, "stall", 0, 100000);
  for (const auto& [key, value] :
       {std::pair{"c1", o.c1}, std::pair{"c2", o.c2}, std::pair{"inertia", o.inertia}, std::pair{"inertia_end", o.inertia_end}})
    requireNonNegative(r.pathOf(key), value);
  requirePositive(r.pathOf("constriction"), o.constriction);
  o.velocity_clamp = r.optionalNumber("velocity_clamp").value_or(o.velocity_clamp);
  requireNonNegative(r.pathOf("velocity_clamp"), o.velocity_clamp);
  if (const auto boundary = r.optionalString("boundary")) o.boundary = valueOf(kBoundaryNames, *boundary, r.pathOf("boundary"));
  if (const auto topology = r.optionalString("topology")) o.topology = valueOf(kTopologyNames, *topology, r.pathOf("topology"));
}

nlohmann::json tuningRequestJson(const TuningRequest& request) {
  nlohmann::json j = optimiserOptionsJson(request.pso);
  nlohmann::json tune = nlohmann::json::array(), bounds = nlohmann::json::object();
  const TuningOptions& t = request.tuning;
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    const std::string name(kParameters[i].name);
    if (t.mask[i]) tune.push_back(name);
    bounds[name] = {t.bounds.lower[i], t.bounds.upper[i]};
  }
  j["optimiser"] = request.optimiser;
  j["preset"] = presetName(request.preset);
  j["seed"] = request.seed;
  j["objective"] = t.objective;
  j["effort_weight"] = t.effort_weight;
  if (t.robust.on()) {  // written only when on: a nominal request's JSON is as before robust tuning existed
    j["robust"] = robustText(t.robust);
    j["samples"] = t.robust.samples;
  }
  // Written only when asked for: a request of the paper's PSO without a polish is as before.
  if (!request.optimiser_options.empty()) j["optimiser_options"] = request.optimiser_options;
  if (request.polish.on()) {
    j["polish"] = request.polish.method;
    j["polish_share"] = request.polish.share;
    j["polish_step"] = request.polish.initial_step;
  }
  j["tune"] = tune;
  j["bounds"] = bounds;
  j["joint_with"] = request.joint_with;
  return j;
}

TuningRequest readTuningRequest(JsonObjectReader& r) {
  TuningRequest request;
  if (const auto optimiser = r.optionalString("optimiser"))
    request.optimiser = optimiserNamed(*optimiser, r.pathOf("optimiser")).name;
  request.preset = parsePreset(r.string("preset"), r.pathOf("preset"));
  request.pso = PsoOptions::preset(request.preset);
  readOptimiserOptions(r, request.pso);
  request.seed = static_cast<std::uint64_t>(count(r, "seed", 0, 9007199254740992.0));
  TuningOptions& t = request.tuning;
  t.objective = objectiveNamed(r.string("objective"), r.pathOf("objective")).name;
  t.effort_weight = r.optionalNumber("effort_weight").value_or(t.effort_weight);
  requireNonNegative(r.pathOf("effort_weight"), t.effort_weight);
  if (const auto robust = r.optionalString("robust")) parseRobust(*robust, r.pathOf("robust"), t.robust);
  if (const auto samples =
          r.optionalWholeNumber("samples", 1, kMaxRobustSamples, "a whole number 1 … " + std::to_string(kMaxRobustSamples)))
    t.robust.samples = static_cast<std::size_t>(*samples);
  if (r.optionalValue("optimiser_options") != nullptr) {
    JsonObjectReader options = r.object("optimiser_options");
    const OptimiserType& type = optimiserNamed(request.optimiser, r.pathOf("optimiser"));
    for (const OptionSpec& spec : type.options)
      if (const auto v = options.optionalNumber(spec.name)) request.optimiser_options[spec.name] = *v;
    options.finish();  // the values are checked with the rest of the choice below
  }
  if (const auto polish = r.optionalString("polish")) request.polish.method = polishMethodNamed(*polish, r.pathOf("polish")).name;
  request.polish.share = r.optionalNumber("polish_share").value_or(request.polish.share);
  request.polish.initial_step = r.optionalNumber("polish_step").value_or(request.polish.initial_step);
  try {
    validateOptimiserChoice(request);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(r.path().empty() ? std::string(e.what()) : r.path() + "." + e.what());
  }
  t.mask.fill(false);
  const nlohmann::json& tune = array(r.optionalValue("tune"), r.pathOf("tune"));
  for (std::size_t i = 0; i < tune.size(); ++i) t.mask[parameterAt(tune[i], r.pathOf("tune") + "[" + std::to_string(i) + "]")] = true;
  JsonObjectReader bounds = r.object("bounds");
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    const std::string name(kParameters[i].name);
    const nlohmann::json* b = bounds.optionalValue(name);
    if (b == nullptr) continue;  // the default range
    const std::string path = bounds.pathOf(name);
    if (!b->is_array() || b->size() != 2 || !(*b)[0].is_number() || !(*b)[1].is_number())
      throwInvalid(path, "[lower, upper]", describeJson(*b));
    t.bounds.lower[i] = (*b)[0].get<double>();
    t.bounds.upper[i] = (*b)[1].get<double>();
  }
  bounds.finish();
  try {
    t.bounds.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(r.path().empty() ? std::string(e.what()) : r.path() + "." + e.what());
  }
  const nlohmann::json& joint = array(r.optionalValue("joint_with"), r.pathOf("joint_with"));
  std::set<std::string> seen;
  for (std::size_t i = 0; i < joint.size(); ++i) {
    const std::string path = r.pathOf("joint_with") + "[" + std::to_string(i) + "]";
    const nlohmann::json& name = joint[i];
    bool known = false;
    if (name.is_string())
      for (const std::string_view c : kPaperCases) known = known || c == name.get<std::string>();
    if (!known) throwInvalid(path, "one of the six built-in cases", describeJson(name));
    if (!seen.insert(name.get<std::string>()).second) throwInvalid(path, "a case not listed before", describeJson(name));
    request.joint_with.push_back(name.get<std::string>());
  }
  return request;
}

}  // namespace wmr
