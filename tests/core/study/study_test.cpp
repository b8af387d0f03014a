// Populations, Monte Carlo evaluation and robust tuning (docs/model.md §11).
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "scenario/case_run.hpp"
#include "study/monte_carlo.hpp"
#include "study/population.hpp"
#include "study/robust_tuning.hpp"
#include "support/paper_cases.hpp"
#include "tuning/tuning_problem.hpp"

namespace wmr {
namespace {

using testing::invalidArgumentMessage;
using testing::loadPaperCase;

Scenario withUncertainty(Scenario s, const std::string& uncertainty_json) {
  nlohmann::json j = scenarioToJson(s);
  j["uncertainty"] = parseJsonText(uncertainty_json);
  return scenarioFromJson(j);
}

/// circle-1 on a plant whose mass and inertia are known within ±20 %.
Scenario uncertainCircle(std::size_t samples = 32, const std::string& sampling = "sobol") {
  return withUncertainty(loadPaperCase("circle-1"),
                         R"({"samples": )" + std::to_string(samples) + R"(, "seed": 3, "sampling": ")" + sampling +
                             R"(", "parameters": [{"key": "plant.robot.mass_kg", "relative": 0.2},
                              {"key": "plant.robot.inertia_c_kgm2", "relative": 0.2}]})");
}

TEST(UncertaintyIoTest, TheScenarioFileRoundTripsItsUncertainty) {
  const Scenario s = withUncertainty(loadPaperCase("line-1"), R"({"samples": 10, "seed": 4, "sampling": "lhs",
      "parameters": [{"key": "robot.mass_kg", "relative": 0.1},
                     {"key": "plant.robot.half_track_m", "uniform": [0.07, 0.08]},
                     {"key": "initial.theta_rad", "normal": 0.05, "lower": -0.1, "upper": 0.1},
                     {"key": "trajectory.speed_mps", "normal": 0.01, "mean": 0.2}]})");
  ASSERT_TRUE(s.uncertainty);
  EXPECT_EQ(s.uncertainty->samples, 10u);
  EXPECT_EQ(s.uncertainty->sampling, SamplingMethod::LatinHypercube);
  ASSERT_EQ(s.uncertainty->parameters.size(), 4u);
  EXPECT_EQ(s.uncertainty->parameters[1].distribution.kind, Distribution::Kind::Uniform);
  EXPECT_EQ(s.uncertainty->parameters[3].distribution.mean, 0.2);
  const Scenario back = scenarioFromJson(scenarioToJson(s));
  EXPECT_EQ(back.uncertainty, s.uncertainty);
}

TEST(UncertaintyIoTest, AKeyThatIsNotANumberOfTheScenarioIsRefusedNamingIt) {
  const Scenario c = loadPaperCase("circle-1");
  const auto message = [&](const std::string& json) {
    return invalidArgumentMessage([&] { (void)withUncertainty(c, json); });
  };
  EXPECT_NE(message(R"({"parameters": [{"key": "robot.mas_kg", "relative": 0.1}]})")
                .find("uncertainty.parameters.robot.mas_kg: expected a number this scenario sets"),
            std::string::npos);
  EXPECT_NE(message(R"({"parameters": [{"key": "plant.friction.coulomb_Nm", "relative": 0.1}]})")
                .find("plant.friction"),
            std::string::npos);
  EXPECT_NE(message(R"({"parameters": [{"key": "simulation.duration_s", "relative": 0.1}]})")
                .find("the timing and the gains are not sampled"),
            std::string::npos);
  EXPECT_NE(message(R"({"parameters": [{"key": "robot.mass_kg", "relative": 0.1, "normal": 1}]})")
                .find("uncertainty.parameters[0]: expected exactly one of"),
            std::string::npos);
  EXPECT_NE(message(R"({"parameters": [{"key": "robot.mass_kg", "uniform": [1]}]})")
                .find("uncertainty.parameters[0].uniform: expected [lower, upper]"),
            std::string::npos);
  EXPECT_NE(message(R"({"samples": 0.5, "parameters": [{"key": "robot.mass_kg", "relative": 0.1}]})")
                .find("uncertainty.samples"),
            std::string::npos);
  EXPECT_NE(message(R"({"parameters": [{"key": "robot.mass_kg", "relativ": 0.1}]})").find("relativ"),
            std::string::npos);
}

