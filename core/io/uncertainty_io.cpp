#include "io/uncertainty_io.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "common/random.hpp"
#include "common/value_check.hpp"
#include "io/scenario_io.hpp"
#include "scenario/parameter_paths.hpp"
#include "scenario/registry.hpp"

namespace wmr {

namespace {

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

}  // namespace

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
      const std::vector<std::string>& parts = builtinPlantParts();
      if (here == "plant" || (path == "plant" && std::find(parts.begin(), parts.end(), bare) != parts.end()))
        return prefix + "it has no " + here + ": add it first, with --plant or --set " + here + ".KEY=VALUE)";
      if (path == "plant") {
        std::string names;
        for (const std::string& p : parts) names += (names.empty() ? "" : ", ") + p;
        return prefix + "a plant has no " + bare + "; its parts: " + names + ")";
      }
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

}  // namespace wmr
