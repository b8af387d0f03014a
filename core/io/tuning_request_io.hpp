#pragma once
// The one JSON form of a tuning request (tuning/tuning_request.hpp): the session file's "pso"
// object, and — its optimiser options part — the report's "tuning.options":
//
//   { "optimiser"?: "pso", "preset": "paper", "seed": 1, "objective": "itae", "effort_weight"?: 0,
//     "robust"?: "nominal"|"mean"|"worst"|"cvar:0.9", "samples"?: 16,   (written only when not nominal)
//     "particles": 50, "iterations": 50, "c1": 1, "c2": 1, "inertia": 1, "inertia_end": 1,
//     "constriction": 1, "stall": 0, "threads": 0,
//     "velocity_clamp"?: 0.2, "boundary"?: "clamp"|"reflect", "topology"?: "global"|"ring",
//     "tune": ["Kp", …], "bounds": { "Kp": [0.1, 10], … }, "joint_with": ["circle-2", …] }
//
// Keys marked ? are optional on reading (sessions written before they existed hold none); every
// key is written.

#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"
#include "optim/pso.hpp"
#include "tuning/tuning_request.hpp"

namespace wmr {

/// The optimiser's options as every file writes them (seed and preset are the request's).
nlohmann::json optimiserOptionsJson(const PsoOptions& options);
/// Reads them back into `options`; errors name "<path>.<key>".
void readOptimiserOptions(JsonObjectReader& reader, PsoOptions& options);

/// A parameter name (kParameters) as its index; throws naming `path` and listing the names.
std::size_t parameterAt(const nlohmann::json& value, const std::string& path);

nlohmann::json tuningRequestJson(const TuningRequest& request);
/// Reads the keys of tuningRequestJson from `reader` (which the caller finishes: a session's
/// "pso" object also holds the window's own keys). Errors name the key path.
TuningRequest readTuningRequest(JsonObjectReader& reader);

}  // namespace wmr