TEST(PopulationTest, EachSampleCarriesItsValuesItsOwnNoiseSeedAndNoUncertainty) {
  Scenario s = uncertainCircle(16);
  s.plant.sensing = SensingParams{};
  s.plant.sensing->noise_x_m = 0.01;
  const Population p = samplePopulation(s);
  ASSERT_EQ(p.size(), 16u);
  EXPECT_EQ(p.keys, (std::vector<std::string>{"plant.robot.mass_kg", "plant.robot.inertia_c_kgm2"}));
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Scenario& q = p.scenarios[i];
    EXPECT_FALSE(q.uncertainty);
    ASSERT_TRUE(q.plant.robot);
    EXPECT_EQ(q.plant.robot->mass_kg, p.values[i][0]);
    EXPECT_EQ(q.plant.robot->inertia_c_kgm2, p.values[i][1]);
    EXPECT_EQ(q.plant.robot->half_track_m, s.robot.half_track_m);  // left out: the nominal value
    EXPECT_EQ(q.robot, s.robot);  // the controller's model is the nominal one
    EXPECT_GE(p.values[i][0], 0.8 * s.robot.mass_kg - 1e-15);
    EXPECT_LE(p.values[i][0], 1.2 * s.robot.mass_kg + 1e-15);
    EXPECT_EQ(q.plant.seed, sampleNoiseSeed(3, i));
    seeds.insert(q.plant.seed);
  }
  EXPECT_EQ(seeds.size(), 16u);
  // Another seed, another population.
  EXPECT_NE(samplePopulation(s, 16, 4).values, p.values);
}

TEST(PopulationTest, SamplingRobotKeyMovesThePlantsOwnRobotWhereItHasTheNominalValue) {
  Scenario s = loadPaperCase("circle-1");
  s.plant.robot = s.robot;
  s.plant.robot->mass_kg = 0.78;  // its own mass; the half track is the nominal one
  s = withUncertainty(s, R"({"samples": 8, "parameters": [{"key": "robot.half_track_m", "relative": 0.1},
                                                          {"key": "robot.mass_kg", "relative": 0.1}]})");
  const Population p = samplePopulation(s);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Scenario& q = p.scenarios[i];
    EXPECT_EQ(q.robot.half_track_m, p.values[i][0]);
    EXPECT_EQ(q.plant.robot->half_track_m, p.values[i][0]) << "follows the nominal robot";
    EXPECT_EQ(q.robot.mass_kg, p.values[i][1]);
    EXPECT_EQ(q.plant.robot->mass_kg, 0.78) << "a value of its own stays";
  }
}

TEST(PopulationTest, ASampleThatIsNoValidRobotIsReportedWithItsValues) {
  const Scenario s = withUncertainty(loadPaperCase("circle-1"),
                                     R"({"parameters": [{"key": "robot.mass_kg", "normal": 5.0}]})");
  const std::string m = invalidArgumentMessage([&] { (void)samplePopulation(s); });
  EXPECT_NE(m.find("circle-1: uncertainty sample "), std::string::npos) << m;
  EXPECT_NE(m.find("robot.mass_kg = -"), std::string::npos) << m;
  EXPECT_NE(m.find(": robot.mass_kg: expected"), std::string::npos) << m;
  EXPECT_NE(invalidArgumentMessage([&] { (void)samplePopulation(loadPaperCase("circle-1")); }).find("no uncertainty"),
            std::string::npos);
}

