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
  /// The reference's own largest |v_r| and |ω_r| at the sample times of the whole duration
  /// [m/s, rad/s]: what the run's peaks are read against.
  double reference_peak_v = 0.0, reference_peak_omega = 0.0;
};

/// How much a remark beside a run's status weighs: a plain figure, a warning, or a sign that an
/// "ok" run does not do what the reference asks (issue 27 item 8: "ok" for a run that saturates
/// 99 % of the time or spins at 80 rad/s).
enum class RemarkWeight { Note, Warning, Severe };

struct RunRemark {
  std::string text;   ///< "drives saturated 99 % of the time", "peak |ω| 46 rad/s (24× the reference's 1.9)"
  RemarkWeight weight;
  std::string brief;  ///< for a status bar's corner: "saturated 99 %", "|ω| 46 rad/s (24×)"
};

/// What is said beside a finished run's status, so that "ok" is never the only word: the drives'
/// saturation share (on a plant with drive limits: severe from 20 %, a warning from 2 %) and the
/// peaks |v| and |ω| against the reference's (severe beyond 10 times, a warning beyond 3 times;
/// against at least 0.1 m/s and 1 rad/s, so that a straight line's ω_r = 0 is no divisor).
std::vector<RunRemark> runRemarks(const CaseRun& run);


/// Simulates one scenario with its own controller and a full log (the scenario must be valid).
/// A stop request ends it early with summary.cancelled set.
/// `samples_done`: Simulator::run's progress counter.
CaseRun runCase(const Scenario& scenario, std::stop_token stop = {}, std::atomic<std::size_t>* samples_done = nullptr);

/// A scenario's robot model and reference, built once; each run builds its own controller (and so
/// owns its memory), so run() may be called from several threads at once.
class CaseAssembly {
 public:
  explicit CaseAssembly(Scenario scenario);  ///< validates the scenario
  /// Simulates with `params` in place of the scenario's controller parameters; fills `log` when given.
  RunSummary run(const ControllerParams& params, RunLog* log = nullptr, std::stop_token stop = {},
                 std::atomic<std::size_t>* samples_done = nullptr) const;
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
