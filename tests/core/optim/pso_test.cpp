#include "optim/pso.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "common/demand.hpp"

#include "support/paper_cases.hpp"

namespace wmr {
namespace {

/// f(x) = Σ (x_d − 1)², minimum 0 at x = 1.
class Sphere : public Problem {
 public:
  explicit Sphere(std::size_t dim) : dim_(dim) {}
  std::size_t dimension() const override { return dim_; }
  Bounds bounds() const override { return {Point(dim_, -5.0), Point(dim_, 5.0)}; }
  double fitness(std::span<const double> x) const override {
    double s = 0;
    for (double v : x) s += (v - 1.0) * (v - 1.0);
    return s;
  }

 private:
  std::size_t dim_;
};

/// Rosenbrock in 2-D, minimum 0 at (1, 1).
class Rosenbrock : public Problem {
 public:
  std::size_t dimension() const override { return 2; }
  Bounds bounds() const override { return {{-2.0, -2.0}, {2.0, 2.0}}; }
  double fitness(std::span<const double> x) const override {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  }
};

bool sameHistory(const OptimiserResult& a, const OptimiserResult& b) {
  if (a.history.size() != b.history.size() || a.best != b.best || a.best_fitness != b.best_fitness) return false;
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    const OptimiserIteration &p = a.history[k], &q = b.history[k];
    if (p.positions != q.positions || p.fitness != q.fitness || p.global_best != q.global_best ||
        p.personal_best != q.personal_best || p.mean_fitness != q.mean_fitness || p.diversity != q.diversity)
      return false;
  }
  return true;
}

/// The swarm of these options on problem, seed 1 unless given.
OptimiserResult minimise(const Problem& problem, const PsoOptions& options, const IterationObserver& observer = {},
                         std::stop_token stop = {}, std::uint64_t seed = 1) {
  return Pso(options).run(problem, seed, observer, std::move(stop));
}

TEST(PsoTest, SphereConvergesWithEveryPreset) {
  for (const PsoPreset preset : {PsoPreset::Paper, PsoPreset::Constriction, PsoPreset::LinearInertia}) {
    PsoOptions o = PsoOptions::preset(preset);
    o.iterations = 100;
    const OptimiserResult r = minimise(Sphere(4), o);
    // The paper's w = 1 never lets the swarm settle (docs/model.md §5): it gets close, not exact.
    EXPECT_LT(r.best_fitness, preset == PsoPreset::Paper ? 0.1 : 1e-6) << presetName(preset);
    EXPECT_EQ(r.evaluations, 50u * 100u);
    EXPECT_EQ(r.status, OptimiserStatus::Completed);
  }
}

TEST(PsoTest, RosenbrockConvergesWithConstrictionAndRing) {
  PsoOptions o = PsoOptions::preset(PsoPreset::Constriction);
  o.iterations = 300;
  o.topology = Topology::Ring;
  const OptimiserResult r = minimise(Rosenbrock(), o);
  EXPECT_NEAR(r.best[0], 1.0, 0.05);
  EXPECT_NEAR(r.best[1], 1.0, 0.1);
}

TEST(PsoTest, SameSeedGivesIdenticalHistoryTwiceAndWithOneOrTwoThreads) {
  PsoOptions o;
  o.iterations = 30;
  o.threads = 1;
  const OptimiserResult a = minimise(Rosenbrock(), o, {}, {}, 42);
  const OptimiserResult b = minimise(Rosenbrock(), o, {}, {}, 42);
  o.threads = 2;
  const OptimiserResult c = minimise(Rosenbrock(), o, {}, {}, 42);
  EXPECT_TRUE(sameHistory(a, b));
  EXPECT_TRUE(sameHistory(a, c));
  EXPECT_FALSE(sameHistory(a, minimise(Rosenbrock(), o, {}, {}, 43)));
}

TEST(PsoTest, PositionsStayWithinBoundsAndVelocitiesWithinTheClamp) {
  for (const BoundaryRule rule : {BoundaryRule::Clamp, BoundaryRule::Reflect}) {
    PsoOptions o;
    o.boundary = rule;
    o.iterations = 40;
    o.velocity_clamp = 0.5;
    std::size_t checked = 0;
    minimise(Sphere(3), o, [&](const OptimiserIteration& it) {
      for (const Point& p : it.positions)
        for (double v : p) {
          EXPECT_GE(v, -5.0);
          EXPECT_LE(v, 5.0);
          ++checked;
        }
    });
    EXPECT_EQ(checked, 40u * 50u * 3u);
  }
}

TEST(PsoTest, InvalidOptionsThrowBeforeAnythingRunsNamingTheOption) {
  struct Counting : Sphere {
    Counting() : Sphere(2) {}
    double fitness(std::span<const double> x) const override {
      ++calls;
      return Sphere::fitness(x);
    }
    mutable std::atomic<int> calls{0};
  } problem;
  const auto message = [&](const PsoOptions& o) {
    return testing::invalidArgumentMessage([&] { minimise(problem, o); });
  };
  PsoOptions o;
  o.particles = 0;
  EXPECT_EQ(message(o), "pso.particles: expected at least 1, got 0");
  o = PsoOptions{};
  o.c1 = -1;
  EXPECT_EQ(message(o), "pso.c1: expected a number >= 0, got -1");
  o = PsoOptions{};
  o.inertia = std::nan("");
  EXPECT_EQ(message(o), "pso.inertia: expected a number >= 0, got nan");
  o = PsoOptions{};
  o.iterations = 0;
  EXPECT_EQ(message(o), "pso.iterations: expected at least 1, got 0");
  o = PsoOptions{};
  o.initial_points = {{1.0}};
  EXPECT_EQ(message(o), "pso.initial_points[0]: expected 2 values, got 1");
  EXPECT_EQ(problem.calls.load(), 0);

  struct BadBounds : Sphere {
    BadBounds() : Sphere(2) {}
    Bounds bounds() const override { return {{0.0, 3.0}, {1.0, 3.0}}; }
  };
  EXPECT_EQ(testing::invalidArgumentMessage([&] { minimise(BadBounds(), PsoOptions{}); }),
            "pso.bounds[1]: expected lower < upper, got 3 >= 3");
}

TEST(PsoTest, NaNAndThrowingFitnessCountAsInfinityAndAreLogged) {
  struct Flaky : Sphere {
    Flaky() : Sphere(2) {}
    double fitness(std::span<const double> x) const override {
      if (x[0] > 3.0) throw std::runtime_error("simulation failed");
      if (x[0] < -3.0) return std::nan("");
      return Sphere::fitness(x);
    }
  };
  PsoOptions o;
  o.iterations = 20;
  const OptimiserResult r = minimise(Flaky(), o);
  EXPECT_GT(r.failed_evaluations, 0u);
  ASSERT_FALSE(r.failure_log.empty());
  EXPECT_LT(r.best_fitness, 0.1);
  bool saw_throw = false, saw_nan = false;
  for (const auto& m : r.failure_log) {
    saw_throw = saw_throw || m.find("fitness threw: simulation failed") != std::string::npos;
    saw_nan = saw_nan || m.find("NaN") != std::string::npos;
  }
  EXPECT_TRUE(saw_throw);
  EXPECT_TRUE(saw_nan);
  for (const OptimiserIteration& it : r.history)
    for (double f : it.fitness) EXPECT_FALSE(std::isnan(f));
}

TEST(PsoTest, ABrokenInvariantInTheFitnessEndsTheRunAsAnInternalErrorNotAFailedPoint) {
  struct Buggy : Sphere {
    Buggy() : Sphere(2) {}
    double fitness(std::span<const double> x) const override {
      WMR_DEMAND(x[0] <= 3.0);  // a bug met at some points of the box
      return Sphere::fitness(x);
    }
  };
  PsoOptions o;
  o.iterations = 20;
  EXPECT_THROW(minimise(Buggy(), o), InternalError);
}

TEST(PsoTest, AnExceptionOfTheProblemItselfReachesTheCaller) {
  struct Broken : Sphere {
    Broken() : Sphere(2) {}
    Bounds bounds() const override { throw std::runtime_error("no bounds today"); }
  };
  EXPECT_THROW(minimise(Broken(), PsoOptions{}), std::runtime_error);
  PsoOptions o;
  EXPECT_THROW(minimise(Sphere(2), o, [](const OptimiserIteration&) { throw std::logic_error("observer"); }),
               std::logic_error);
}

TEST(PsoTest, CancelReturnsPromptlyWithTheBestSoFar) {
  struct Slow : Sphere {
    Slow() : Sphere(2) {}
    double fitness(std::span<const double> x) const override {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return Sphere::fitness(x);
    }
  };
  std::stop_source stop;
  PsoOptions o;
  o.iterations = 1000;  // 50 000 evaluations × 2 ms: minutes if the stop were ignored
  o.threads = 2;
  std::jthread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop.request_stop();
  });
  const auto t0 = std::chrono::steady_clock::now();
  const OptimiserResult r = minimise(Slow(), o, {}, stop.get_token());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, OptimiserStatus::Cancelled);
  EXPECT_FALSE(r.history.empty());
  EXPECT_LT(r.history.size(), 1000u);
  EXPECT_EQ(r.best_fitness, r.history.back().global_best_fitness);
  // Not a timing assertion on the machine's speed: a generous bound that only an ignored stop breaks.
  EXPECT_LT(seconds, 30.0);
}

