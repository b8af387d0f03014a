#pragma once
// A GUI session as a JSON file: the scenario being tuned (with its gains), the pinned baseline
// and the PSO settings, so that closing the window loses nothing. Schema (version 1):
//
// { "format": "wmr-tuner-session", "version": 1,
//   "scenario": { …a scenario file's object… },
//   "baseline": { …a scenario… } | null,            (re-simulated on load)
//   "pso": { …a tuning request (io/tuning_request_io.hpp)…, "cloud": ["k1", "k2"] },
//   "gain_sets"?: [ …named gain sets (io/gain_sets.hpp)… ] }  (written only when there are some)
//
// Errors name the key path, as scenario files do: "pso.particles: expected …".

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/gain_sets.hpp"
#include "scenario/scenario.hpp"
#include "scenario/registry.hpp"
#include "tuning/tuning_request.hpp"

namespace wmr {

struct Session {
  Scenario scenario;
  std::optional<Scenario> baseline;
  TuningRequest tuning;                    ///< the PSO panel's request
  std::array<std::size_t, 2> cloud{3, 4};  ///< the particle cloud's axes (kParameters indices): k1, k2
  GainLibrary gain_sets;                   ///< the named gain sets ("gain_sets", written only when there are some)
};

nlohmann::json sessionToJson(const Session& session);
/// Throws std::invalid_argument "key.path: …"; the scenarios are validated.
Session sessionFromJson(const nlohmann::json& json, const Registry& registry = builtinRegistry());
/// Errors are prefixed with the file name.
Session loadSessionFile(const std::filesystem::path& file, const Registry& registry = builtinRegistry());

}  // namespace wmr
