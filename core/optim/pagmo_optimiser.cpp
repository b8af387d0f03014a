#include "optim/pagmo_optimiser.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "common/demand.hpp"
#include "common/value_check.hpp"
#include "optim/parallel_for.hpp"

namespace wmr {

namespace {

// The algorithms that earned their place on the protocol (docs/tuning.md; xNES and DE1220 were measured
// and left out). Every option a pagmo algorithm takes here is a number; the constructor's other
// arguments are fixed: ftol = xtol = 0, bounds forced, and one generation per evolve() call with
// memory on, except pagmo-pso: pso_gen restarts its particles from their personal bests at every
// call, so it runs all its generations in one call and hands each generation's swarm to a batch
// evaluator (pagmo's bfe) of ours. SaDE runs jDE only: pagmo 2.18's iDE resets the best member's
// F and CR at every call and changes the others' within a generation.
pagmo::algorithm makeAlgorithm(const PagmoAlgorithmEntry& entry, const OptionValues& values, unsigned seed,
                               unsigned generations) {
  const auto v = [&](const char* name) { return optionValue(entry.parameters, values, name); };
  const auto u = [&](const char* name) { return static_cast<unsigned>(v(name)); };
  if (entry.name == "cmaes")
    return pagmo::algorithm{pagmo::cmaes(1u, -1, -1, -1, -1, v("sigma0"), 0.0, 0.0, true, true, seed)};
  if (entry.name == "de") return pagmo::algorithm{pagmo::de(1u, v("F"), v("CR"), u("variant"), 0.0, 0.0, seed)};
  if (entry.name == "sade") return pagmo::algorithm{pagmo::sade(1u, u("variant"), 1u, 0.0, 0.0, true, seed)};
  return pagmo::algorithm{pagmo::pso_gen(generations, v("omega"), v("eta1"), v("eta2"), v("max_vel"), u("variant"),
                                         u("neighb_type"), u("neighb_param"), false, seed)};
}

// pagmo's errors read "function: …\nwhere: …\nwhat: TEXT"; the message is TEXT, on one line.
std::string pagmoMessage(const std::exception& e) {
  std::string text = e.what();
  if (const auto what = text.find("what: "); what != std::string::npos) text = text.substr(what + 6);
  for (char& c : text)
    if (c == '\n') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

std::vector<PagmoAlgorithmEntry> builtinAlgorithms() {
  return {
      {"cmaes", "pagmo's CMA-ES (Hansen): covariance matrix adaptation, bounds forced", 10, 5,
       {{"sigma0", "initial step size, as a fraction of each range", 0.5, 1e-6, 1.0, false}}},
      {"de", "pagmo's differential evolution (Storn & Price)", 25, 7,
       {{"F", "weight of the difference vector", 0.8, 0.0, 1.0, false},
        {"CR", "crossover probability", 0.9, 0.0, 1.0, false},
        {"variant", "mutation variant, 1 to 10 (2: rand/1/exp)", 2, 1, 10, true}}},
      {"sade", "pagmo's self-adaptive DE (jDE: F and CR adapted per member)", 25, 7,
       {{"variant", "mutation variant, 1 to 18 (2: rand/1/exp)", 2, 1, 18, true}}},
      {"pagmo-pso", "pagmo's particle swarm (pso_gen), e.g. variant 5: constriction with a ring of 4", 50, 2,
       {{"omega", "inertia weight, or the constriction factor for variants 5 and 6", 0.7298, 0.0, 1.0, false},
        {"eta1", "cognitive coefficient", 2.05, 0.0, 4.0, false},
        {"eta2", "social coefficient", 2.05, 0.0, 4.0, false},
        {"max_vel", "velocity clamp, as a fraction of each range", 0.5, 0.001, 1.0, false},
        {"variant", "velocity update, 1 to 6 (5: constriction factor)", 5, 1, 6, true},
        {"neighb_type", "neighbourhood: 1 global, 2 ring, 3 von Neumann, 4 random", 2, 1, 4, true},
        {"neighb_param", "neighbours (ring and random), fewer than the members", 4, 1, 1000, true}}},
  };
}

// What the two passes of a generation share: pagmo copies the problem into every population, so
// the problem holds this by pointer.
struct Exchange {
  bool recording = false;
  std::vector<Point> asked;          // recording: the points the generation asks for, in order
  std::map<Point, double> answers;   // replay: what the batch simulated
  std::vector<Point> positions;      // replay: the points the generation evaluated, in order
  std::vector<double> fitness;
  BatchEvaluator* evaluate = nullptr;  // for a point that was not recorded
  std::size_t budget = 0;              // simulations in all: a miss beyond it ends the run
  std::stop_token stop;                // checked at every point asked for, rehearsals included
  std::size_t misses = 0;
  Bounds bounds;
};

struct StopRequested {};
struct BudgetSpent {};

// The problem pagmo sees. pagmo wants a default-constructible, copyable user problem.
struct PagmoProblem {
  std::shared_ptr<Exchange> exchange;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    Exchange& e = *exchange;
    // pagmo's own work between two points grows with the population (DE draws its donors from
    // all members): a stop is seen at the next point, not at the end of the generation.
    if (e.stop.stop_requested()) throw StopRequested{};
    if (e.recording) {
      e.asked.push_back(x);
      return {0.0};
    }
    double f = 0.0;
    if (const auto it = e.answers.find(x); it != e.answers.end()) {
      f = it->second;
    } else {
      if (e.evaluate->evaluated() >= e.budget) throw BudgetSpent{};
      std::vector<double> out;
      if (!(*e.evaluate)({x}, out)) throw StopRequested{};
      f = out.front();
      ++e.misses;
    }
    e.positions.push_back(x);
    e.fitness.push_back(f);
    return {f};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {exchange->bounds.lower, exchange->bounds.upper};
  }
};

// pagmo's batch fitness evaluator (bfe), for an algorithm that evolves all its generations in one
// call: each call is one generation's points, answered by `call`. Default-constructible and
// copyable, as pagmo wants.
struct PagmoBatch {
  std::shared_ptr<std::function<pagmo::vector_double(const pagmo::vector_double&)>> call;
  pagmo::vector_double operator()(const pagmo::problem&, const pagmo::vector_double& dvs) const { return (*call)(dvs); }
};

unsigned pagmoSeed(std::uint64_t seed) {
  // splitmix64's finaliser, folded to pagmo's 32-bit seed: neighbouring seeds give unrelated streams.
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<unsigned>(z ^ (z >> 32));
}

}  // namespace

const std::vector<PagmoAlgorithmEntry>& pagmoAlgorithms() {
  static const std::vector<PagmoAlgorithmEntry> all = builtinAlgorithms();  // immutable after initialisation
  return all;
}

const PagmoAlgorithmEntry& pagmoAlgorithmNamed(std::string_view name, std::string_view field) {
  return entryNamed(pagmoAlgorithms(), name, field, "one of ");
}

void validatePagmoParameters(const std::string& algorithm, std::size_t members, const OptionValues& parameters) {
  const PagmoAlgorithmEntry& entry = pagmoAlgorithmNamed(algorithm, "optimiser");
  if (members < entry.min_members || members > 100000)
    throwInvalid(algorithm + ".members", "a whole number from " + std::to_string(entry.min_members) + " to 100000",
                 std::to_string(members));
  validateOptions(entry.parameters, parameters, algorithm);
  // pagmo's ring and random neighbourhoods index past the swarm with more neighbours than members.
  if (algorithm == "pagmo-pso" && optionValue(entry.parameters, parameters, "neighb_param") >= static_cast<double>(members))
    throwInvalid(algorithm + ".neighb_param", "fewer than the members (" + std::to_string(members) + ")",
                 formatNumber(optionValue(entry.parameters, parameters, "neighb_param")));
}

void PagmoOptions::validate(const Bounds& bounds) const {
  validatePagmoParameters(algorithm, members, parameters);
  if (generations > 10000000) throwInvalid(algorithm + ".generations", "at most 10000000", std::to_string(generations));
  validateBoxAndPoints(bounds, initial_points, algorithm);
}

PagmoOptimiser::PagmoOptimiser(PagmoOptions options) : options_(std::move(options)) {}

OptimiserResult PagmoOptimiser::run(const Problem& problem, std::uint64_t seed, const IterationObserver& observer,
                                    std::stop_token stop) const {
  const Bounds bounds = problemBounds(problem, options_.algorithm);
  const std::size_t dim = problem.dimension();
  options_.validate(bounds);
  const PagmoAlgorithmEntry& entry = pagmoAlgorithmNamed(options_.algorithm, "optimiser");

  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const double infeasible = problem.infeasibleFrom();
  BatchEvaluator evaluate(problem, resolveThreadCount(options_.threads), stop);
  OptimiserResult result;
  Point best;
  double best_fitness = std::numeric_limits<double>::infinity();
  const auto finish = [&](OptimiserStatus status) {
    result.status = status;
    result.evaluations = evaluate.evaluated();  // a batch a stop cut short included
    result.best = best;
    result.best_fitness = best_fitness;
    result.failed_evaluations = evaluate.failed();
    result.failure_log = evaluate.takeLog();
    result.elapsed_s = elapsed();
    return result;
  };
  // One iteration record: the points, the best so far, and every simulation done until now (a
  // point a rehearsal foresaw and the generation did not ask for included).
  const auto record = [&](const std::vector<Point>& x, const std::vector<double>& f) {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (best.empty() || f[i] < best_fitness) {
        best = x[i];
        best_fitness = f[i];
      }
    OptimiserIteration it = makeIteration(result.history.size() + 1, x, f, best, best_fitness, bounds, infeasible);
    it.evaluations = evaluate.evaluated();
    it.elapsed_s = elapsed();
    result.history.push_back(std::move(it));
    if (observer) observer(result.history.back());
  };

  // A batch a stop or the budget cut short: the points simulated count and may hold the best (a
  // point not simulated scores +∞, as a failed one does, and neither can be the best).
  const auto cut = [&](const std::vector<Point>& x, const std::vector<double>& f, OptimiserStatus status) {
    std::vector<Point> done_x;
    std::vector<double> done_f;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (f[i] < std::numeric_limits<double>::infinity()) {
        done_x.push_back(x[i]);
        done_f.push_back(f[i]);
      }
    if (!done_x.empty()) record(done_x, done_f);
    return finish(status);
  };

  std::mt19937_64 rng(seed);
  std::vector<Point> x = initialPopulation(bounds, options_.members, options_.initial_points, rng);
  std::vector<double> f;
  if (!evaluate(x, f)) return cut(x, f, OptimiserStatus::Cancelled);
  record(x, f);

  const std::size_t budget = options_.evaluations();
  const auto exchange = std::make_shared<Exchange>();
  exchange->evaluate = &evaluate;
  exchange->budget = budget;
  exchange->stop = stop;
  exchange->bounds = bounds;
  const unsigned pagmo_seed = pagmoSeed(seed);
  pagmo::population pop{pagmo::problem{PagmoProblem{exchange}}, 0u, pagmo_seed};
  for (std::size_t i = 0; i < x.size(); ++i) pop.push_back(x[i], {f[i]});
  if (options_.generations == 0) return finish(OptimiserStatus::Completed);
  pagmo::algorithm algorithm;
  try {
    algorithm = makeAlgorithm(entry, options_.parameters, pagmo_seed, static_cast<unsigned>(options_.generations));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(options_.algorithm + ": " + pagmoMessage(e));
  }
  // One evolve() call: how a stop or the budget ended it, if one did; pagmo's errors on one line.
  const auto evolve = [&](pagmo::algorithm& a, pagmo::population& p) -> std::optional<OptimiserStatus> {
    try {
      p = a.evolve(p);
      return std::nullopt;
    } catch (const StopRequested&) {
      return OptimiserStatus::Cancelled;
    } catch (const BudgetSpent&) {
      return OptimiserStatus::Completed;
    } catch (const InternalError&) {
      throw;  // a bug stays one, not an error of the algorithm
    } catch (const std::exception& e) {
      throw std::runtime_error(options_.algorithm + ": " + pagmoMessage(e));
    }
  };

  if (entry.name == "pagmo-pso") {
    // All generations in one evolve() call; each generation's swarm comes through our evaluator.
    auto call = std::make_shared<std::function<pagmo::vector_double(const pagmo::vector_double&)>>(
        [&](const pagmo::vector_double& dvs) {
          if (stop.stop_requested()) throw StopRequested{};
          std::vector<Point> points(dvs.size() / dim);
          for (std::size_t i = 0; i < points.size(); ++i)
            points[i].assign(dvs.begin() + static_cast<std::ptrdiff_t>(i * dim),
                             dvs.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim));
          if (evaluate.evaluated() + points.size() > budget) throw BudgetSpent{};
          std::vector<double> values;
          if (!evaluate(points, values)) {
            exchange->positions = points;
            exchange->fitness = values;
            throw StopRequested{};
          }
          record(points, values);
          return pagmo::vector_double(values.begin(), values.end());
        });
    algorithm.extract<pagmo::pso_gen>()->set_bfe(pagmo::bfe{PagmoBatch{call}});
    return cut(exchange->positions, exchange->fitness, evolve(algorithm, pop).value_or(OptimiserStatus::Completed));
  }

