#include "optim/pagmo_optimiser.hpp"

#include <atomic>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "optim/polish.hpp"
#include "optim/pso.hpp"
#include "support/paper_cases.hpp"

namespace wmr {
namespace {

/// Rosenbrock in `dim` dimensions on [-2, 2]^dim, minimum 0 at (1, …, 1); counts its calls and can
/// ask a stop source to stop at its n-th call.
class CountingRosenbrock : public Problem {
 public:
  explicit CountingRosenbrock(std::size_t dim) : dim_(dim) {}
  std::size_t dimension() const override { return dim_; }
  Bounds bounds() const override { return {Point(dim_, -2.0), Point(dim_, 2.0)}; }
  double fitness(std::span<const double> x) const override {
    const std::size_t call = ++calls;
    if (stop_at != 0 && call == stop_at) stop->request_stop();
    double s = 0;
    for (std::size_t d = 0; d + 1 < dim_; ++d) s += 100 * std::pow(x[d + 1] - x[d] * x[d], 2) + std::pow(1 - x[d], 2);
    return s;
  }
  mutable std::atomic<std::size_t> calls{0};
  std::size_t stop_at = 0;
  std::stop_source* stop = nullptr;

 private:
  std::size_t dim_;
};

bool sameRun(const OptimiserResult& a, const OptimiserResult& b) {
  if (a.history.size() != b.history.size() || a.best != b.best || a.best_fitness != b.best_fitness ||
      a.evaluations != b.evaluations)
    return false;
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    const OptimiserIteration &p = a.history[k], &q = b.history[k];
    if (p.positions != q.positions || p.fitness != q.fitness || p.global_best != q.global_best ||
        p.global_best_fitness != q.global_best_fitness || p.evaluations != q.evaluations)
      return false;
  }
  return true;
}

PagmoOptions optionsFor(const PagmoAlgorithmEntry& e, std::size_t generations, std::size_t threads) {
  PagmoOptions o;
  o.algorithm = e.name;
  o.members = e.default_members;
  o.generations = generations;
  o.threads = threads;
  return o;
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {
 protected:
  const PagmoAlgorithmEntry& entry() const { return pagmoAlgorithmNamed(GetParam(), "algorithm"); }
};

TEST_P(EveryAlgorithm, SameSeedGivesTheSameRunWithOneOrTwoThreadsAndAnotherSeedAnother) {
  const CountingRosenbrock problem(3);
  const OptimiserResult one = PagmoOptimiser(optionsFor(entry(), 12, 1)).run(problem, 7);
  const OptimiserResult two = PagmoOptimiser(optionsFor(entry(), 12, 2)).run(problem, 7);
  const OptimiserResult again = PagmoOptimiser(optionsFor(entry(), 12, 2)).run(problem, 7);
  EXPECT_TRUE(sameRun(one, two));
  EXPECT_TRUE(sameRun(two, again));
  EXPECT_FALSE(sameRun(one, PagmoOptimiser(optionsFor(entry(), 12, 2)).run(problem, 8)));
}

TEST_P(EveryAlgorithm, EverySimulationIsCountedAndTheBudgetIsSpentExactly) {
  const CountingRosenbrock problem(4);
  const PagmoOptions o = optionsFor(entry(), 9, 2);
  std::size_t observed = 0, last_evaluations = 0;
  const OptimiserResult r = PagmoOptimiser(o).run(problem, 3, [&](const OptimiserIteration& it) {
    ++observed;
    EXPECT_EQ(it.iteration, observed);
    EXPECT_EQ(it.positions.size(), o.members);  // one generation each
    EXPECT_EQ(it.evaluations, last_evaluations + o.members);
    last_evaluations = it.evaluations;
    for (const Point& x : it.positions)
      for (double v : x) {
        EXPECT_GE(v, -2.0);
        EXPECT_LE(v, 2.0);
      }
  });
  EXPECT_EQ(r.status, OptimiserStatus::Completed);
  EXPECT_EQ(observed, o.generations + 1);  // the observer: once per generation, the initial one included
  EXPECT_EQ(r.history.size(), o.generations + 1);
  EXPECT_EQ(r.evaluations, o.evaluations());  // 10 generations of members
  EXPECT_EQ(problem.calls.load(), o.evaluations());  // each simulated once: no point asked twice
  // The best is the best of everything simulated.
  double best = INFINITY;
  for (const OptimiserIteration& it : r.history)
    for (double f : it.fitness) best = std::min(best, f);
  EXPECT_EQ(r.best_fitness, best);
  EXPECT_EQ(r.history.back().global_best_fitness, best);
}

TEST_P(EveryAlgorithm, AStopEndsTheRunWithinOneSimulation) {
  for (const std::size_t stop_at : {std::size_t{5}, std::size_t{37}}) {
    CountingRosenbrock problem(3);
    std::stop_source stop;
    problem.stop = &stop;
    problem.stop_at = stop_at;
    const OptimiserResult r = PagmoOptimiser(optionsFor(entry(), 50, 1)).run(problem, 1, {}, stop.get_token());
    EXPECT_EQ(r.status, OptimiserStatus::Cancelled);
    EXPECT_EQ(problem.calls.load(), stop_at) << "one thread: not one simulation after the stop";
    EXPECT_EQ(r.evaluations, stop_at);
  }
}

TEST_P(EveryAlgorithm, AStopDuringTheInitialPopulationKeepsWhatWasSimulated) {
  CountingRosenbrock problem(3);
  std::stop_source stop;
  problem.stop = &stop;
  problem.stop_at = 3;
  const OptimiserResult r = PagmoOptimiser(optionsFor(entry(), 5, 1)).run(problem, 1, {}, stop.get_token());
  EXPECT_EQ(r.status, OptimiserStatus::Cancelled);
  EXPECT_EQ(r.evaluations, 3u);
  ASSERT_EQ(r.history.size(), 1u);
  EXPECT_EQ(r.history.front().positions.size(), 3u);
  EXPECT_TRUE(std::isfinite(r.best_fitness));
}

TEST_P(EveryAlgorithm, TheInitialPointOpensThePopulation) {
  PagmoOptions o = optionsFor(entry(), 2, 1);
  o.initial_points = {{0.5, 9.0, -0.25}};  // 9 lies outside the box: clamped onto it
  const OptimiserResult r = PagmoOptimiser(o).run(CountingRosenbrock(3), 1);
  ASSERT_FALSE(r.history.empty());
  EXPECT_EQ(r.history.front().positions.front(), (Point{0.5, 2.0, -0.25}));
}

INSTANTIATE_TEST_SUITE_P(Pagmo, EveryAlgorithm,
                         ::testing::Values("cmaes", "de", "sade", "pagmo-pso"));

TEST(PagmoOptimiserTest, TheRegistryListsTheIssuesAlgorithms) {
  std::vector<std::string> names;
  for (const PagmoAlgorithmEntry& e : pagmoAlgorithms()) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"cmaes", "de", "sade", "pagmo-pso"}));
}

