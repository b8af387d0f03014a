#pragma once
// Scenario files (JSON). Schema, all lengths in metres, angles in radians, times in seconds:
//
// {
//   "name": "circle-1", "description": "…",                                  (description optional)
//   "robot": { "mass_kg", "inertia_c_kgm2", "half_track_m", "wheel_radius_m", "com_offset_m" },
//   "trajectory": { "type": NAME, …its type's fields… }   (the registry's field tables:
//                 circle: center_x_m, center_y_m, radius_m, period_s; infinity: center_x_m,
//                 center_y_m, size_x_m, size_y_m, period_s; line: start_x_m, start_y_m,
//                 heading_rad, speed_mps; waypoints and lap: speed_mps, accel_mps2 and
//                 "points": [[x, y], …]; recorded: smoothing_s and "samples": [[t, x, y], …]
//                 or "file": a CSV (io/recorded_csv.hpp) relative to the scenario file,
//                 written back as samples; docs/model.md §13),
//   "initial": { "x_m", "y_m", "theta_rad", "v_mps", "omega_radps" },
//   "simulation": { "duration_s", "sample_period_s", "integrator": "rk4"|"rk45",
//                   "step_s"?, "rel_tol"?, "abs_tol"?,
//                   "divergence"?: { "max_position_error_m"?, "max_speed_mps"?, "max_yaw_rate_radps"? } },
//   "controller": { "name": a registered controller, "gains": { "Kp", "Ki", "Kd", "k1", "k2", "k3", "k4" },
//                   "fractional"?: { "lambda"?, "mu"?, "memory"? } },       (defaults 1, 1, 1000;
//                 written for a controller that reads them, or when they differ from the defaults)
//   "paper_mse"?: { "x", "y", "theta" }, "target_mse"?: { "x", "y", "theta" },
//   "plant"?: { … docs/model.md §10 … },
//   "uncertainty"?: { "samples"?: 64, "seed"?: 1, "sampling"?: "sobol"|"lhs"|"random",
//                     "parameters": [ { "key": "plant.robot.mass_kg", "relative": 0.2 },
//                                     { "key": …, "uniform": [lower, upper] },
//                                     { "key": …, "normal": sigma, "mean"?, "lower"?, "upper"? } ] }
//                 (docs/model.md §11; a key is a number the scenario sets under robot, plant,
//                 trajectory or initial; plant.robot.KEY also when only robot.KEY is set)
// }
// Keys marked ? are optional (documented defaults); every other key is required, and unknown keys
// are errors.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/registry.hpp"
#include "scenario/scenario.hpp"

namespace wmr {

/// {"Kp": …, …, "k4": …}: the gains as every file writes them.
nlohmann::json gainsToJson(const Gains& gains);

/// Throws std::invalid_argument "key.path: …" on any schema or range error. A recorded path's
/// trajectory.file is read relative to base_dir (the scenario file's folder; "" is the current one).
Scenario scenarioFromJson(const nlohmann::json& json, const Registry& registry = builtinRegistry(),
                          const std::filesystem::path& base_dir = {});
nlohmann::json scenarioToJson(const Scenario& scenario);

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

/// Reads and checks a file: a scenario, or a report.json of this program, whose every case is
/// the scenario it ran with the gains as run (a case's `gains` must match its scenario's). Errors
/// are prefixed with the file name: "FILE: key.path: …", "FILE: cases[1].scenario.robot: …".
std::vector<Scenario> loadScenarioSource(const std::filesystem::path& file, const Registry& registry = builtinRegistry());
/// loadScenarioSource's one scenario (a report of one case too); more is refused naming them.
Scenario loadScenarioFile(const std::filesystem::path& file, const Registry& registry = builtinRegistry());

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
