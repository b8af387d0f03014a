#include "scenario/case_run.hpp"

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
      trajectory_(scenario_.trajectory.make()) {}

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
  return result;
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
