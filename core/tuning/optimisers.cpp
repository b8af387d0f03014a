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
       },
       [](const TuningRequest& r) {
         const PsoOptions& o = r.pso;
         return "preset " + presetName(r.preset) + ", " + std::to_string(o.particles) + " particles × " +
                std::to_string(o.iterations) + " iterations, c1 = " + formatNumber(o.c1) + ", c2 = " + formatNumber(o.c2) +
                ", w = " + formatNumber(o.inertia) + (o.inertia_end != o.inertia ? " → " + formatNumber(o.inertia_end) : "") +
                ", χ = " + formatNumber(o.constriction);
       },
       [](const TuningRequest& r) {
         return presetName(r.preset) + " " + std::to_string(r.pso.particles) + " × " + std::to_string(r.pso.iterations);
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
