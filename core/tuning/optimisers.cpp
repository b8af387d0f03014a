#include "tuning/optimisers.hpp"

#include <algorithm>
#include <cmath>

#include "common/value_check.hpp"
#include "optim/pagmo_optimiser.hpp"
#include "optim/polish.hpp"
#include "optim/pso.hpp"

namespace wmr {

namespace {

constexpr double kMaxEvaluations = 10000000;  // the largest budget a request may plan

OptimiserType psoType() {
  OptimiserType t{"pso", "particle swarm, eq. (40-41): the paper's optimiser, with its presets",
          {},
          [](const TuningRequest& r) { return r.pso.particles * r.pso.iterations; },
          [](const TuningRequest& request, const Point& start, std::size_t cap) -> std::unique_ptr<Optimiser> {
            PsoOptions options = request.pso;
            if (options.particles > 0)  // 0 is refused by the swarm's own check when it runs
              options.iterations = std::max<std::size_t>(1, std::min(options.iterations, cap / options.particles));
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
          },
          [](const TuningRequest& r) { return r.pso.particles; },
          /*uses_pso_options=*/true,
          /*title=*/"PSO",
          /*members_word=*/"swarm"};
  return t;
}

// A pagmo algorithm's options: its population and budget, then its own.
std::vector<OptionSpec> pagmoOptions(const PagmoAlgorithmEntry& e) {
  std::vector<OptionSpec> specs = {
      {"members", "population size" + std::string(e.name == "cmaes" ? " (CMA-ES's lambda)" : ""),
       static_cast<double>(e.default_members), static_cast<double>(e.min_members), 100000, true},
      {"evaluations", "simulations in all, the initial population's included", 2500, 1, kMaxEvaluations, true}};
  specs.insert(specs.end(), e.parameters.begin(), e.parameters.end());
  return specs;
}

std::size_t option(const OptimiserType& type, const TuningRequest& r, const char* name) {
  return static_cast<std::size_t>(optionValue(type.options, r.optimiser_options, name));
}

/// A pagmo algorithm's own options: the request's, without the population and the budget.
OptionValues ownParameters(const OptionValues& options) {
  OptionValues own = options;
  own.erase("members");
  own.erase("evaluations");
  return own;
}

/// A pagmo algorithm's request in numbers, captured by each of its registry entry's functions.
struct PagmoBudget {
  std::string name;
  std::vector<OptionSpec> specs;
  std::size_t value(const TuningRequest& r, const char* option) const {
    return static_cast<std::size_t>(optionValue(specs, r.optimiser_options, option));
  }
  /// The generations after the initial population that fit: members × (generations + 1) ≤ cap.
  std::size_t generations(const TuningRequest& r, std::size_t cap) const {
    const std::size_t members = value(r, "members");
    return cap / members >= 1 ? cap / members - 1 : 0;
  }
  /// The generations the request plans, the initial population's included.
  std::size_t planned(const TuningRequest& r) const { return generations(r, value(r, "evaluations")) + 1; }
};

OptimiserType pagmoType(const PagmoAlgorithmEntry& e) {
  OptimiserType t;
  t.name = e.name;
  t.description = e.description;
  t.options = pagmoOptions(e);
  const PagmoBudget b{e.name, t.options};
  t.evaluations = [b](const TuningRequest& r) { return b.value(r, "members") * b.planned(r); };
  t.make = [b](const TuningRequest& r, const Point& start, std::size_t cap) -> std::unique_ptr<Optimiser> {
    PagmoOptions o;
    o.algorithm = b.name;
    o.members = b.value(r, "members");
    o.generations = b.generations(r, cap);
    o.parameters = ownParameters(r.optimiser_options);
    o.threads = r.pso.threads;
    if (r.tuning.seed_with_start_gains) o.initial_points.push_back(start);
    return std::make_unique<PagmoOptimiser>(std::move(o));
  };
  t.settings = [b](const TuningRequest& r) {
    std::string text = b.name + ", " + std::to_string(b.value(r, "members")) + " members × " +
                       std::to_string(b.planned(r)) + " generations";
    for (const OptionSpec& s : b.specs)
      if (s.name != "members" && s.name != "evaluations")
        text += ", " + s.name + " = " + formatNumber(optionValue(b.specs, r.optimiser_options, s.name));
    return text;
  };
  t.budget = [b](const TuningRequest& r) {
    return b.name + " " + std::to_string(b.value(r, "members")) + " × " + std::to_string(b.planned(r));
  };
  t.generation_size = [b](const TuningRequest& r) { return b.value(r, "members"); };
  return t;
}

std::vector<OptimiserType> builtinOptimisers() {
  std::vector<OptimiserType> all = {psoType()};
  for (const PagmoAlgorithmEntry& e : pagmoAlgorithms()) all.push_back(pagmoType(e));
  return all;
}

std::string percent(double share) { return formatNumber(std::round(share * 1000.0) / 10.0) + " %"; }

}  // namespace

const std::vector<OptimiserType>& optimisers() {
  static const std::vector<OptimiserType> all = builtinOptimisers();  // immutable after initialisation
  return all;
}

const OptimiserType& optimiserNamed(std::string_view name, std::string_view field) {
  return entryNamed(optimisers(), name, field, "one of ");
}

void validateOptimiserChoice(const TuningRequest& request) {
  const OptimiserType& type = optimiserNamed(request.optimiser, "optimiser");
  validateOptions(type.options, request.optimiser_options, "optimiser_options");
  if (!type.options.empty()) {  // a pagmo algorithm: its budget and its options together
    const std::size_t members = option(type, request, "members");
    if (option(type, request, "evaluations") < members)
      throwInvalid("optimiser_options.evaluations", "at least the members (" + std::to_string(members) + ")",
                   std::to_string(option(type, request, "evaluations")));
    validatePagmoParameters(type.name, members, ownParameters(request.optimiser_options));
  }
  request.polish.validate();
}

namespace {

// The request's optimiser cut to its share, and the simulations left to the polish: the global
// stage plans whole generations, the polish has the rest of the budget.
std::pair<std::unique_ptr<Optimiser>, std::size_t> stages(const TuningRequest& request, const Point& start) {
  validateOptimiserChoice(request);
  const OptimiserType& type = optimiserNamed(request.optimiser, "optimiser");
  const std::size_t budget = type.evaluations(request);
  if (!request.polish.on()) return {type.make(request, start, budget), 0};
  std::unique_ptr<Optimiser> global = type.make(request, start, budget - request.polish.evaluations(budget));
  const std::size_t global_evaluations = type.generation_size(request) * global->plannedIterations();
  return {std::move(global), budget > global_evaluations ? budget - global_evaluations : 0};
}

}  // namespace

std::unique_ptr<Optimiser> makeOptimiser(const TuningRequest& request, const Point& start) {
  auto [global, polish] = stages(request, start);
  if (!request.polish.on()) return std::move(global);
  return std::make_unique<Polished>(std::move(global), request.polish, polish,
                                    optimiserNamed(request.optimiser, "optimiser").generation_size(request));
}

std::string methodText(const TuningRequest& request) {
  std::string text = optimiserNamed(request.optimiser, "optimiser").uses_pso_options
                         ? request.optimiser + " " + presetName(request.preset)
                         : request.optimiser;
  if (request.polish.on()) text += " + " + request.polish.method + " (" + percent(request.polish.share) + ")";
  return text;
}

}  // namespace wmr