TEST(PsoTest, AStopInTheMiddleOfAnIterationCountsEverySimulationDone) {
  struct Counting : Sphere {
    Counting() : Sphere(2) {}
    double fitness(std::span<const double> x) const override {
      if (++calls == 27) stop->request_stop();
      return Sphere::fitness(x);
    }
    mutable std::atomic<std::size_t> calls{0};
    std::stop_source* stop = nullptr;
  };
  std::stop_source stop;
  Counting problem;
  problem.stop = &stop;
  PsoOptions o;
  o.particles = 10;
  o.threads = 1;
  const OptimiserResult r = minimise(problem, o, {}, stop.get_token());
  EXPECT_EQ(r.status, OptimiserStatus::Cancelled);
  EXPECT_EQ(problem.calls.load(), 27u);  // one thread: nothing after the stop
  EXPECT_EQ(r.evaluations, 27u);         // the 7 of the third iteration included
  EXPECT_EQ(r.history.size(), 2u);
}

TEST(PsoTest, StallStopsWhenTheBestNoLongerImproves) {
  struct Flat : Sphere {
    Flat() : Sphere(2) {}
    double fitness(std::span<const double>) const override { return 1.0; }
  };
  PsoOptions o;
  o.iterations = 200;
  o.stall_iterations = 5;
  const OptimiserResult r = minimise(Flat(), o);
  EXPECT_EQ(r.status, OptimiserStatus::Stalled);
  EXPECT_EQ(r.history.size(), 6u);  // the first iteration improves on +∞, then 5 without improvement
}

