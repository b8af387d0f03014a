#include "workers/run_coordinator.hpp"

#include <stdexcept>

#include "common/demand.hpp"
#include "io/uncertainty_io.hpp"
#include "tuning/optimisers.hpp"

namespace wmr::ui {

RunCoordinator::RunCoordinator(std::vector<Scenario> builtins, QObject* parent)
    : QObject(parent), builtins_(std::move(builtins)), main_(new SimulationWorker(this)),
      baseline_(new SimulationWorker(this)), tuner_(new TuningWorker(this)) {
  for (std::size_t i = 0; i < builtins_.size(); ++i) {
    auto* worker = new SimulationWorker(this);
    const int row = static_cast<int>(i);
    connect(worker, &SimulationWorker::finished, this,
            [this, row](const CaseRunPtr& result, quint64) { Q_EMIT caseRowFinished(row, result); });
    connect(worker, &SimulationWorker::failed, this,
            [this, row](const QString& message, quint64) { Q_EMIT caseRowFailed(row, message); });
    cases_.push_back(worker);
  }
}

Scenario RunCoordinator::runnable(const Scenario& edited) {
  edited.validate();
  if (edited.uncertainty) checkUncertainKeys(edited, *edited.uncertainty);
  return edited;
}

Scenario RunCoordinator::caseWith(const Scenario& builtin, const Scenario& edited) {
  Scenario s = builtin.withTuningOf(edited);
  s.uncertainty.reset();
  return s;
}

void RunCoordinator::runEdited(const Scenario& edited) {
  Scenario s = runnable(edited);
  runCases(s);
  main_->request(std::move(s));
}

void RunCoordinator::runCases(const Scenario& edited) {
  if (!cases_active_) {
    pending_cases_ = edited;
    return;
  }
  pending_cases_.reset();
  for (std::size_t i = 0; i < builtins_.size(); ++i) {
    Scenario s = caseWith(builtins_[i], edited);
    try {
      s.validate();
    } catch (const std::exception& e) {
      Q_EMIT caseRowFailed(static_cast<int>(i), QString::fromStdString(failureText(e)));
      continue;
    }
    cases_[i]->request(std::move(s));
  }
}

void RunCoordinator::runBaseline(Scenario baseline) {
  baseline.uncertainty.reset();  // one run: its population would only compete with the live band
  baseline_->request(std::move(baseline));
}

bool RunCoordinator::startTuning(TuningJob job) {
  if (tuner_->isRunning()) return false;
  if (job.scenarios.empty()) throw std::invalid_argument("nothing to tune");
  (void)runnable(job.scenarios.front());
  job.request.tuning.validate();
  validateOptimiserChoice(job.request);
  return tuner_->start(std::move(job));
}

void RunCoordinator::setCasesActive(bool active) {
  cases_active_ = active;
  if (!cases_active_ || !pending_cases_) return;
  const Scenario edited = std::move(*pending_cases_);
  pending_cases_.reset();
  runCases(edited);
}

}  // namespace wmr::ui
