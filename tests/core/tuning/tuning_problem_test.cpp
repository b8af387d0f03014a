#include "tuning/tuning_problem.hpp"
#include "common/value_check.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/paper_cases.hpp"
#include "tuning/optimisers.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr {
namespace {

using testing::loadPaperCase;
using testing::simulate;

ControllerParams paramsOf(const Gains& g) { return {g, FractionalParams{}}; }

TEST(TuningProblemTest, MaskBindsGainsToPointsAndKeepsTheRest) {
  TuningOptions o;
  o.mask = {false, false, false, true, false, false, true, true, true};  // k1, k4 (λ, μ: fopid only)
  const TuningProblem p({loadPaperCase("circle-1")}, o);
  EXPECT_EQ(p.dimension(), 2u);
  const ControllerParams g = p.paramsFor(std::vector<double>{0.7, 9.0});
  EXPECT_EQ(g.gains.k1, 0.7);
  EXPECT_EQ(g.gains.k4, 9.0);
  EXPECT_EQ(g.gains.k2, Gains{}.k2);
  EXPECT_EQ(p.pointFor(g), (Point{0.7, 9.0}));
  const Bounds b = p.bounds();
  EXPECT_EQ(b.lower, (Point{o.bounds.lower[3], o.bounds.lower[6]}));
}

TEST(TuningProblemTest, OnlyTheParametersTheControllerReadsAreTuned) {
  Scenario s = loadPaperCase("circle-1");
  const std::vector<std::pair<std::string, std::size_t>> expected = {
      {"paper-pid", 7}, {"fopid", 9}, {"velocity-pid", 6}, {"computed-torque", 4}, {"kinematic", 3}};
  for (const auto& [controller, dimension] : expected) {
    s.controller = builtinRegistry().controller(controller);
    EXPECT_EQ(TuningProblem({s}, TuningOptions{}).dimension(), dimension) << controller;
  }
  s.controller = builtinRegistry().controller("fopid");
  TuningOptions o;
  o.mask = {false, false, false, false, false, false, false, true, true};  // λ and μ only
  const TuningProblem p({s}, o);
  EXPECT_EQ(p.tunedIndices(), (std::vector<std::size_t>{ControllerParams::kLambda, ControllerParams::kMu}));
  EXPECT_EQ(p.paramsFor(std::vector<double>{0.6, 1.3}).fractional, (FractionalParams{0.6, 1.3, 1000}));
  s.controller = builtinRegistry().controller("kinematic");
  EXPECT_THROW(TuningProblem({s}, o), std::invalid_argument) << "λ and μ mean nothing to the kinematic controller";
}

TEST(TuningProblemTest, FitnessForFixedGainsEqualsTheReportsObjective) {
  for (const std::string obj : {"itae", "mse", "iae", "ise"}) {
    TuningOptions o;
    o.objective = obj;
    o.effort_weight = 0.5;
    const Scenario s = loadPaperCase("infinity-2");
    const TuningProblem p({s}, o);
    const RunSummary run = simulate(s);
    const TrackingMetrics& m = run.metrics;
    const double base = obj == "itae" ? m.itae : obj == "mse" ? m.mse_x + m.mse_y + m.mse_theta : obj == "iae" ? m.iae : m.ise;
    EXPECT_DOUBLE_EQ(p.fitness(p.pointFor(paramsOf(s.gains))), base + 0.5 * m.control_effort) << obj;
  }
}

TEST(TuningProblemTest, JointFitnessIsTheSumOverCases) {
  const Scenario a = loadPaperCase("circle-1"), b = loadPaperCase("line-2");
  const TuningProblem joint({a, b}, TuningOptions{});
  const TuningProblem only_a({a}, TuningOptions{}), only_b({b}, TuningOptions{});
  const Point x = joint.pointFor(paramsOf(a.gains));
  EXPECT_DOUBLE_EQ(joint.fitness(x), only_a.fitness(x) + only_b.fitness(x));
}

TEST(TuningProblemTest, DivergedRunsRankBelowFiniteOnesAndLongerSurvivalRanksBetter) {
  Scenario s = loadPaperCase("line-1");
  TuningOptions o;
  const TuningProblem p({s}, o);
  Gains early = s.gains, late = s.gains;
  early.k1 = 5.0;  // diverges at 0.23 s
  late.k1 = 1.0;   // diverges later (at 4.55 s)
  const double f_ok = p.fitness(p.pointFor(paramsOf(s.gains)));
  const double f_early = p.fitness(p.pointFor(paramsOf(early)));
  const double f_late = p.fitness(p.pointFor(paramsOf(late)));
  s.gains = early;
  const RunSummary r_early = simulate(s);
  s.gains = late;
  const RunSummary r_late = simulate(s);
  ASSERT_EQ(r_early.status, RunStatus::Diverged);
  ASSERT_EQ(r_late.status, RunStatus::Diverged);
  ASSERT_LT(*r_early.diverged_at_s, *r_late.diverged_at_s);
  EXPECT_LT(f_ok, kDivergedScore);
  EXPECT_GE(f_late, kDivergedScore);
  EXPECT_LT(f_late, f_early);
  EXPECT_DOUBLE_EQ(f_early, kDivergedScore + (60.0 - *r_early.diverged_at_s));
}

TEST(TuningProblemTest, TargetObjectiveLeavesOutChannelsBelowTheirFloorAndHoldsThemDown) {
  TuningOptions o;
  o.objective = "target";
  const Scenario s = loadPaperCase("infinity-1");
  const TuningProblem p({s}, o);
  ASSERT_EQ(p.targets().size(), 1u);
  const TargetChannels& t = p.targets()[0];
  // e_y(0) = 0 − 0.3: floor = 0.09 / (500 + 1); the paper's 3.65e-5 lies below it.
  EXPECT_DOUBLE_EQ(t.floor.y, 0.09 / 501.0);
  EXPECT_EQ(t.floor.x, 0.0);
  EXPECT_FALSE(t.included[1]);
  EXPECT_TRUE(t.included[0]);
  EXPECT_TRUE(t.included[2]);
  const RunSummary base = simulate(s);
  EXPECT_EQ(t.hold.y, base.metrics.mse_y);
  // The score is the largest ratio, with the left-out channel against its hold level.
  const double expected = std::max({base.metrics.mse_x / t.target.x, base.metrics.mse_y / t.hold.y,
                                    base.metrics.mse_theta / t.target.theta});
  EXPECT_DOUBLE_EQ(p.fitness(p.pointFor(paramsOf(s.gains))), expected);
}

TEST(TuningProblemTest, AnUnknownObjectiveIsRejectedWithTheChoices) {
  TuningOptions o;
  o.objective = "speed";
  EXPECT_EQ(testing::invalidArgumentMessage([&] { TuningProblem({loadPaperCase("circle-1")}, o); }),
            "objective: expected itae, mse, iae, ise or target, got 'speed'");
}

TEST(TuningProblemTest, TargetObjectiveNeedsTargets) {
  Scenario s = loadPaperCase("circle-1");
  s.paper_mse.reset();
  TuningOptions o;
  o.objective = "target";
  EXPECT_EQ(testing::invalidArgumentMessage([&] { TuningProblem({s}, o); }),
            "circle-1: objective target needs target_mse (or paper_mse) in the scenario");
}

TEST(TuningProblemTest, InvalidBoundsAndEmptyMaskAreRejected) {
  TuningOptions o;
  o.bounds.lower[4] = 0.0;  // k2
  EXPECT_EQ(testing::invalidArgumentMessage([&] { TuningProblem({loadPaperCase("circle-1")}, o); }),
            "bounds.k2 lower: expected a number > 0, got 0");
  o = TuningOptions{};
  o.bounds.lower[0] = 3.0;  // Kp
  o.bounds.upper[0] = 2.0;
  EXPECT_EQ(testing::invalidArgumentMessage([&] { TuningProblem({loadPaperCase("circle-1")}, o); }),
            "bounds.Kp: expected lower < upper, got 3:2");
  o = TuningOptions{};
  o.mask.fill(false);
  EXPECT_THROW(TuningProblem({loadPaperCase("circle-1")}, o), std::invalid_argument);
}

TEST(TuningProblemTest, AShortTuningRunImprovesOnItsStart) {
  PsoOptions pso;
  pso.particles = 12;
  pso.iterations = 6;
  pso.threads = 2;
  const Scenario s = loadPaperCase("circle-2");
  const TuningRecord r = tuneGains({s}, testing::requestWith(pso));
  const TuningProblem p({s}, TuningOptions{});
  const double start = p.fitness(p.pointFor(paramsOf(s.gains)));
  EXPECT_EQ(r.result.history.front().positions.front(), p.pointFor(paramsOf(s.gains)));  // the start gains are in the swarm
  EXPECT_LT(r.result.best_fitness, start);
  EXPECT_EQ(r.best_history.size(), 6u);
  EXPECT_DOUBLE_EQ(p.fitness(p.pointFor(r.best)), r.result.best_fitness);
}

TEST(TuningProblemTest, TuningIsDeterministicAcrossThreadCounts) {
  PsoOptions pso;
  pso.particles = 10;
  pso.iterations = 4;
  const Scenario s = loadPaperCase("line-1");
  pso.threads = 1;
  const TuningRecord one = tuneGains({s}, testing::requestWith(pso, 7));
  pso.threads = 2;
  const TuningRecord two = tuneGains({s}, testing::requestWith(pso, 7));
  EXPECT_EQ(one.best, two.best);
  EXPECT_EQ(one.result.best_fitness, two.result.best_fitness);
  for (std::size_t k = 0; k < one.result.history.size(); ++k)
    EXPECT_EQ(one.result.history[k].fitness, two.result.history[k].fitness);
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

TEST(TuningProblemTest, FitnessTextNeverShowsADivergedRunsScore) {
  EXPECT_EQ(fitnessText(kDivergedScore + 12.5), "diverged");
  EXPECT_EQ(fitnessText(kDivergedScore), "diverged");
  EXPECT_EQ(fitnessText(0.0123), formatScientific(0.0123));
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

TEST(TuningRegistriesTest, EveryObjectiveAndOptimiserEntryIsCompleteAndFoundByItsName) {
  for (const ObjectiveType& o : objectives()) {
    EXPECT_FALSE(o.description.empty()) << o.name;
    EXPECT_TRUE(static_cast<bool>(o.score)) << o.name;
    EXPECT_EQ(&objectiveNamed(o.name, "objective"), &o);
  }
  for (const OptimiserType& o : optimisers()) {
    EXPECT_TRUE(o.make && o.settings && o.budget && o.evaluations && o.generation_size) << o.name;
    EXPECT_FALSE(o.description.empty()) << o.name;
    EXPECT_EQ(&optimiserNamed(o.name, "optimiser"), &o);
    TuningRequest r;
    r.optimiser = o.name;
    EXPECT_EQ(o.evaluations(r), 2500u) << o.name << ": every default spends the paper's budget";
  }
  EXPECT_EQ(optimisers().front().budget(TuningRequest{}), "paper 50 × 50");
  EXPECT_EQ(testing::invalidArgumentMessage([] { (void)optimiserNamed("cma-es", "optimiser"); }),
            "optimiser: expected one of pso, cmaes, de, sade or pagmo-pso, got 'cma-es'");
}

TEST(TuningRegistriesTest, APolishTakesItsShareOfTheSameBudgetInWholeGenerations) {
  TuningRequest r;
  EXPECT_EQ(settingsText(r), optimisers().front().settings(r));  // no polish: as before
  EXPECT_EQ(budgetText(r), "paper 50 × 50");
  EXPECT_EQ(methodText(r), "pso paper");
  r.polish.method = "bobyqa";
  r.polish.share = 0.2;
  const std::unique_ptr<Optimiser> hybrid = makeOptimiser(r, Point(7, 1.0));
  EXPECT_EQ(hybrid->name(), "pso+bobyqa");
  EXPECT_EQ(hybrid->plannedIterations(), 40u + 10u);  // 40 × 50 swarm, then 500 polished 50 at a time
  EXPECT_NE(settingsText(r).find("50 particles × 40 iterations"), std::string::npos) << settingsText(r);
  EXPECT_NE(settingsText(r).find("then bobyqa on the last 500 simulations (20 % of 2500)"), std::string::npos);
  EXPECT_EQ(budgetText(r), "paper 50 × 50 + bobyqa 20 %");
  // CMA-ES of 12 members plans 208 whole generations (2496 simulations); 80 % of that is 1997, so
  // 166 generations (1992) and the polish has the other 504, reported 12 at a time (42 records).
  r.optimiser = "cmaes";
  r.optimiser_options = {{"members", 12}};
  EXPECT_EQ(makeOptimiser(r, Point(7, 1.0))->plannedIterations(), 166u + 42u);
  EXPECT_NE(settingsText(r).find("cmaes, 12 members × 166 generations, sigma0 = 0.5, then bobyqa on the last 504 "
                                 "simulations (20 % of 2496)"),
            std::string::npos)
      << settingsText(r);
  EXPECT_EQ(methodText(r), "cmaes + bobyqa (20 %)");
  EXPECT_EQ(resolvedOptions(r), (OptionValues{{"evaluations", 2500}, {"members", 12}, {"sigma0", 0.5}}));
  r.optimiser_options = {{"sigma", 0.5}};
  EXPECT_EQ(testing::invalidArgumentMessage([&] { validateOptimiserChoice(r); }),
            "optimiser_options: expected one of members, evaluations or sigma0, got 'sigma'");
  r.optimiser_options = {{"members", 20}, {"evaluations", 10}};
  EXPECT_EQ(testing::invalidArgumentMessage([&] { validateOptimiserChoice(r); }),
            "optimiser_options.evaluations: expected at least the members (20), got 10");
}

TEST(TuningRegistriesTest, EveryOptimiserTunesACaseTheSameWithOneOrTwoThreadsWithinItsBudget) {
  const Scenario s = testing::loadPaperCase("circle-1");
  for (const OptimiserType& o : optimisers()) {
    TuningRequest r;
    r.optimiser = o.name;
    if (o.name == "pso") {
      r.pso.particles = 10;
      r.pso.iterations = 6;
    } else {
      r.optimiser_options = {{"members", 10}, {"evaluations", 60}};
    }
    r.polish.method = "neldermead";
    r.polish.share = 0.3;
    r.pso.threads = 1;
    const TuningRecord one = tuneGains({s}, r);
    r.pso.threads = 2;
    const TuningRecord two = tuneGains({s}, r);
    EXPECT_EQ(one.result.evaluations, 60u) << o.name;
    EXPECT_EQ(one.best, two.best) << o.name;
    EXPECT_EQ(one.result.best_fitness, two.result.best_fitness) << o.name;
    EXPECT_EQ(one.best_history, two.best_history) << o.name;
    EXPECT_EQ(one.result.history.size(), one.planned_iterations) << o.name;
    // The scenario's gains open the first population: nothing tuned scores worse than them.
    EXPECT_EQ(one.result.history.front().positions.front(), TuningProblem({s}, r.tuning).pointFor(one.start)) << o.name;
  }
}

}  // namespace
}  // namespace wmr
