#include "tuning/tuning_run.hpp"

#include "optim/parallel_for.hpp"

namespace wmr {

TuningRecord tuneGains(const std::vector<Scenario>& scenarios, const TuningOptions& tuning, PsoPreset preset,
                       PsoOptions options, const std::function<void(const std::string&, const PsoIteration&)>& observer,
                       std::stop_token stop) {
  const TuningProblem problem(scenarios, tuning);
  TuningRecord record;
  record.label = scenarios.size() == 1 ? scenarios.front().name : "joint";
  for (const Scenario& s : scenarios) record.scenarios.push_back(s.name);
  record.preset = preset;
  options.threads = resolveThreadCount(options.threads);
  if (tuning.seed_with_start_gains) options.initial_points.insert(options.initial_points.begin(), problem.pointFor(problem.baseGains()));
  record.options = options;
  record.tuning = tuning;
  record.tuned = problem.tunedIndices();
  record.start_gains = problem.baseGains();
  record.targets = problem.targets();
  record.result = minimise(
      problem, options,
      [&](const PsoIteration& it) {
        record.best_gains_history.push_back(problem.gainsFor(it.global_best));
        if (observer) observer(record.label, it);
      },
      std::move(stop));
  record.best_gains = record.result.history.empty() ? record.start_gains : problem.gainsFor(record.result.best);
  return record;
}

}  // namespace wmr
