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

/// Tunes the gains on the scenarios (jointly, if several). The observer is called after every
/// iteration with the record's label. Throws std::invalid_argument for invalid options.
TuningRecord tuneGains(const std::vector<Scenario>& scenarios, const TuningOptions& tuning, PsoPreset preset,
                       PsoOptions options, const std::function<void(const std::string&, const PsoIteration&)>& observer = {},
                       std::stop_token stop = {});

}  // namespace wmr
