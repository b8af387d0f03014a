#include "tuning/tuning_run.hpp"

#include "optim/parallel_for.hpp"

namespace wmr {

TuningRecord tuneGains(const std::vector<Scenario>& scenarios, const TuningOptions& tuning, PsoPreset preset,
                       PsoOptions options, const TuningObserver& observer, std::stop_token stop) {
  const TuningProblem problem(scenarios, tuning);
  TuningRecord record;
  record.label = scenarios.size() == 1 ? scenarios.front().name : "joint";
  for (const Scenario& s : scenarios) record.scenarios.push_back(s.name);
  record.preset = preset;
  options.threads = resolveThreadCount(options.threads);
  if (tuning.seed_with_start_gains) options.initial_points.insert(options.initial_points.begin(), problem.pointFor(problem.baseParams()));
  record.options = options;
  record.tuning = tuning;
  record.tuned = problem.tunedIndices();
  record.start = problem.baseParams();
  record.targets = problem.targets();
  record.result = minimise(
      problem, options,
      [&](const PsoIteration& it) {
        record.best_history.push_back(problem.paramsFor(it.global_best));
        if (observer) observer({record.label, it, record.tuned, record.best_history.back(), options.iterations});
      },
      std::move(stop));
  record.best = record.result.history.empty() ? record.start : problem.paramsFor(record.result.best);
  return record;
}

}  // namespace wmr
