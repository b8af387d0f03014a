#include "tuning/optimisers.hpp"

#include "common/value_check.hpp"
#include "optim/pso.hpp"

namespace wmr {

namespace {

std::vector<OptimiserType> builtinOptimisers() {
  return {
      {"pso", "particle swarm, eq. (40-41): the paper's optimiser, with its presets",
       [](const TuningRequest& request, const Point& start) -> std::unique_ptr<Optimiser> {
         PsoOptions options = request.pso;
         if (request.tuning.seed_with_start_gains) options.initial_points.insert(options.initial_points.begin(), start);
         return std::make_unique<Pso>(std::move(options));
       }},
  };
}

}  // namespace

const std::vector<OptimiserType>& optimisers() {
  static const std::vector<OptimiserType> all = builtinOptimisers();  // immutable after initialisation
  return all;
}

const OptimiserType& optimiserNamed(std::string_view name, std::string_view field) {
  std::string names;
  for (const OptimiserType& o : optimisers()) {
    if (o.name == name) return o;
    names += (names.empty() ? "" : " ") + o.name;
  }
  throwInvalid(field, "one of " + names, "'" + std::string(name) + "'");
}

}  // namespace wmr
