#include "tuning/tuning_run.hpp"

#include "optim/parallel_for.hpp"
#include "tuning/optimisers.hpp"

namespace wmr {

TuningRecord tuneGains(const std::vector<Scenario>& scenarios, const TuningRequest& request,
                       const TuningObserver& observer, std::stop_token stop,
                       const std::vector<std::vector<Scenario>>& populations) {
  validateOptimiserChoice(request);
  const TuningProblem problem(scenarios, request.tuning, populations);
  TuningRecord record;
  record.label = scenarios.size() == 1 ? scenarios.front().name : "joint";
  for (const Scenario& s : scenarios) record.scenarios.push_back(s.name);
  record.request = request;
  record.request.pso.threads = resolveThreadCount(request.pso.threads);
  record.tuned = problem.tunedIndices();
  record.start = problem.baseParams();
  record.targets = problem.targets();
  const std::unique_ptr<Optimiser> optimiser = makeOptimiser(record.request, problem.pointFor(record.start));
  record.planned_iterations = optimiser->plannedIterations();
  record.result = optimiser->run(
      problem, request.seed,
      [&](const OptimiserIteration& it) {
        record.best_history.push_back(problem.paramsFor(it.global_best));
        if (observer) observer({record.label, it, record.tuned, record.best_history.back(), record.planned_iterations});
      },
      std::move(stop));
  record.best = record.result.history.empty() ? record.start : problem.paramsFor(record.result.best);
  return record;
}

}  // namespace wmr
