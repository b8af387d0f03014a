#include "workers/tuning_worker.hpp"

#include <exception>

#include <QMetaObject>

namespace wmr::ui {

TuningWorker::TuningWorker(QObject* parent) : QObject(parent) { qRegisterMetaType<TuningRecordPtr>(); }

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
  }
  notified_.store(false);
  Q_EMIT started();
  thread_ = std::jthread([this, job = std::move(job)](std::stop_token stop) {
    const auto observer = [this](const TuningProgress& p) {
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
      }
      if (!notified_.exchange(true)) QMetaObject::invokeMethod(this, [this] { Q_EMIT progress(); }, Qt::QueuedConnection);
    };
    try {
      auto record = std::make_shared<const TuningRecord>(
          tuneGains(job.scenarios, job.request, observer, stop));
      QMetaObject::invokeMethod(
          this,
          [this, record] {
            running_.store(false);
            Q_EMIT finished(record);
          },
          Qt::QueuedConnection);
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      QMetaObject::invokeMethod(
          this,
          [this, message] {
            running_.store(false);
            Q_EMIT failed(message);
          },
          Qt::QueuedConnection);
    }
  });
  return true;
}

void TuningWorker::stop() { thread_.request_stop(); }

TuningSnapshot TuningWorker::snapshot() const {
  notified_.store(false);
  const std::lock_guard lock(mutex_);
  return snapshot_;
}

}  // namespace wmr::ui