TEST(PagmoOptimiserTest, CmaesAndDeFindTheMinimumOfASmoothBowl) {
  struct Sphere : Problem {
    std::size_t dimension() const override { return 3; }
    Bounds bounds() const override { return {Point(3, -5.0), Point(3, 5.0)}; }
    double fitness(std::span<const double> x) const override {
      return (x[0] - 1) * (x[0] - 1) + (x[1] + 2) * (x[1] + 2) + x[2] * x[2];
    }
  };
  PagmoOptions cmaes;
  cmaes.generations = 150;
  const OptimiserResult a = PagmoOptimiser(cmaes).run(Sphere(), 1);
  EXPECT_LT(a.best_fitness, 1e-8);
  EXPECT_NEAR(a.best[1], -2.0, 1e-4);
  PagmoOptions de;
  de.algorithm = "de";
  de.members = 20;
  de.generations = 150;
  EXPECT_LT(PagmoOptimiser(de).run(Sphere(), 1).best_fitness, 1e-4);
}

TEST(PagmoOptimiserTest, InvalidOptionsThrowBeforeAnythingRunsNamingTheOption) {
  const CountingRosenbrock problem(3);
  const auto message = [&](PagmoOptions o) {
    return testing::invalidArgumentMessage([&] { (void)PagmoOptimiser(o).run(problem, 1); });
  };
  PagmoOptions o;
  o.members = 4;
  EXPECT_EQ(message(o), "cmaes.members: expected a whole number from 5 to 100000, got 4");
  o = {};
  o.parameters["sigma0"] = 0.0;
  EXPECT_EQ(message(o), "cmaes.sigma0: expected a number from 1e-06 to 1, got 0");
  o = {};
  o.parameters["F"] = 0.5;
  EXPECT_EQ(message(o), "cmaes: expected one of sigma0, got 'F'");
  o = {};
  o.algorithm = "de";
  o.parameters["variant"] = 2.5;
  EXPECT_EQ(message(o), "de.variant: expected a whole number from 1 to 10, got 2.5");
  o = {};
  o.algorithm = "cma-es";
  EXPECT_EQ(message(o), "optimiser: expected one of cmaes, de, sade or pagmo-pso, got 'cma-es'");
  o = {};
  o.algorithm = "de";
  o.parameters["F"] = 1.5;  // pagmo's DE takes F in [0, 1]
  EXPECT_EQ(message(o), "de.F: expected a number from 0 to 1, got 1.5");
  o = {};
  o.algorithm = "pagmo-pso";
  o.members = 10;
  o.parameters["neighb_param"] = 10;  // pagmo's ring would index past the swarm
  EXPECT_EQ(message(o), "pagmo-pso.neighb_param: expected fewer than the members (10), got 10");
  o = {};
  o.initial_points = {{1.0, NAN, 0.0}};
  EXPECT_EQ(message(o), "cmaes.initial_points[0]: expected a finite number, got nan");
  EXPECT_EQ(problem.calls.load(), 0u);
}

