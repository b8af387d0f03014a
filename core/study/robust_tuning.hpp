#pragma once
// Tuning under uncertainty (docs/model.md §11): with request.tuning.robust on, each case is scored
// on K robots sampled from its uncertainty with the uncertainty's seed, drawn once (common random
// numbers), and the request's optimiser runs unchanged on that objective.

#include <stop_token>
#include <vector>

#include "scenario/scenario.hpp"
#include "study/population.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr {

/// The K = robust.samples sampled robots of each scenario (each must carry an uncertainty); throws
/// naming the case when one has none.
std::vector<std::vector<Scenario>> robustPopulations(const std::vector<Scenario>& scenarios, const RobustOptions& robust);

/// tuneGains with robustPopulations() when the request's robust mode is on, plain tuneGains otherwise.
TuningRecord tuneUnderUncertainty(const std::vector<Scenario>& scenarios, const TuningRequest& request,
                                  const TuningObserver& observer = {}, std::stop_token stop = {});

}  // namespace wmr
