#pragma once
// Every simulation and tuning the window starts, and the workers that run them (off the GUI thread;
// each simulation latest wins): the case on screen (its population follows when it has an
// uncertainty), a session's baseline, every built-in case with the edited controller and gains (the
// All cases view, only while it is shown), and the tuning. The window asks for runs here, after the
// checks here, and shows what the workers send back; the panels own no worker. No widget is known
// here (tests/ui/workers drives it).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>

#include "workers/simulation_worker.hpp"
#include "workers/tuning_worker.hpp"

namespace wmr::ui {

class RunCoordinator : public QObject {
  Q_OBJECT

 public:
  /// builtins: the cases the All cases view runs, in its rows' order.
  explicit RunCoordinator(std::vector<Scenario> builtins, QObject* parent = nullptr);

  /// The scenario the case on screen runs for the edited one: the edited case, if it is valid and
  /// its uncertainty names only numbers it has. Throws std::invalid_argument naming the problem.
  static Scenario runnable(const Scenario& edited);
  /// The scenario built-in case `builtin` runs for the edited one: its own robot, reference,
  /// start, timing and plant, with the edited controller, gains and fractional orders; one run
  /// (no population: the band is the case on screen's).
  static Scenario caseWith(const Scenario& builtin, const Scenario& edited);

  /// Runs the edited case (runnable()) and, while the All cases view is active, every built-in
  /// case with its controller and gains (else when the view is next active). Throws
  /// std::invalid_argument, and runs nothing, when the case is not runnable.
  void runEdited(const Scenario& edited);
  /// A session's baseline: one run, its population left out.
  void runBaseline(Scenario baseline);
  /// Starts a tuning of job.scenarios (the first the case on screen, runnable()) with its request
  /// (its tuning options and optimiser checked). Throws std::invalid_argument, and starts nothing,
  /// when one is refused; false while a tuning runs.
  bool startTuning(TuningJob job);
  /// Stops the tuning with the best so far (the tuner's finished() follows).
  void stopTuning() { tuner_->stop(); }
  bool tuning() const { return tuner_->isRunning(); }
  /// Whether the All cases view is shown: only then are its cases run.
  void setCasesActive(bool active);
  bool casesActive() const { return cases_active_; }
  std::size_t caseCount() const { return builtins_.size(); }

  /// Stops the case on screen's run in flight (the last result shown stays).
  void stopRun() { main_->stopRun(); }
  SimulationWorker::Progress progress() const { return main_->progress(); }
  bool busy() const { return main_->busy(); }

  SimulationWorker* caseWorker() const { return main_; }
  SimulationWorker* baselineWorker() const { return baseline_; }
  TuningWorker* tuner() const { return tuner_; }

 Q_SIGNALS:
  /// Built-in case `row` of the All cases view has a new run, or could not be run (why).
  void caseRowFinished(int row, wmr::ui::CaseRunPtr result);
  void caseRowFailed(int row, QString message);

 private:
  void runCases(const Scenario& edited);

  std::vector<Scenario> builtins_;
  SimulationWorker* main_;
  SimulationWorker* baseline_;
  std::vector<SimulationWorker*> cases_;
  TuningWorker* tuner_;
  std::optional<Scenario> pending_cases_;  ///< the edited case asked for while the view was hidden
  bool cases_active_ = false;
};

}  // namespace wmr::ui
