#pragma once
// pagmo2's population-based optimisers (CMA-ES, DE, SaDE and pagmo's own PSO) under
// our Optimiser contract (optim/optimiser.hpp): the observer sees every generation, a stop request
// ends the run within one simulation, every simulation counts against the budget, and the same
// seed gives the same result at any thread count.
//
// How (docs/model.md §12): CMA-ES, DE and SaDE run one generation per evolve() call with their
// memory on, so their adapted state (CMA-ES's mean, covariance and step size, SaDE's F and CR)
// carries over. Each generation runs twice. First a copy of the algorithm and population evolves
// against a recording problem: it notes the points the generation asks for and answers a dummy
// fitness. Those points are then simulated in parallel by our BatchEvaluator, each into its own
// slot. Then the real algorithm evolves against a problem that answers from those results. These
// three draw all of a generation's trial points before they compare any, so every point is
// simulated once and in parallel (tested). A point the rehearsal did not foresee would be
// simulated there and then, on the calling thread, and counted, and the rest of the run would go
// point by point without rehearsals. pagmo's PSO (pso_gen) restarts its particles from their
// personal bests at every call, so it runs all its generations in one call instead and hands each
// generation's swarm to our evaluator through pagmo's batch fitness evaluation (bfe). Either way
// the result does not depend on the thread count.
//
// The initial population is ours: the given initial points (clamped into the box) first, the rest
// uniform in the box from a generator seeded by the run's seed; it is simulated in parallel and
// handed to pagmo with its fitness. pagmo's run-time seed is derived from the same seed.
// CMA-ES runs with bounds forced (points outside the box are clamped onto it) and every
// algorithm with its own stopping tests off (ftol = xtol = 0): the budget alone ends a run.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "optim/option_spec.hpp"
#include "optim/optimiser.hpp"
#include "optim/problem.hpp"

namespace wmr {

struct PagmoAlgorithmEntry {
  std::string name;          ///< "cmaes", "de", "sade", "pagmo-pso"
  std::string description;   ///< one line
  std::size_t default_members = 0;
  std::size_t min_members = 0;  ///< what the algorithm needs
  std::vector<OptionSpec> parameters;  ///< its own options (members and generations are PagmoOptions')
};

/// Every wrapped algorithm, in the order the registry lists them.
const std::vector<PagmoAlgorithmEntry>& pagmoAlgorithms();
/// Throws std::invalid_argument "FIELD: expected one of …, got 'NAME'".
const PagmoAlgorithmEntry& pagmoAlgorithmNamed(std::string_view name, std::string_view field);
/// The algorithm's members and options, alone and together (pagmo-pso's neighb_param below the
/// members); throws std::invalid_argument naming "ALGORITHM.OPTION".
void validatePagmoParameters(const std::string& algorithm, std::size_t members, const OptionValues& parameters);

struct PagmoOptions {
  std::string algorithm = "cmaes";
  std::size_t members = 10;      ///< the population (CMA-ES's λ)
  std::size_t generations = 249;  ///< after the initial population: members × (generations + 1) simulations
  OptionValues parameters;        ///< the algorithm's own options; the rest keep their defaults
  std::size_t threads = 0;        ///< 0: all cores
  std::vector<Point> initial_points;  ///< placed in the initial population first (e.g. the current gains)

  std::size_t evaluations() const { return members * (generations + 1); }
  /// Throws std::invalid_argument naming the option ("cmaes.members: expected at least 5, got 3").
  void validate(const Bounds& bounds) const;
  bool operator==(const PagmoOptions&) const = default;
};

class PagmoOptimiser final : public Optimiser {
 public:
  explicit PagmoOptimiser(PagmoOptions options);
  std::string name() const override { return options_.algorithm; }
  std::size_t plannedIterations() const override { return options_.generations + 1; }
  /// One iteration record per generation, the initial population's first; personal bests empty.
  OptimiserResult run(const Problem& problem, std::uint64_t seed, const IterationObserver& observer = {},
                      std::stop_token stop = {}) const override;
  const PagmoOptions& options() const { return options_; }

 private:
  PagmoOptions options_;
};


}  // namespace wmr
