#include "support/paper_cases.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "scenario/registry.hpp"
#include "io/scenario_io.hpp"

namespace wmr::testing {

Scenario loadPaperCase(const std::string& name) {
  return loadScenarioFile(std::string(WMR_SOURCE_SCENARIO_DIR) + "/" + name + ".json");
}

RunSummary simulate(const Scenario& scenario, RunLog* log, const std::string& controller) {
  const RobotDynamics model(scenario.robot);
  const auto trajectory = scenario.trajectory.make();
  const auto ctrl =
      makeController(controller.empty() ? scenario.controllerName() : controller, scenario.gains, model, scenario.fractional);
  const Plant plant(scenario.robot, scenario.plant, scenario.simulation.duration_s);
  const Simulator sim(*trajectory, *ctrl, scenario.simulation, plant);
  return sim.run(scenario.initial.toPlantState(), log);
}

TuningRequest requestWith(const PsoOptions& pso, std::uint64_t seed, const TuningOptions& tuning) {
  TuningRequest r;
  r.pso = pso;
  r.seed = seed;
  r.tuning = tuning;
  return r;
}

std::string invalidArgumentMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

CsvPeaks peaksOfTimeSeriesCsv(std::istream& csv) {
  CsvPeaks out;
  std::getline(csv, out.header);
  for (std::string line; std::getline(csv, line);) {
    std::vector<double> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
    out.v = std::max(out.v, std::abs(cells.at(10)));  // t,x,y,theta,x_r,y_r,theta_r,e1,e2,e3,v,omega,v_c,omega_c,tau_r,tau_l
    out.omega = std::max(out.omega, std::abs(cells.at(11)));
    out.tau = std::max({out.tau, std::abs(cells.at(14)), std::abs(cells.at(15))});
  }
  return out;
}

}  // namespace wmr::testing