  bool rehearse = true;  // until a generation asks for a point its rehearsal did not
  for (std::size_t g = 1; g <= options_.generations; ++g) {
    if (stop.stop_requested()) return finish(OptimiserStatus::Cancelled);
    exchange->answers.clear();
    exchange->asked.clear();
    if (rehearse) {
      // Pass 1: which points does this generation ask for?
      exchange->recording = true;
      try {
        pagmo::algorithm rehearsal = algorithm;
        pagmo::population copy = pop;
        (void)rehearsal.evolve(copy);
      } catch (const StopRequested&) {
        exchange->recording = false;
        return finish(OptimiserStatus::Cancelled);
      } catch (const std::exception&) {
        // A rehearsal only gathers points: an error of the algorithm comes again in pass 2.
      }
      exchange->recording = false;
      if (evaluate.evaluated() + exchange->asked.size() > budget) break;
      // Simulate them in parallel, each into its own slot.
      std::vector<double> answers;
      if (!evaluate(exchange->asked, answers)) return finish(OptimiserStatus::Cancelled);
      for (std::size_t i = 0; i < answers.size(); ++i) exchange->answers.emplace(exchange->asked[i], answers[i]);
    }
    // Pass 2: the generation itself, answered from the batch (a point not in it is simulated here).
    exchange->positions.clear();
    exchange->fitness.clear();
    const std::size_t misses_before = exchange->misses;
    if (const auto ended = evolve(algorithm, pop)) return cut(exchange->positions, exchange->fitness, *ended);
    if (exchange->positions.empty()) break;  // an algorithm that asks for nothing more has ended
    record(exchange->positions, exchange->fitness);
    // An algorithm whose points depend on the generation's own results is simulated one point at a
    // time from here on: rehearsing it would only waste simulations.
    if (exchange->misses != misses_before) rehearse = false;
  }
  return finish(OptimiserStatus::Completed);
}

}  // namespace wmr
