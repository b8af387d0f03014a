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

/// Reads and checks a file: a scenario, or a report.json of this program, whose every case is
/// the scenario it ran with the gains as run (a case's `gains` must match its scenario's). Errors
/// are prefixed with the file name: "FILE: key.path: …", "FILE: cases[1].scenario.robot: …".
std::vector<Scenario> loadScenarioSource(const std::filesystem::path& file, const Registry& registry = builtinRegistry());
/// loadScenarioSource's one scenario (a report of one case too); more is refused naming them.
Scenario loadScenarioFile(const std::filesystem::path& file, const Registry& registry = builtinRegistry());

}  // namespace wmr

// The rest of the scenario file's interface, in files of their own: the "uncertainty" object and
// its keys, and the command line's settings of any key (--set, --plant, --uncertainty, --uncertain).
#include "io/scenario_settings.hpp"
#include "io/uncertainty_io.hpp"
