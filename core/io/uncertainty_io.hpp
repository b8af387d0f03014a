#pragma once
// A scenario file's "uncertainty" object (docs/model.md §11), read and written, and the keys an
// uncertainty may name in a scenario (through scenario/parameter_paths.hpp). The schema is in
// io/scenario_io.hpp and docs/file-formats.md.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"
#include "scenario/scenario.hpp"
#include "uncertainty/uncertainty.hpp"

namespace wmr {

/// The object as read (its distributions checked one by one; the whole by validate()).
UncertaintySettings readUncertainty(JsonObjectReader r);
/// The scenario file's "uncertainty" object, and back (errors name "uncertainty.…"; the keys are
/// checked against a scenario only by scenarioFromJson).
nlohmann::json uncertaintyJson(const UncertaintySettings& uncertainty);
UncertaintySettings uncertaintyFromJson(const nlohmann::json& json);
/// The roots of the keys an uncertainty may name: robot, plant, trajectory, initial.
const std::vector<std::string>& uncertainRoots();
/// The number at KEY.PATH of a scenario's JSON (plant.robot.KEY falls back to robot.KEY, the value
/// a plant without its own robot has); nullopt when there is none.
std::optional<double> scenarioNumberAt(const nlohmann::json& scenario, const std::string& key);
/// Sets the number at KEY.PATH, creating the objects on the way (for plant.robot).
void setScenarioNumber(nlohmann::json& scenario, const std::string& key, double value);
/// Every key an uncertainty may name in this scenario, in the file's order (sampledKeys of
/// scenario/parameter_paths.hpp): the numbers under robot, plant, trajectory and initial but the
/// seed, and plant.robot.* (also when the plant has no robot).
std::vector<std::string> uncertainKeys(const Scenario& scenario);
/// Throws naming "uncertainty.parameters.KEY" for a key that is not one of uncertainKeys, saying
/// what the scenario holds there instead.
void checkUncertainKeys(const Scenario& scenario, const UncertaintySettings& uncertainty);

}  // namespace wmr