TEST(PagmoOptimiserTest, AFitnessThatThrowsOrIsNaNScoresInfinityAndIsLogged) {
  struct Bad : Problem {
    std::size_t dimension() const override { return 2; }
    Bounds bounds() const override { return {{-1.0, -1.0}, {1.0, 1.0}}; }
    double fitness(std::span<const double> x) const override {
      if (x[0] > 0.5) throw std::runtime_error("boom");
      if (x[0] < -0.5) return NAN;
      return x[0] * x[0] + x[1] * x[1];
    }
  };
  PagmoOptions o;
  o.generations = 5;
  const OptimiserResult r = PagmoOptimiser(o).run(Bad(), 1);
  EXPECT_GT(r.failed_evaluations, 0u);
  ASSERT_FALSE(r.failure_log.empty());
  EXPECT_TRUE(r.failure_log.front().find("boom") != std::string::npos ||
              r.failure_log.front().find("NaN") != std::string::npos);
  EXPECT_TRUE(std::isfinite(r.best_fitness));
  EXPECT_LE(std::abs(r.best[0]), 0.5);
}

// The polish (NLopt) after a global stage.

TEST(PolishTest, BobyqaPolishesTheSwarmsBestWithinItsBudgetAndIsObservedChunkByChunk) {
  const CountingRosenbrock problem(3);
  PsoOptions pso;
  pso.particles = 20;
  pso.iterations = 10;
  pso.threads = 2;
  const OptimiserResult alone = Pso(pso).run(problem, 5);
  problem.calls = 0;
  PolishOptions polish;
  polish.method = "bobyqa";
  std::size_t observed = 0;
  const Polished hybrid(std::make_unique<Pso>(pso), polish, 300, 20);
  EXPECT_EQ(hybrid.plannedIterations(), 10u + 15u);
  EXPECT_EQ(hybrid.name(), "pso+bobyqa");
  const OptimiserResult r = hybrid.run(problem, 5, [&](const OptimiserIteration& it) {
    ++observed;
    EXPECT_EQ(it.iteration, observed);
  });
  EXPECT_EQ(observed, r.history.size());
  // The swarm's part is the swarm alone, to the bit; the polish only improves on it.
  for (std::size_t k = 0; k < alone.history.size(); ++k) EXPECT_EQ(r.history[k].positions, alone.history[k].positions);
  EXPECT_LT(r.best_fitness, alone.best_fitness * 1e-3);
  EXPECT_EQ(r.evaluations, 200u + 300u);  // the whole share, restarts included
  EXPECT_EQ(problem.calls.load(), r.evaluations);
  EXPECT_EQ(r.history.back().evaluations, r.evaluations);
  EXPECT_EQ(r.best_fitness, r.history.back().global_best_fitness);
  // Deterministic: the same seed gives the same polish.
  EXPECT_TRUE(sameRun(r, hybrid.run(problem, 5)));
}