TEST(MonteCarloTest, TheResultIsTheSameAtAnyThreadCountAndEachRunIsItsSamplesOwn) {
  Scenario s = uncertainCircle(24);
  s.plant.disturbance = DisturbanceParams{};
  s.plant.disturbance->force_N.noise = DisturbanceProfile::Noise{0.02, 2.0};
  const Population p = samplePopulation(s);
  MonteCarloOptions one;
  one.threads = 1;
  one.kept_runs = 3;
  MonteCarloOptions three = one;
  three.threads = 3;
  const MonteCarloResult a = runMonteCarlo(p, s.params(), one), b = runMonteCarlo(p, s.params(), three);
  ASSERT_EQ(a.size(), 24u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.runs[i].metrics.mse_x, b.runs[i].metrics.mse_x) << i;
    EXPECT_EQ(a.runs[i].metrics.itae, b.runs[i].metrics.itae) << i;
    // Each run is what the sample simulates alone.
    if (i % 8 == 0) {
      EXPECT_EQ(a.runs[i].metrics.mse_theta, runCase(p.scenarios[i]).summary.metrics.mse_theta) << i;
    }
  }
  EXPECT_EQ(a.band.t, b.band.t);
  EXPECT_EQ(a.band.p95, b.band.p95);
  EXPECT_EQ(a.band.median, b.band.median);
  ASSERT_EQ(a.kept.size(), 3u);
  EXPECT_EQ(a.kept[2].samples.size(), s.simulation.sampleCount() + 1);
  ASSERT_TRUE(a.mse_x);
  EXPECT_EQ(a.mse_x->p95, b.mse_x->p95);
}

TEST(MonteCarloTest, ScoreDistributionsAndBandsAreTheHandComputedPercentiles) {
  // Type-7 percentiles of 1 … 5: p5 = 1.2, median 3, p95 = 4.8.
  const ScoreDistribution d = distributionOf({5, 1, 4, 2, 3});
  EXPECT_DOUBLE_EQ(d.mean, 3.0);
  EXPECT_DOUBLE_EQ(d.median, 3.0);
  EXPECT_DOUBLE_EQ(d.p5, 1.2);
  EXPECT_DOUBLE_EQ(d.p95, 4.8);
  EXPECT_DOUBLE_EQ(d.worst, 5.0);

  const Population p = samplePopulation(uncertainCircle(20));
  const MonteCarloResult r = runMonteCarlo(p, p.scenarios.front().params(), {.threads = 2, .kept_runs = 20});
  ASSERT_EQ(r.kept.size(), 20u);
  ASSERT_EQ(r.band.t.size(), r.kept.front().samples.size());
  for (const std::size_t k : {std::size_t{5}, std::size_t{77}, r.band.t.size() - 1}) {
    std::vector<double> e1;
    for (const RunLog& log : r.kept) e1.push_back(log.samples[k].x_r - log.samples[k].x);
    std::sort(e1.begin(), e1.end());
    EXPECT_DOUBLE_EQ(r.band.low(BandSignal::ErrorX)[k], sortedQuantile(e1, 0.05)) << k;
    EXPECT_DOUBLE_EQ(r.band.mid(BandSignal::ErrorX)[k], sortedQuantile(e1, 0.5)) << k;
    EXPECT_DOUBLE_EQ(r.band.high(BandSignal::ErrorX)[k], sortedQuantile(e1, 0.95)) << k;
    EXPECT_EQ(r.band.alive[k], 20u);
  }
  std::vector<double> mse;
  for (const RunSummary& run : r.runs) mse.push_back(run.metrics.mse_y);
  EXPECT_DOUBLE_EQ(r.mse_y->p95, distributionOf(mse).p95);
}

