// A disturbance's step is an integration edge (docs/model.md §10): an interval is cut at a step
// inside it, a piece that ends on a step's instant does not see it, and every shipped scenario on
// both plants and both integrators ends with bounded work (issue 28, item 3).

#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "scenario/case_run.hpp"
#include "support/paper_cases.hpp"

namespace wmr {
namespace {

namespace fs = std::filesystem;

/// The scenario on a plant with only force and torque steps, at the given instants.
Scenario withSteps(Scenario s, double force_at_s, double torque_at_s) {
  const nlohmann::json disturbance = {{"force_N", {{"step", {{"at_s", force_at_s}, {"value", 0.1}}}}},
                                      {"torque_Nm", {{"step", {{"at_s", torque_at_s}, {"value", 0.005}}}}}};
  return applyScenarioSettings(s, {ScenarioSetting{{"plant", "disturbance"}, disturbance, "plant.disturbance=steps"}});
}

Scenario withIntegrator(Scenario s, Integrator integrator, double rel_tol = 1e-8, double abs_tol = 1e-10) {
  s.simulation.integrator = integrator;
  s.simulation.tolerance = {rel_tol, abs_tol};
  return s;
}

/// The largest distance between two runs' robot positions over their common samples.
double largestGap(const RunLog& a, const RunLog& b) {
  double gap = 0.0;
  for (std::size_t k = 0; k < std::min(a.samples.size(), b.samples.size()); ++k)
    gap = std::max(gap, std::hypot(a.samples[k].x - b.samples[k].x, a.samples[k].y - b.samples[k].y));
  return gap;
}

TEST(IntegrationEdgesTest, AStepInsideASubstepIsIntegratedAsAnEdgeAgainstAConvergedReference) {
  // Steps at 20.055 s and 12.345 s: inside an RK4 substep of 0.01 s (the pieces after the 0.02 s
  // delay start at 20.02 and 12.32). Cut there, RK4 at the default step agrees with Dormand-Prince
  // at tolerances 1e-12 (another method, converged) about as closely as without any step (2.3e-9
  // against 8.1e-10 m here); straddled, one RK4 substep gave the jump 5/6 of its length instead
  // of half, and the gap was 2.8e-4 m.
  Scenario s = testing::loadPaperCase("circle-1");
  s.simulation.duration_s = 30.0;
  s = applyScenarioSettings(s, {ScenarioSetting{{"plant", "sensing"}, nlohmann::json{{"delay_s", 0.02}}, "delay"}});
  const Scenario stepped = withSteps(s, 20.055, 12.345);
  const CaseRun rk4 = runCase(withIntegrator(stepped, Integrator::Rk4));
  const CaseRun reference = runCase(withIntegrator(stepped, Integrator::Rk45, 1e-12, 1e-14));
  ASSERT_EQ(rk4.summary.status, RunStatus::Ok);
  ASSERT_EQ(reference.summary.status, RunStatus::Ok);
  // Without steps the two integrators differ by RK4's own error: the bound the edges must keep.
  const double smooth_gap =
      largestGap(runCase(withIntegrator(s, Integrator::Rk4)).log, runCase(withIntegrator(s, Integrator::Rk45, 1e-12, 1e-14)).log);
  EXPECT_LT(largestGap(rk4.log, reference.log), 5.0 * smooth_gap + 1e-8)
      << "RK4 without steps differs by " << smooth_gap << " m";
  // And the steps act: the run is not the unstepped one.
  EXPECT_GT(largestGap(rk4.log, runCase(withIntegrator(s, Integrator::Rk4)).log), 1e-4);
}

TEST(IntegrationEdgesTest, APieceThatEndsOnAStepsInstantDoesNotSeeIt) {
  // A step at the sample instant t = 20 s: the piece [19.92, 20) ends on it and must integrate
  // without it; the next starts with it. A step 1e-9 s later is the same run to rounding, and one
  // 1e-9 s earlier too (the step acts 1e-9 s longer): both are the physics, which the edge's
  // instant must not change. Before, the piece's last stage read the step as on.
  Scenario s = testing::loadPaperCase("circle-1");
  s.simulation.duration_s = 25.0;
  s = applyScenarioSettings(s, {ScenarioSetting{{"plant", "sensing"}, nlohmann::json{{"delay_s", 0.02}}, "delay"}});
  for (const Integrator integrator : {Integrator::Rk4, Integrator::Rk45}) {
    const auto run = [&](double at) {
      return runCase(withIntegrator(withSteps(s, at, 1e9), integrator, 1e-12, 1e-14)).log;
    };
    const RunLog on = run(20.0), later = run(20.0 + 1e-9), earlier = run(20.0 - 1e-9);
    EXPECT_LT(largestGap(on, later), 1e-9);
    EXPECT_LT(largestGap(on, earlier), 1e-9);
  }
}

TEST(IntegrationEdgesTest, EveryShippedScenarioOnBothPlantsAndIntegratorsEndsWithBoundedWork) {
  // Every scenario of share/scenarios × {ideal with steps at sample instants, realistic (whose
  // step is at 20 s)} × {RK4, RK45 at the tightest tolerances allowed}: each ends (RK45 at 20 s
  // ran forever) within the documented bound of plant right-hand-side evaluations per simulated
  // second (docs/file-formats.md, Limits), work counted rather than time so that the test is the same on any
  // machine. The largest here: line-2 on the realistic plant with RK45, 2.8e6 (its stiff friction:
  // an explicit method at tolerances of 1e-13 crawls where a wheel is near rest).
  const nlohmann::json realistic = readJsonFile(std::string(WMR_SOURCE_SCENARIO_DIR) + "/../plants/realistic.json", "plant");
  constexpr double kBoundPerSimulatedSecond = 4.0e6;
  std::size_t runs = 0;
  double worst = 0.0;
  std::string worst_name;
  for (const auto& entry : fs::directory_iterator(WMR_SOURCE_SCENARIO_DIR)) {
    if (entry.path().extension() != ".json") continue;
    const Scenario base = loadScenarioFile(entry.path());
    const double t0 = base.simulation.sample_period_s;
    for (const bool is_realistic : {false, true}) {
      const Scenario plant =
          is_realistic ? applyScenarioSettings(base, {ScenarioSetting{{"plant"}, realistic, "plant=realistic"}})
                       : withSteps(base, 100 * t0, 150 * t0);
      for (const Integrator integrator : {Integrator::Rk4, Integrator::Rk45}) {
        const Scenario s = withIntegrator(plant, integrator, 1e-13, 1e-15);
        const CaseRun r = runCase(s);
        const std::string name = base.name + (is_realistic ? " realistic " : " steps ") +
                                 (integrator == Integrator::Rk4 ? "rk4" : "rk45");
        const double simulated = r.summary.status == RunStatus::Ok ? s.simulation.duration_s : r.summary.diverged_at_s.value_or(0.0);
        ASSERT_GT(simulated, 0.0) << name;
        const double per_second = static_cast<double>(r.summary.rhs_evaluations) / simulated;
        if (per_second > worst) worst = per_second, worst_name = name;
        EXPECT_LT(per_second, kBoundPerSimulatedSecond) << name;
        ++runs;
      }
    }
  }
  EXPECT_GE(runs, 36u);  // nine shipped scenarios at least
  std::cout << "the most work: " << worst_name << ", " << worst << " evaluations per simulated second\n";
}

}  // namespace
}  // namespace wmr