namespace wmr {

std::string settingsText(const TuningRequest& request) {
  const OptimiserType& type = optimiserNamed(request.optimiser, "optimiser");
  if (!request.polish.on()) return type.settings(request);
  const auto [global, polish] = stages(request, Point(request.tuning.bounds.lower.size(), 0.0));
  TuningRequest cut = request;  // the global stage as it runs: its share of the budget
  if (optimiserNamed(request.optimiser, "optimiser").uses_pso_options) cut.pso.iterations = global->plannedIterations();
  else cut.optimiser_options["evaluations"] = static_cast<double>(type.evaluations(request) - polish);
  return type.settings(cut) + ", then " + request.polish.method + " on the last " + std::to_string(polish) +
         " simulations (" + percent(request.polish.share) + " of " + std::to_string(type.evaluations(request)) +
         "), first step " + formatNumber(request.polish.initial_step) + " of each range";
}

std::string budgetText(const TuningRequest& request) {
  const std::string text = optimiserNamed(request.optimiser, "optimiser").budget(request);
  return request.polish.on() ? text + " + " + request.polish.method + " " + percent(request.polish.share) : text;
}

OptionValues resolvedOptions(const TuningRequest& request) {
  const OptimiserType& type = optimiserNamed(request.optimiser, "optimiser");
  OptionValues all;
  for (const OptionSpec& s : type.options) all[s.name] = optionValue(type.options, request.optimiser_options, s.name);
  return all;
}

}  // namespace wmr
