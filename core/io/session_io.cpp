#include "io/session_io.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "io/tuning_request_io.hpp"
#include "common/value_check.hpp"

namespace wmr {

namespace {

constexpr const char* kFormat = "wmr-tuner-session";
constexpr int kVersion = 1;

Scenario scenarioAt(const nlohmann::json& json, const std::string& path, const Registry& registry) {
  try {
    return scenarioFromJson(json, registry);  // validated by the reader
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + "." + e.what());
  }
}

}  // namespace

nlohmann::json sessionToJson(const Session& session) {
  nlohmann::json pso = tuningRequestJson(session.tuning);
  pso["cloud"] = {kParameters[session.cloud[0]].name, kParameters[session.cloud[1]].name};
  nlohmann::json j{
      {"format", kFormat},
      {"version", kVersion},
      {"scenario", scenarioToJson(session.scenario)},
      {"baseline", session.baseline ? scenarioToJson(*session.baseline) : nlohmann::json(nullptr)},
      {"pso", pso},
  };
  if (!session.gain_sets.empty()) j["gain_sets"] = gainSetsToJson(session.gain_sets);  // a session without any stays as it was
  return j;
}

Session sessionFromJson(const nlohmann::json& json, const Registry& registry) {
  JsonObjectReader top(json, "");
  if (top.string("format") != kFormat) throwInvalid("format", std::string("\"") + kFormat + "\"", describeJson(json["format"]));
  if (top.number("version") != kVersion) throwInvalid("version", std::to_string(kVersion), describeJson(json["version"]));
  Session session;
  const nlohmann::json* scenario = top.optionalValue("scenario");
  if (scenario == nullptr) throw std::invalid_argument("scenario: missing (expected an object)");
  session.scenario = scenarioAt(*scenario, "scenario", registry);
  if (const nlohmann::json* baseline = top.optionalValue("baseline"); baseline && !baseline->is_null())
    session.baseline = scenarioAt(*baseline, "baseline", registry);

  JsonObjectReader pso = top.object("pso");
  session.tuning = readTuningRequest(pso);
  if (const nlohmann::json* sets = top.optionalValue("gain_sets")) session.gain_sets = gainSetsFromJson(*sets, "gain_sets", registry);
  const nlohmann::json* cloud = pso.optionalValue("cloud");
  if (cloud == nullptr || !cloud->is_array() || cloud->size() != 2)
    throwInvalid("pso.cloud", "two parameter names", cloud ? describeJson(*cloud) : "nothing");
  for (std::size_t i = 0; i < 2; ++i) session.cloud[i] = parameterAt((*cloud)[i], "pso.cloud[" + std::to_string(i) + "]");
  pso.finish();
  top.finish();
  return session;
}

Session loadSessionFile(const std::filesystem::path& file, const Registry& registry) {
  const nlohmann::json json = readJsonFile(file, "session");
  try {
    return sessionFromJson(json, registry);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  }
}

}  // namespace wmr
