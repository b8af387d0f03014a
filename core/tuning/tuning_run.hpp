#pragma once
// One tuning run from scenarios to a record that reports and files are made from.

#include <functional>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

#include "optim/optimiser.hpp"
#include "tuning/tuning_problem.hpp"
#include "tuning/tuning_request.hpp"

namespace wmr {

struct TuningRecord {
  std::string label;                   ///< the case's name, or "joint"
  std::vector<std::string> scenarios;  ///< the cases scored together
  TuningRequest request;               ///< as run (threads resolved)
  std::vector<std::size_t> tuned;      ///< indices (kParameters order) of the tuned parameters
  ControllerParams start, best;
  OptimiserResult result;
  std::vector<ControllerParams> best_history;  ///< the best point's parameters after each iteration
  std::vector<TargetChannels> targets;         ///< objective target only
  std::size_t planned_iterations = 0;          ///< what the optimiser meant to run
};

/// What the observer sees after each iteration: the members' positions are points over the tuned
/// parameters (in `tuned` order); `best` is the best so far as full controller parameters.
struct TuningProgress {
  const std::string& label;
  const OptimiserIteration& iteration;
  const std::vector<std::size_t>& tuned;
  const ControllerParams& best;
  std::size_t total_iterations;
};
using TuningObserver = std::function<void(const TuningProgress&)>;

/// Tunes the gains on the scenarios (jointly, if several) with the request's optimiser. The
/// observer is called after every iteration, on the calling thread. Throws
/// std::invalid_argument for invalid options.
/// With request.tuning.robust on, populations[k] are case k's sampled robots (TuningProblem).
TuningRecord tuneGains(const std::vector<Scenario>& scenarios, const TuningRequest& request,
                       const TuningObserver& observer = {}, std::stop_token stop = {},
                       const std::vector<std::vector<Scenario>>& populations = {});

}  // namespace wmr
