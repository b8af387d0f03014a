#pragma once
// A GUI session as a JSON file: the scenario being tuned (with its gains), the pinned baseline
// and the PSO settings, so that closing the window loses nothing. Schema (version 1):
//
// { "format": "wmr-tuner-session", "version": 1,
//   "scenario": { …a scenario file's object… },
//   "baseline": { …a scenario… } | null,            (re-simulated on load)
//   "pso": { "preset": "paper", "particles": 50, "iterations": 50, "seed": 1, "threads": 0,
//            "c1": 1, "c2": 1, "inertia": 1, "inertia_end": 1, "constriction": 1, "stall": 0,
//            "objective": "itae", "tune": ["Kp", …], "bounds": { "Kp": [0.1, 10], … },
//            "joint_with": ["circle-2", …], "cloud": ["k1", "k2"] } }
//
// Errors name the key path, as scenario files do: "pso.particles: expected …".

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario.hpp"
#include "optim/pso.hpp"
#include "tuning/tuning_problem.hpp"

namespace wmr {

/// The PSO panel's settings.
struct PsoSettings {
  PsoPreset preset = PsoPreset::Paper;
  std::size_t particles = 50, iterations = 50;
  std::uint64_t seed = 1;
  std::size_t threads = 0;  ///< 0: all cores
  /// The coefficients, the preset's unless edited (eq. 40-41): c1, c2, w at the first and the
  /// last iteration, χ; and the stall stop (0: off).
  double c1 = 1.0, c2 = 1.0, inertia = 1.0, inertia_end = 1.0, constriction = 1.0;
  std::size_t stall_iterations = 0;
  /// Sets the coefficients to the preset's.
  void usePreset(PsoPreset p);
  Objective objective = Objective::Itae;
  std::array<bool, ControllerParams::kCount> mask{true, true, true, true, true, true, true, true, true};
  GainBounds bounds;
  std::vector<std::string> joint_with;  ///< built-in cases tuned together with the current scenario
  std::array<std::size_t, 2> cloud{3, 4};  ///< the particle cloud's axes (ControllerParams indices): k1, k2

  /// The optimiser's options: these coefficients, size, seed, threads and stall stop (the rest:
  /// the preset's).
  PsoOptions psoOptions() const;
  bool operator==(const PsoSettings&) const = default;
};

struct Session {
  Scenario scenario;
  std::optional<Scenario> baseline;
  PsoSettings pso;
};

nlohmann::json sessionToJson(const Session& session);
/// Throws std::invalid_argument "key.path: …"; the scenarios are validated.
Session sessionFromJson(const nlohmann::json& json);
/// Errors are prefixed with the file name.
Session loadSessionFile(const std::filesystem::path& file);

}  // namespace wmr
