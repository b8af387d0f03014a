#include "scenario/case_run.hpp"

#include <cmath>
#include <utility>

#include "common/demand.hpp"

namespace wmr {

namespace {
Scenario validated(Scenario scenario) {
  scenario.validate();
  return scenario;
}
}  // namespace

CaseAssembly::CaseAssembly(Scenario scenario)
    : scenario_(validated(std::move(scenario))), model_(scenario_.robot),
      plant_(scenario_.robot, scenario_.plant, scenario_.simulation.duration_s),
      trajectory_(scenario_.trajectory.shared()) {}

RunSummary CaseAssembly::run(const ControllerParams& params, RunLog* log, std::stop_token stop) const {
  const Scenario& s = scenario_;
  const auto controller = s.controller->make(params, model_);
  const Simulator simulator(*trajectory_, *controller, s.simulation, plant_);
  return simulator.run(s.initial.toPlantState(), log, std::move(stop));
}

CaseRun runCase(const Scenario& scenario, std::stop_token stop) {
  CaseRun result;
  result.scenario = scenario;
  const CaseAssembly assembly(scenario);
  result.summary = assembly.run(scenario.params(), &result.log, std::move(stop));
  result.reference_beyond_drive = referenceBeyondDrive(assembly.scenario(), assembly.trajectory());
  return result;
}

std::vector<std::pair<double, double>> referenceBeyondDrive(const Scenario& scenario, const Trajectory& reference) {
  std::vector<std::pair<double, double>> out;
  const PlantSettings& plant = scenario.plant;
  if (!plant.actuator || !plant.actuator->no_load_speed_radps) return out;
  const double limit = *plant.actuator->no_load_speed_radps;
  const RobotParams& robot = plant.robot ? *plant.robot : scenario.robot;  // the simulated robot's wheels
  const SimulationSettings& sim = scenario.simulation;
  for (std::size_t k = 0; k <= sim.sampleCount(); ++k) {  // t_0 … t_N, as the run logs them
    const ReferenceSample r = reference.at(static_cast<double>(k) * sim.sample_period_s);
    if ((std::abs(r.v) + robot.half_track_m * std::abs(r.omega)) / robot.wheel_radius_m > limit) out.emplace_back(r.x, r.y);
  }
  return out;
}

std::string statusName(RunStatus status) {
  switch (status) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Diverged: return "diverged";
  }
  WMR_DEMAND(false);
  return {};
}

}  // namespace wmr
