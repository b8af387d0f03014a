// Simulator speed against the bare loop (tests/benchmarks/README.md has the figures).
//   build/tests/benchmarks/wmr_benchmarks --benchmark_repetitions=10 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bare_loop.hpp"
#include "scenario/registry.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "scenario/case_run.hpp"
#include "sim/simulator.hpp"
#include "tuning/tuning_run.hpp"
#include "study/monte_carlo.hpp"
#include "study/population.hpp"
#include "study/robust_tuning.hpp"
#include "support/vector_state_probe.hpp"

namespace {

using namespace wmr;

Scenario circleOne(double step) {
  Scenario s = loadScenarioFile(std::string(WMR_SOURCE_SCENARIO_DIR) + "/circle-1.json");
  s.simulation.step_s = step;
  return s;
}

void setCounters(benchmark::State& state, std::size_t rk4_steps) {
  state.counters["rk4_steps"] = static_cast<double>(rk4_steps);
  state.counters["s_per_rk4_step"] = benchmark::Counter(static_cast<double>(rk4_steps),
                                                        benchmark::Counter::kIsIterationInvariantRate |
                                                            benchmark::Counter::kInvert);
}

void BM_SimulatorCircleOne(benchmark::State& state) {
  const double step = static_cast<double>(state.range(0)) * 1e-3;
  const Scenario s = circleOne(step);
  const RobotDynamics model(s.robot);
  const auto trajectory = s.trajectory.make();
  const auto controller = makeController(s.controllerName(), s.gains, model);
  const Simulator sim(*trajectory, *controller, s.simulation);
  RunLog log;  // reused: the real cost of logging is the per-sample writes, reserved up front
  for (auto _ : state) {
    const RunSummary r = sim.run(s.initial.toPlantState(), &log);
    benchmark::DoNotOptimize(r.metrics.mse_x);
  }
  setCounters(state, s.simulation.sampleCount() * s.simulation.substeps());
}
BENCHMARK(BM_SimulatorCircleOne)->Arg(10)->Arg(1)->ArgName("step_ms")->Unit(benchmark::kMillisecond);

// The window's run at the finest sample period it is measured at (T0 = RK4 step = 1 ms, 62 833
// samples): through runCase as the window's worker calls it (a fresh log each time, 12 MB), and
// through the simulator alone with its log reused (0) or without a log (1).
void BM_FineSampleCircleOne(benchmark::State& state) {
  Scenario s = circleOne(1e-3);
  s.simulation.sample_period_s = 1e-3;
  if (state.range(0) == 2) {
    for (auto _ : state) {
      const CaseRun r = runCase(s);
      benchmark::DoNotOptimize(r.summary.metrics.mse_x);
    }
    return;
  }
  const RobotDynamics model(s.robot);
  const auto trajectory = s.trajectory.make();
  const auto controller = makeController(s.controllerName(), s.gains, model);
  const Simulator sim(*trajectory, *controller, s.simulation);
  RunLog log;
  for (auto _ : state) {
    const RunSummary r = sim.run(s.initial.toPlantState(), state.range(0) == 0 ? &log : nullptr);
    benchmark::DoNotOptimize(r.metrics.mse_x);
  }
}
BENCHMARK(BM_FineSampleCircleOne)->DenseRange(0, 2)->ArgName("log_reused_none_runcase")->Unit(benchmark::kMillisecond);

// docs/model.md §13: a user's path. Building the reference (the two spline fits and the heading
// table): the default corridor (10 waypoints, 0), circle-1 as a lap of 36 waypoints (1), and a
// recorded run of 601 samples smoothed with knots every second (2); then circle-1's whole case
// (runCase) on the analytic circle (3), on the 36-waypoint lap already fitted (4: its runs after
// the first, TrajectorySpec::shared), and on the lap with a waypoint moved before each run (5: the
// fit inside, as a drag of a waypoint in the window).
Scenario circleAsWaypoints() {
  Scenario s = circleOne(kDefaultStep);
  const double cx = s.trajectory.get("center_x_m"), cy = s.trajectory.get("center_y_m"), r = s.trajectory.get("radius_m");
  const double period = s.trajectory.get("period_s");
  s.trajectory = TrajectorySpec::defaults(builtinRegistry().trajectory("lap", "t"));
  s.trajectory.set("speed_mps", 2 * M_PI * r / period);
  s.trajectory.points.clear();
  for (int k = 0; k < 36; ++k)
    s.trajectory.points.push_back({0.0, cx + r * std::cos(2 * M_PI * k / 36), cy + r * std::sin(2 * M_PI * k / 36)});
  return s;
}

void BM_UserPath(benchmark::State& state) {
  TrajectorySpec spec;
  Scenario scenario = circleOne(kDefaultStep);
  switch (state.range(0)) {
    case 0: spec = TrajectorySpec::defaults(builtinRegistry().trajectory("waypoints", "t")); break;
    case 1: case 4: case 5: scenario = circleAsWaypoints(); spec = scenario.trajectory; break;
    case 2:
      spec = TrajectorySpec::defaults(builtinRegistry().trajectory("recorded", "t"));
      spec.set("smoothing_s", 1.0);
      spec.points.clear();
      for (int k = 0; k <= 600; ++k) {
        const double t = 0.1 * k;
        spec.points.push_back({t, 0.75 + 0.75 * std::sin(2 * M_PI * t / 50), 0.75 * std::sin(4 * M_PI * t / 50) + 0.002 * std::sin(37.0 * k)});
      }
      break;
    default: break;
  }
  const double first_x = scenario.trajectory.points.empty() ? 0.0 : scenario.trajectory.points.front().x;
  std::size_t moves = 0;
  for (auto _ : state) {
    if (state.range(0) == 5)  // a waypoint moved before each run (a drag): a path not fitted yet
      scenario.trajectory.points.front().x = first_x + 1e-9 * static_cast<double>(++moves);
    if (state.range(0) >= 3) {
      const CaseRun r = runCase(scenario);
      benchmark::DoNotOptimize(r.summary.metrics.mse_x);
    } else {
      const auto reference = spec.make();
      benchmark::DoNotOptimize(reference->at(1.0).x);
    }
  }
}
BENCHMARK(BM_UserPath)->DenseRange(0, 5)->ArgName("corridor_lap36_recorded_case_case36_moved36")->Unit(benchmark::kMillisecond);

// docs/model.md §10: circle-1 through the case assembly on the ideal plant (0), with every effect
// of share/plants/realistic.json (1), and with each of them alone (2 model error, 3 friction,
// 4 disturbance, 5 actuator limits, 6 sensing): the issue's bound is (1) ≤ 2 × (0).
void BM_PlantEffectsCircleOne(benchmark::State& state) {
  Scenario s = circleOne(kDefaultStep);
  if (state.range(0) > 0) {
    nlohmann::json plant = readJsonFile(std::string(WMR_SOURCE_SCENARIO_DIR) + "/../plants/realistic.json", "plant");
    static const char* const kParts[] = {"robot", "friction", "disturbance", "actuator", "sensing"};
    if (state.range(0) >= 2) plant = {{kParts[state.range(0) - 2], plant[kParts[state.range(0) - 2]]}};
    s = applyScenarioSettings(s, {ScenarioSetting{{"plant"}, plant, "plant=realistic.json"}});
  }
  const CaseAssembly assembly(s);
  RunLog log;
  std::size_t evaluations = 0;
  for (auto _ : state) {
    const RunSummary r = assembly.run(s.params(), &log);
    evaluations = r.rhs_evaluations;
    benchmark::DoNotOptimize(r.metrics.mse_x);
  }
  state.counters["rhs_evaluations"] = static_cast<double>(evaluations);
}
BENCHMARK(BM_PlantEffectsCircleOne)->DenseRange(0, 6)->ArgName("plant")->Unit(benchmark::kMillisecond);

void BM_BareLoopCircleOne(benchmark::State& state) {
  const std::size_t substeps = static_cast<std::size_t>(100 / state.range(0));
  const Gains g;
  bench::BareResult r{};
  for (auto _ : state) {
    r = bench::bareCircleOne(g.Kp, g.Ki, g.Kd, g.k1, g.k2, g.k3, g.k4, substeps);
    benchmark::DoNotOptimize(r.mse_x);
  }
  setCounters(state, r.rk4_steps);
}
BENCHMARK(BM_BareLoopCircleOne)->Arg(10)->Arg(1)->ArgName("step_ms")->Unit(benchmark::kMillisecond);

/// The paper's full tuning run on circle-1: 50 particles × 50 iterations = 2 500 simulations at
/// the default step, on 1 or 2 worker threads.
void BM_PaperPsoCircleOne(benchmark::State& state) {
  const Scenario s = circleOne(kDefaultStep);
  TuningRequest request;  // the paper's preset, seed 1
  request.pso.threads = static_cast<std::size_t>(state.range(0));
  std::size_t evaluations = 0;
  for (auto _ : state) {
    const TuningRecord r = tuneGains({s}, request);
    evaluations = r.result.evaluations;
    benchmark::DoNotOptimize(r.result.best_fitness);
  }
  state.counters["simulations"] = static_cast<double>(evaluations);
  state.counters["simulations_per_s"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["simulations_per_s_per_core"] = benchmark::Counter(
      static_cast<double>(evaluations) / static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PaperPsoCircleOne)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

/// docs/model.md §11: circle-1's mass and inertia known within ±20 % (the plant's own, so the
/// controller keeps the nominal model); N sampled robots drawn and simulated on 2 threads, bands
/// included: the issue's bound is N = 1000 within 1.5 × 1000 × BM_SimulatorCircleOne / 2.
Scenario uncertainCircleOne() {
  Scenario s = circleOne(kDefaultStep);
  return applyScenarioSettings(
      s, {parseScenarioSetting(R"(uncertainty={"samples": 1000, "parameters": [{"key": "plant.robot.mass_kg", "relative": 0.2},)"
                               R"({"key": "plant.robot.inertia_c_kgm2", "relative": 0.2}]})")});
}

void BM_MonteCarloCircleOne(benchmark::State& state) {
  const Scenario s = uncertainCircleOne();
  const auto n = static_cast<std::size_t>(state.range(0));
  MonteCarloOptions options;
  options.threads = 2;
  options.band = state.range(1) != 0;
  for (auto _ : state) {
    const MonteCarloResult r = runMonteCarlo(samplePopulation(s, n, 1), s.params(), options);
    benchmark::DoNotOptimize(r.mse_x);
  }
  state.counters["samples"] = static_cast<double>(n);
}
BENCHMARK(BM_MonteCarloCircleOne)
    ->Args({1000, 1})
    ->Args({1000, 0})
    ->Args({64, 1})
    ->ArgNames({"samples", "band"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// Drawing the population alone (scenario JSON in and out per sample).
void BM_SamplePopulation(benchmark::State& state) {
  const Scenario s = uncertainCircleOne();
  for (auto _ : state) benchmark::DoNotOptimize(samplePopulation(s, 1000, 1).size());
}
BENCHMARK(BM_SamplePopulation)->Unit(benchmark::kMillisecond);

/// Robust tuning with K = 16 sampled robots on the paper's budget (50 × 50), 2 threads: the
/// issue's bound is within 1.5 × 16 × BM_PaperPsoCircleOne/threads:2.
void BM_RobustPsoCircleOne(benchmark::State& state) {
  const Scenario s = uncertainCircleOne();
  TuningRequest request;
  request.pso.threads = 2;
  request.tuning.robust.mode = RobustMode::Cvar;
  request.tuning.robust.samples = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    const TuningRecord r = tuneUnderUncertainty({s}, request);
    benchmark::DoNotOptimize(r.result.best_fitness);
  }
}
BENCHMARK(BM_RobustPsoCircleOne)->Arg(16)->ArgName("K")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

/// The simulator and the bare loop after 256-bit code left the vector state dirty: the simulator
/// clears it when a run starts, the bare loop does not and shows what that costs.
void BM_AfterDirtyVectorState(benchmark::State& state) {
  const bool simulator = state.range(0) == 1;
  const Scenario s = circleOne(kDefaultStep);
  const RobotDynamics model(s.robot);
  const auto trajectory = s.trajectory.make();
  const auto controller = makeController(s.controllerName(), s.gains, model);
  const Simulator sim(*trajectory, *controller, s.simulation);
  RunLog log;
  const Gains& g = s.gains;
  for (auto _ : state) {
    if (!testing::dirtyUpperVectorState()) {
      state.SkipWithError("no AVX on this CPU: nothing to measure");
      break;
    }
    if (simulator) {
      const RunSummary r = sim.run(s.initial.toPlantState(), &log);
      benchmark::DoNotOptimize(r.metrics.mse_x);
    } else {
      const bench::BareResult r = bench::bareCircleOne(g.Kp, g.Ki, g.Kd, g.k1, g.k2, g.k3, g.k4, s.simulation.substeps());
      benchmark::DoNotOptimize(r.mse_x);
    }
  }
}
BENCHMARK(BM_AfterDirtyVectorState)->Arg(0)->Arg(1)->ArgName("simulator")->Unit(benchmark::kMillisecond);

/// The comparison is only fair if both compute the same thing: check before timing.
bool bareLoopMatchesSimulator() {
  for (const double step : {0.01, 0.001}) {
    const Scenario s = circleOne(step);
    const RobotDynamics model(s.robot);
    const auto trajectory = s.trajectory.make();
    const auto controller = makeController(s.controllerName(), s.gains, model);
    const RunSummary r = Simulator(*trajectory, *controller, s.simulation).run(s.initial.toPlantState());
    const Gains& g = s.gains;
    const bench::BareResult b = bench::bareCircleOne(g.Kp, g.Ki, g.Kd, g.k1, g.k2, g.k3, g.k4,
                                                     s.simulation.substeps());
    const double dev = std::max({std::abs(b.mse_x - r.metrics.mse_x) / r.metrics.mse_x,
                                 std::abs(b.mse_y - r.metrics.mse_y) / r.metrics.mse_y,
                                 std::abs(b.mse_theta - r.metrics.mse_theta) / r.metrics.mse_theta});
    if (!(dev < 1e-9)) {
      std::fprintf(stderr, "bare loop and simulator disagree at step %g: relative MSE deviation %g\n", step, dev);
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (!bareLoopMatchesSimulator()) return 1;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
