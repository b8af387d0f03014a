#pragma once
// The command line's settings of a scenario's keys (--set KEY.PATH=VALUE, --plant, --uncertainty,
// --uncertain), applied through the strict scenario reader (io/scenario_io.hpp).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/registry.hpp"
#include "scenario/scenario.hpp"

namespace wmr {

/// One `KEY.PATH=VALUE` setting of any scenario key (the command line's --set), e.g.
/// robot.mass_kg=0.8, simulation.integrator=rk45, or trajectory={"type":"line",…} for a whole
/// object. VALUE is read as JSON; a number JSON does not spell (.5, +1, 5.) is a number too, a
/// bare word is a string, and null removes the key (an optional one then takes its default).
/// share/plants/realistic.json as compiled in: a `plant` object with the plausible levels of
/// docs/model.md §10 (docs/real-robot.md says where each comes from).
const char* realisticPlantJson();
/// --plant's argument as a setting of the key "plant": "realistic" (the built-in), "ideal" (none:
/// removes the scenario's plant) or a JSON file holding a plant object. Throws naming --plant.
struct ScenarioSetting;
ScenarioSetting plantSetting(const std::string& name_or_file);
/// share/uncertainty/realistic.json as compiled in (docs/model.md §11, the study of docs/uncertainty.md).
const char* realisticUncertaintyJson();
/// --uncertainty's argument as a setting of the key "uncertainty": "realistic", "none" (removes
/// it) or a JSON file holding an uncertainty object. Throws naming --uncertainty.
ScenarioSetting uncertaintySetting(const std::string& name_or_file);
/// The --uncertain KEY=DIST items as one setting of uncertainty.parameters (they replace the
/// scenario's list): DIST is relative:F, uniform:LO:HI or normal:SIGMA[:LO:HI] (the normal
/// centred on the nominal value, LO or HI may be empty). Throws naming --uncertain and the item.
ScenarioSetting uncertainParametersSetting(const std::vector<std::string>& items);

struct ScenarioSetting {
  std::vector<std::string> path;  ///< e.g. {"robot", "mass_kg"}: keys of the scenario file
  /// The path as one key path, "robot.mass_kg".
  std::string key() const;
  nlohmann::json value;
  std::string text;  ///< as given, for messages
  std::string flag = "--set";  ///< the option it came from, for messages ("--set", "--plant")
};

/// Throws std::invalid_argument naming what is wrong: no '=', an empty or malformed KEY.PATH (keys
/// of letters, digits and '_', at most 8 levels), an empty VALUE, JSON that does not parse (a VALUE
/// starting with {, [ or "), a number that does not parse or is not finite.
ScenarioSetting parseScenarioSetting(const std::string& text);

/// The scenario with the settings applied in order, then read back through the strict scenario
/// reader, so an unknown key, a wrong type or a value out of range is refused exactly as in a
/// file: std::invalid_argument "--set robot.mas_kg=1: robot.mas_kg: unknown key (…)", naming the
/// last setting on the key the reader names (all of them when none is on it).
Scenario applyScenarioSettings(const Scenario& scenario, const std::vector<ScenarioSetting>& settings,
                               const Registry& registry = builtinRegistry());

}  // namespace wmr
