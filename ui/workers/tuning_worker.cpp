#include "workers/tuning_worker.hpp"

#include <exception>
#include <utility>

#include "common/demand.hpp"
#include "study/robust_tuning.hpp"

namespace wmr::ui {

TuningWorker::TuningWorker(QObject* parent) : QObject(parent) {
  qRegisterMetaType<TuningRecordPtr>();
  connect(&wake_gui_, &ThreadWake::woken, this, &TuningWorker::takeNews);
}

TuningWorker::~TuningWorker() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

bool TuningWorker::start(TuningJob job) {
  if (running_.exchange(true)) return false;
  if (thread_.joinable()) thread_.join();  // the previous run has ended: running_ was false
  {
    const std::lock_guard lock(mutex_);
    snapshot_ = TuningSnapshot{};
    snapshot_.total_iterations = job.request.pso.iterations;
    notified_ = progress_due_ = false;
    outcome_.reset();
  }
  Q_EMIT started();
  thread_ = std::jthread([this, job = std::move(job)](std::stop_token stop) {
    const auto observer = [this](const TuningProgress& p) {
      bool wake = false;
      {
        const std::lock_guard lock(mutex_);
        TuningSnapshot& s = snapshot_;
        s.label = p.label;
        s.iteration = p.iteration.iteration;
        s.total_iterations = p.total_iterations;
        s.evaluations = p.iteration.evaluations;
        s.best_fitness = p.iteration.global_best_fitness;
        s.elapsed_s = p.iteration.elapsed_s;
        s.eta_s = remainingSeconds(p.iteration, p.total_iterations);
        s.tuned = p.tuned;
        s.best = p.best;
        s.positions = p.iteration.positions;
        s.global_best = p.iteration.global_best;
        OptimiserIteration light;
        light.iteration = p.iteration.iteration;
        light.global_best_fitness = p.iteration.global_best_fitness;
        light.mean_fitness = p.iteration.mean_fitness;
        light.evaluations = p.iteration.evaluations;
        light.elapsed_s = p.iteration.elapsed_s;
        s.history.push_back(std::move(light));
        if (!notified_) wake = notified_ = progress_due_ = true;
      }
      if (wake) wake_gui_.post();
    };
    Outcome outcome;
    try {
      outcome.record =
          std::make_shared<const TuningRecord>(tuneUnderUncertainty(job.scenarios, job.request, observer, stop));
    } catch (const std::exception& e) {
      outcome.error = failureText(e);
    }
    {
      const std::lock_guard lock(mutex_);
      outcome_ = std::move(outcome);
    }
    wake_gui_.post();
  });
  return true;
}

void TuningWorker::takeNews() {
  bool progress_due = false;
  std::optional<Outcome> outcome;
  {
    const std::lock_guard lock(mutex_);
    progress_due = std::exchange(progress_due_, false);
    outcome.swap(outcome_);
  }
  if (progress_due) Q_EMIT progress();
  if (!outcome) return;
  running_.store(false);
  if (outcome->record)
    Q_EMIT finished(std::move(outcome->record));
  else
    Q_EMIT failed(QString::fromStdString(outcome->error));
}

void TuningWorker::stop() { thread_.request_stop(); }

TuningSnapshot TuningWorker::snapshot() const {
  const std::lock_guard lock(mutex_);
  notified_ = false;
  return snapshot_;
}

}  // namespace wmr::ui
