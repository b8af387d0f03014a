#pragma once
// The one case assembly: the robot model, reference, controller and simulator a scenario
// describes, built and run. Reports, tuning and the window's workers all simulate through here.

#include <memory>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "control/controller_params.hpp"
#include "scenario/scenario.hpp"
#include "sim/run_log.hpp"
#include "sim/simulator.hpp"

namespace wmr {

/// One simulated case: the settings that produced it and what came out.
struct CaseRun {
  Scenario scenario;
  RunSummary summary;
  RunLog log;
  /// Where the reference asks more of the drive than it can give (docs/model.md §13): the
  /// reference's (x_r, y_r) at each sample time t_k = k T0 of the whole duration (whether or not
  /// the run got there) at which following it alone needs a wheel rate (|v_r| + b |ω_r|)/r above
  /// the plant's no-load speed. Empty when the plant gives no speed limit.
  std::vector<std::pair<double, double>> reference_beyond_drive;
};

/// That check for a scenario and its reference (runCase fills CaseRun::reference_beyond_drive).
std::vector<std::pair<double, double>> referenceBeyondDrive(const Scenario& scenario, const Trajectory& reference);

/// Simulates one scenario with its own controller and a full log (the scenario must be valid).
/// A stop request ends it early with summary.cancelled set.
CaseRun runCase(const Scenario& scenario, std::stop_token stop = {});

/// A scenario's robot model and reference, built once; each run builds its own controller (and so
/// owns its memory), so run() may be called from several threads at once.
class CaseAssembly {
 public:
  explicit CaseAssembly(Scenario scenario);  ///< validates the scenario
  /// Simulates with `params` in place of the scenario's controller parameters; fills `log` when given.
  RunSummary run(const ControllerParams& params, RunLog* log = nullptr, std::stop_token stop = {}) const;
  const Scenario& scenario() const { return scenario_; }
  const Trajectory& trajectory() const { return *trajectory_; }

 private:
  Scenario scenario_;
  RobotDynamics model_;  // the nominal robot, the controller's model
  Plant plant_;          // the simulated robot
  std::shared_ptr<const Trajectory> trajectory_;  // a user's path fitted once (TrajectorySpec::shared)
};

std::string statusName(RunStatus status);  ///< "ok", "diverged"

}  // namespace wmr