TEST(PolishTest, EveryMethodSpendsItsShareExactlyAndKeepsTheBetterPoint) {
  for (const PolishMethod& m : polishMethods()) {
    if (m.name == "none") continue;
    const CountingRosenbrock problem(3);
    PagmoOptions global;
    global.generations = 4;
    PolishOptions polish;
    polish.method = m.name;
    const OptimiserResult before = PagmoOptimiser(global).run(problem, 2);
    problem.calls = 0;
    const OptimiserResult r = Polished(std::make_unique<PagmoOptimiser>(global), polish, 40, 10).run(problem, 2);
    EXPECT_EQ(r.evaluations, before.evaluations + 40) << m.name;
    EXPECT_EQ(problem.calls.load(), r.evaluations) << m.name;
    EXPECT_LE(r.best_fitness, before.best_fitness) << m.name;
  }
}

TEST(PolishTest, AMethodThatConvergesEarlyStartsAgainUntilItsShareIsSpent) {
  // A bowl that a simplex solves to round-off in far fewer than 2000 simulations.
  struct Bowl : Problem {
    std::size_t dimension() const override { return 2; }
    Bounds bounds() const override { return {{-1.0, -1.0}, {1.0, 1.0}}; }
    double fitness(std::span<const double> x) const override { return x[0] * x[0] + 2 * x[1] * x[1]; }
  };
  PagmoOptions global;
  global.generations = 1;
  PolishOptions polish;
  polish.method = "bobyqa";
  const OptimiserResult r = Polished(std::make_unique<PagmoOptimiser>(global), polish, 2000, 10).run(Bowl(), 1);
  EXPECT_LT(r.best_fitness, 1e-12);
  EXPECT_EQ(r.evaluations, 20u + 2000u);  // one pass converges in a few dozen: the restarts spend the rest
  EXPECT_EQ(r.status, OptimiserStatus::Completed);
}

TEST(PolishTest, AnObserversExceptionDuringThePolishReachesTheCaller) {
  PagmoOptions global;
  global.generations = 1;
  PolishOptions polish;
  polish.method = "neldermead";
  const Polished hybrid(std::make_unique<PagmoOptimiser>(global), polish, 100, 10);
  std::size_t seen = 0;
  try {
    (void)hybrid.run(CountingRosenbrock(3), 1, [&](const OptimiserIteration&) {
      if (++seen == 4) throw std::runtime_error("observer gave up");
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "observer gave up");  // not NLopt's "nlopt failure"
  }
  EXPECT_EQ(seen, 4u);
}

TEST(PolishTest, AStopDuringThePolishEndsItWithinOneSimulation) {
  CountingRosenbrock problem(3);
  std::stop_source stop;
  problem.stop = &stop;
  PagmoOptions global;
  global.generations = 4;  // 50 simulations
  global.threads = 1;
  problem.stop_at = 50 + 7;
  PolishOptions polish;
  polish.method = "neldermead";
  const OptimiserResult r =
      Polished(std::make_unique<PagmoOptimiser>(global), polish, 100, 10).run(problem, 1, {}, stop.get_token());
  EXPECT_EQ(r.status, OptimiserStatus::Cancelled);
  EXPECT_EQ(problem.calls.load(), 57u);
  EXPECT_EQ(r.evaluations, 57u);
}

TEST(PolishTest, InvalidPolishOptionsNameTheField) {
  PolishOptions p;
  p.method = "praxis";
  EXPECT_EQ(testing::invalidArgumentMessage([&] { p.validate(); }),
            "polish: expected none, bobyqa, neldermead, sbplx or cobyla, got 'praxis'");
  p = {};
  p.share = 1.0;
  EXPECT_EQ(testing::invalidArgumentMessage([&] { p.validate(); }),
            "polish_share: expected a fraction of the budget in [0, 1), got 1");
  p = {};
  p.initial_step = NAN;
  EXPECT_EQ(testing::invalidArgumentMessage([&] { p.validate(); }),
            "polish_step: expected a fraction of each range in (0, 0.5), got nan");
  p.initial_step = 0.5;  // BOBYQA refuses half the range
  EXPECT_EQ(testing::invalidArgumentMessage([&] { p.validate(); }),
            "polish_step: expected a fraction of each range in (0, 0.5), got 0.5");
  p.initial_step = 0.1;
  p.share = 0.25;
  p.method = "bobyqa";
  EXPECT_EQ(p.evaluations(2500), 625u);
  p.method = "none";
  EXPECT_EQ(p.evaluations(2500), 0u);
}

}  // namespace
}  // namespace wmr
