#pragma once
// One tuning run from scenarios to a record that reports and files are made from.

#include <memory>
#include <stop_token>
#include <string>
#include <vector>

#include "optim/pso.hpp"
#include "tuning/tuning_problem.hpp"

namespace wmr {

struct TuningRecord {
  std::string label;                   ///< the case's name, or "joint"
  std::vector<std::string> scenarios;  ///< the cases scored together
  PsoPreset preset = PsoPreset::Paper;
  PsoOptions options;                  ///< as run (threads resolved)
  TuningOptions tuning;
  std::vector<std::size_t> tuned;      ///< indices (ControllerParams order) of the tuned parameters
  ControllerParams start, best;
  PsoResult result;
  std::vector<ControllerParams> best_history;  ///< the global best's parameters after each iteration
  std::vector<TargetChannels> targets;    ///< objective target only
};

/// What the observer sees after each iteration: the swarm's positions are points over the tuned
/// parameters (in `tuned` order); `best` is the global best as full controller parameters.
struct TuningProgress {
  const std::string& label;
  const PsoIteration& iteration;
  const std::vector<std::size_t>& tuned;
  const ControllerParams& best;
  std::size_t total_iterations;
};
using TuningObserver = std::function<void(const TuningProgress&)>;

/// Tunes the gains on the scenarios (jointly, if several). The observer is called after every
/// iteration, on the calling thread. Throws std::invalid_argument for invalid options.
TuningRecord tuneGains(const std::vector<Scenario>& scenarios, const TuningOptions& tuning, PsoPreset preset,
                       PsoOptions options, const TuningObserver& observer = {}, std::stop_token stop = {});

}  // namespace wmr
