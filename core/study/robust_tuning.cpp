#include "study/robust_tuning.hpp"

#include <stdexcept>

namespace wmr {

std::vector<std::vector<Scenario>> robustPopulations(const std::vector<Scenario>& scenarios, const RobustOptions& robust) {
  std::vector<std::vector<Scenario>> populations;
  if (!robust.on()) return populations;
  for (const Scenario& s : scenarios) {
    if (!s.uncertainty)
      throw std::invalid_argument("robust tuning (" + robustText(robust) + "): the case " + s.name +
                                  " has no uncertainty to sample (the scenario's \"uncertainty\": the Uncertainty "
                                  "panel, --uncertainty or --uncertain)");
    populations.push_back(samplePopulation(s, robust.samples, s.uncertainty->seed).scenarios);
  }
  return populations;
}

TuningRecord tuneUnderUncertainty(const std::vector<Scenario>& scenarios, const TuningRequest& request,
                                  const TuningObserver& observer, std::stop_token stop) {
  return tuneGains(scenarios, request, observer, std::move(stop), robustPopulations(scenarios, request.tuning.robust));
}

}  // namespace wmr