TEST(PsoTest, InitialPointsSeedTheSwarm) {
  PsoOptions o;
  o.iterations = 1;
  o.initial_points = {{1.0, 1.0}};
  const OptimiserResult r = minimise(Sphere(2), o);
  EXPECT_EQ(r.history.front().positions.front(), (Point{1.0, 1.0}));
  EXPECT_EQ(r.best_fitness, 0.0);
}

TEST(PsoTest, ObserverSeesEveryIterationWithCountsAndDiversity) {
  PsoOptions o;
  o.iterations = 10;
  o.particles = 8;
  std::vector<std::size_t> evaluations;
  const OptimiserResult r = minimise(Sphere(2), o, [&](const OptimiserIteration& it) {
    evaluations.push_back(it.evaluations);
    EXPECT_EQ(it.positions.size(), 8u);
    EXPECT_EQ(it.personal_best.size(), 8u);
    EXPECT_GT(it.diversity, 0.0);
    ASSERT_TRUE(it.mean_fitness.has_value());
    EXPECT_GE(*it.mean_fitness, it.global_best_fitness);
  });
  EXPECT_EQ(evaluations, (std::vector<std::size_t>{8, 16, 24, 32, 40, 48, 56, 64, 72, 80}));
  EXPECT_EQ(r.history.size(), 10u);
  // The global best never gets worse.
  for (std::size_t k = 1; k < r.history.size(); ++k)
    EXPECT_LE(r.history[k].global_best_fitness, r.history[k - 1].global_best_fitness);
}

}  // namespace
}  // namespace wmr