TEST(MonteCarloTest, ABandCentredOnTheNominalRobotContainsTheNominalRun) {
  const Scenario s = uncertainCircle(64);
  const MonteCarloResult r = runMonteCarlo(samplePopulation(s), s.params(), {.threads = 2});
  RunLog nominal;
  ASSERT_EQ(CaseAssembly(s).run(s.params(), &nominal).status, RunStatus::Ok);
  ASSERT_EQ(r.band.t.size(), nominal.samples.size());
  // Where a signal's sensitivity to the parameters passes through zero, the curvature alone moves
  // every sample to one side of the nominal value; the slack allows for that second-order term:
  // 1 % of the band's widest spread.
  std::size_t wide = 0;
  for (const BandSignal sig : {BandSignal::X, BandSignal::Y, BandSignal::ErrorX, BandSignal::ErrorY, BandSignal::E3}) {
    double widest = 0.0;
    for (std::size_t k = 0; k < r.band.t.size(); ++k) widest = std::max(widest, r.band.high(sig)[k] - r.band.low(sig)[k]);
    for (std::size_t k = 0; k < nominal.samples.size(); ++k) {
      const double v = bandValue(nominal.samples[k], sig), lo = r.band.low(sig)[k], hi = r.band.high(sig)[k];
      const double slack = 0.01 * widest;
      EXPECT_GE(v, lo - slack) << kBandSignalNames[static_cast<std::size_t>(sig)] << " at t = " << r.band.t[k];
      EXPECT_LE(v, hi + slack) << kBandSignalNames[static_cast<std::size_t>(sig)] << " at t = " << r.band.t[k];
      if (hi - lo > 1e-6) ++wide;
    }
  }
  EXPECT_GT(wide, nominal.samples.size());  // the band is a band, not a line
}

TEST(MonteCarloTest, DivergedRunsAreCountedLeftOutOfTheScoresAndNamed) {
  Scenario s = withUncertainty(loadPaperCase("circle-1"),
                               R"({"samples": 16, "parameters": [{"key": "plant.robot.mass_kg", "uniform": [0.5, 40]}]})");
  s.simulation.limits.max_position_error_m = 0.5;
  const MonteCarloResult r = runMonteCarlo(samplePopulation(s), s.params(), {.threads = 2});
  std::size_t diverged = 0;
  for (const RunSummary& run : r.runs) diverged += run.status != RunStatus::Ok;
  ASSERT_GT(diverged, 0u);
  ASSERT_LT(diverged, 16u);
  EXPECT_EQ(r.diverged, diverged);
  EXPECT_DOUBLE_EQ(r.divergenceRate(), static_cast<double>(diverged) / 16.0);
  const auto first = r.divergedSamples(2);
  ASSERT_FALSE(first.empty());
  EXPECT_NE(r.runs[first.front()].status, RunStatus::Ok);
  // The band thins where runs have ended.
  EXPECT_LT(r.band.alive.back(), 16u);
}

TEST(RobustObjectiveTest, MeanWorstAndCvarOfAHandMadeSetOfScores) {
  const std::vector<double> scores = {1.0, 2.0, 3.0, 4.0};
  RobustOptions o;
  o.mode = RobustMode::Mean;
  EXPECT_DOUBLE_EQ(aggregateScores(o, scores), 2.5);
  o.mode = RobustMode::Worst;
  EXPECT_DOUBLE_EQ(aggregateScores(o, scores), 4.0);
  o.mode = RobustMode::Cvar;
  o.level = 0.5;  // the worst two
  EXPECT_DOUBLE_EQ(aggregateScores(o, scores), 3.5);
  o.level = 0.9;  // ⌈0.4⌉ = 1: the worst
  EXPECT_DOUBLE_EQ(aggregateScores(o, scores), 4.0);
  o.level = 0.0;  // all: the mean
  EXPECT_DOUBLE_EQ(aggregateScores(o, scores), 2.5);
  o.level = 0.75;  // exactly one of four
  EXPECT_DOUBLE_EQ(aggregateScores(o, scores), 4.0);
  // One diverged sample ranks the whole as diverged, by the mean time the samples had left.
  const std::vector<double> with_diverged = {1.0, kDivergedScore + 3.0, 2.0, kDivergedScore + 1.0};
  for (const RobustMode m : {RobustMode::Mean, RobustMode::Worst, RobustMode::Cvar}) {
    o.mode = m;
    EXPECT_DOUBLE_EQ(aggregateScores(o, with_diverged), kDivergedScore + 1.0);
  }
  RobustOptions parsed;
  parseRobust("cvar:0.8", "--robust", parsed);
  EXPECT_EQ(parsed.mode, RobustMode::Cvar);
  EXPECT_EQ(parsed.level, 0.8);
  EXPECT_EQ(robustText(parsed), "cvar:0.8");
  EXPECT_NE(invalidArgumentMessage([&] { parseRobust("cvar:1", "--robust", parsed); }).find("--robust: expected"),
            std::string::npos);
  EXPECT_NE(invalidArgumentMessage([&] { parseRobust("median", "--robust", parsed); }).find("'median'"),
            std::string::npos);
}

