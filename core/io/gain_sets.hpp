#pragma once
// Named gain sets (issue 15): gain sets a user stores, names and recalls, in a session
// ("gain_sets") and in a file of their own:
//
//   { "format": "wmr-tuner gain sets", "version": 1,
//     "sets": [ { "name": "circle-1, paper preset, seed 1",          non-empty, at most 200 characters
//                 "controller": "paper-pid",                           a registered controller
//                 "gains": { "Kp", "Ki", "Kd", "k1", "k2", "k3", "k4" },   each by its rule (kParameters)
//                 "fractional"?: { "lambda", "mu" },                   fopid's orders (default 1, 1)
//                 "note"?: "…" } ] }                                   where it came from
//
// Names are unique in a library. Every error names the key path ("sets[2].gains.k1: …").

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/controller_params.hpp"
#include "scenario/registry.hpp"

namespace wmr {

struct GainSet {
  std::string name;
  std::string controller;  ///< the controller the set was made for (applying it selects it)
  ControllerParams params;
  std::string note;
  bool operator==(const GainSet&) const = default;
};

using GainLibrary = std::vector<GainSet>;

inline constexpr std::size_t kMaxGainSetName = 200;
inline constexpr std::size_t kMaxGainSets = 10000;

/// The sets as the "sets" (or a session's "gain_sets") array.
nlohmann::json gainSetsToJson(const GainLibrary& sets);
/// Reads such an array at `path`; throws std::invalid_argument "path[i].key: …".
GainLibrary gainSetsFromJson(const nlohmann::json& array, const std::string& path, const Registry& registry = builtinRegistry());

/// A library file's whole text.
std::string gainLibraryText(const GainLibrary& sets);
/// Reads a library file; errors are prefixed with the file name.
GainLibrary loadGainLibraryFile(const std::filesystem::path& file, const Registry& registry = builtinRegistry());

}  // namespace wmr
