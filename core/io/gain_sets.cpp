#include "io/gain_sets.hpp"

#include <set>
#include <stdexcept>

#include "common/value_check.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"

namespace wmr {

namespace {

constexpr const char* kFormat = "wmr-tuner gain sets";
constexpr int kVersion = 1;
const std::string kLambdaKey(kParameters[ControllerParams::kLambda].name);
const std::string kMuKey(kParameters[ControllerParams::kMu].name);

GainSet readSet(JsonObjectReader& r, const Registry& registry) {
  GainSet g;
  g.name = r.string("name");
  if (g.name.size() > kMaxGainSetName)
    throwInvalid(r.pathOf("name"), "a name of at most " + std::to_string(kMaxGainSetName) + " characters",
                 std::to_string(g.name.size()) + " characters");
  g.controller = r.string("controller");
  registry.controller(g.controller, r.pathOf("controller"));  // a registered one, or the key path's error
  JsonObjectReader gains = r.object("gains");
  for (std::size_t i = 0; i < Gains::kCount; ++i) g.params.gains[i] = gains.number(std::string(kParameters[i].name));
  gains.finish();
  g.params.gains.validate(r.pathOf("gains"));
  if (auto f = r.optionalObject("fractional")) {
    g.params.fractional.lambda = f->optionalNumber(kLambdaKey).value_or(g.params.fractional.lambda);
    g.params.fractional.mu = f->optionalNumber(kMuKey).value_or(g.params.fractional.mu);
    f->finish();
    g.params.fractional.validate(r.pathOf("fractional"));
  }
  g.note = r.optionalString("note").value_or("");
  r.finish();
  return g;
}

}  // namespace

nlohmann::json gainSetsToJson(const GainLibrary& sets) {
  nlohmann::json out = nlohmann::json::array();
  for (const GainSet& g : sets) {
    nlohmann::json j{{"name", g.name}, {"controller", g.controller}, {"gains", gainsToJson(g.params.gains)}};
    if (g.params.fractional.lambda != 1.0 || g.params.fractional.mu != 1.0)
      j["fractional"] = {{kLambdaKey, g.params.fractional.lambda}, {kMuKey, g.params.fractional.mu}};
    if (!g.note.empty()) j["note"] = g.note;
    out.push_back(std::move(j));
  }
  return out;
}

GainLibrary gainSetsFromJson(const nlohmann::json& array, const std::string& path, const Registry& registry) {
  if (!array.is_array()) throwInvalid(path, "an array of gain sets", describeJson(array));
  if (array.size() > kMaxGainSets)
    throwInvalid(path, "at most " + std::to_string(kMaxGainSets) + " gain sets", std::to_string(array.size()));
  GainLibrary sets;
  std::set<std::string> names;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    JsonObjectReader r(array[i], at);
    GainSet g = readSet(r, registry);
    if (!names.insert(g.name).second) throwInvalid(at + ".name", "a name no other set has", "\"" + g.name + "\" again");
    sets.push_back(std::move(g));
  }
  return sets;
}

std::string gainLibraryText(const GainLibrary& sets) {
  const nlohmann::json j{{"format", kFormat}, {"version", kVersion}, {"sets", gainSetsToJson(sets)}};
  return j.dump(2) + "\n";
}

GainLibrary loadGainLibraryFile(const std::filesystem::path& file, const Registry& registry) {
  const nlohmann::json json = readJsonFile(file, "gain sets");
  try {
    JsonObjectReader top(json, "");
    if (top.string("format") != kFormat) throwInvalid("format", std::string("\"") + kFormat + "\"", describeJson(json["format"]));
    if (top.number("version") != kVersion) throwInvalid("version", std::to_string(kVersion), describeJson(json["version"]));
    const nlohmann::json* sets = top.optionalValue("sets");
    if (sets == nullptr) throw std::invalid_argument("sets: missing (expected an array of gain sets)");
    GainLibrary out = gainSetsFromJson(*sets, "sets", registry);
    top.finish();
    return out;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  }
}

}  // namespace wmr