TEST(RobustObjectiveTest, TheRobustFitnessAggregatesTheSameHandMadeRobotsAtEveryEvaluation) {
  const Scenario s = loadPaperCase("circle-1");
  std::vector<Scenario> robots;
  for (const double mass : {0.7, 0.8, 0.95}) {
    Scenario r = s;
    r.plant.robot = s.robot;
    r.plant.robot->mass_kg = mass;
    robots.push_back(r);
  }
  TuningOptions options;
  options.objective = "mse";
  options.robust.mode = RobustMode::Mean;
  options.robust.samples = 3;
  const TuningProblem mean({s}, options, {robots});
  EXPECT_EQ(mean.sampleCount(0), 3u);
  const Point x = mean.pointFor(s.params());
  std::vector<double> each;
  for (const Scenario& r : robots) each.push_back(runCase(r).summary.metrics.mseSum());
  EXPECT_DOUBLE_EQ(mean.fitness(x), (each[0] + each[1] + each[2]) / 3.0);
  EXPECT_EQ(mean.fitness(x), mean.fitness(x));  // the same robots every time
  options.robust.mode = RobustMode::Worst;
  EXPECT_DOUBLE_EQ(TuningProblem({s}, options, {robots}).fitness(x), *std::max_element(each.begin(), each.end()));
  // Without the robots, a robust problem is refused.
  EXPECT_NE(invalidArgumentMessage([&] { TuningProblem({s}, options); }).find("robust"), std::string::npos);
}

TEST(RobustObjectiveTest, RobustTuningDrawsTheSameKRobotsEveryTimeAndIsDeterministic) {
  Scenario s = uncertainCircle(64);
  RobustOptions robust;
  robust.mode = RobustMode::Cvar;
  robust.samples = 4;
  const auto a = robustPopulations({s}, robust), b = robustPopulations({s}, robust);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(a[0].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(a[0][i].plant, b[0][i].plant);
  // The K robots are the first K of the scenario's own population.
  EXPECT_EQ(a[0][3].plant, samplePopulation(s).scenarios[3].plant);

  PsoOptions pso = PsoOptions::preset(PsoPreset::Paper);
  pso.particles = 6;
  pso.iterations = 3;
  pso.threads = 1;
  TuningRequest request = testing::requestWith(pso, 5);
  request.tuning.robust = robust;
  const TuningRecord one = tuneUnderUncertainty({s}, request);
  request.pso.threads = 3;
  const TuningRecord three = tuneUnderUncertainty({s}, request);
  EXPECT_EQ(one.result.best_fitness, three.result.best_fitness);
  EXPECT_EQ(one.best.gains, three.best.gains);
  // Its best fitness is the CVaR of the best gains over those four robots.
  std::vector<double> scores;
  for (const Scenario& r : a[0]) {
    const RunSummary run = CaseAssembly(r).run(one.best);
    scores.push_back(run.metrics.itae);
  }
  EXPECT_DOUBLE_EQ(one.result.best_fitness, aggregateScores(robust, scores));
  EXPECT_NE(invalidArgumentMessage([&] { (void)robustPopulations({loadPaperCase("line-1")}, robust); })
                .find("line-1 has no uncertainty"),
            std::string::npos);
}

}  // namespace
}  // namespace wmr
