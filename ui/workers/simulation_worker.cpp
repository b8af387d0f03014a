#include "workers/simulation_worker.hpp"

#include <QMetaObject>

namespace wmr::ui {

SimulationWorker::SimulationWorker(QObject* parent)
    : QObject(parent), thread_([this](std::stop_token stop) { loop(stop); }) {
  qRegisterMetaType<CaseRunPtr>();
}

SimulationWorker::~SimulationWorker() {
  {
    const std::lock_guard lock(mutex_);
    running_stop_.request_stop();
  }
  thread_.request_stop();
  wake_.notify_all();
  thread_.join();
}

std::uint64_t SimulationWorker::request(Scenario scenario) {
  std::uint64_t generation = 0;
  {
    const std::lock_guard lock(mutex_);
    generation = latest_.load() + 1;
    latest_.store(generation);
    if (pending_) dropped_.fetch_add(1);  // replaced before it started
    pending_.emplace(generation, std::move(scenario));
    if (running_) running_stop_.request_stop();  // the run in flight is outdated: end it now
  }
  wake_.notify_one();
  return generation;
}

bool SimulationWorker::busy() const {
  const std::lock_guard lock(mutex_);
  return running_ || pending_.has_value();
}

void SimulationWorker::loop(std::stop_token stop) {
  while (true) {
    std::pair<std::uint64_t, Scenario> job;
    std::stop_token job_stop;
    {
      std::unique_lock lock(mutex_);
      if (!wake_.wait(lock, stop, [this] { return pending_.has_value(); })) return;
      job = std::move(*pending_);
      pending_.reset();
      running_ = true;
      running_stop_ = std::stop_source();
      job_stop = running_stop_.get_token();
    }
    started_.fetch_add(1);
    const std::uint64_t generation = job.first;
    CaseRunPtr result;
    QString error;
    try {
      result = std::make_shared<const CaseRun>(runCase(job.second, job_stop));
    } catch (const std::bad_alloc&) {
      error = "not enough memory for this run's log (" + QString::number(job.second.simulation.sampleCount() + 1) +
              " samples): shorten the duration or lengthen T0";
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    {
      const std::lock_guard lock(mutex_);
      running_ = false;
    }
    if (!result) {
      // Never lost and never fatal: the window says why and keeps the last run on screen.
      QMetaObject::invokeMethod(
          this, [this, error, generation] { Q_EMIT failed(error, generation); }, Qt::QueuedConnection);
      continue;
    }
    if (generation != latest_.load() || result->summary.cancelled) {
      dropped_.fetch_add(1);
      continue;
    }
    // Delivered on the GUI thread; checked again there, since a request may have come meanwhile.
    QMetaObject::invokeMethod(
        this,
        [this, result = std::move(result), generation] {
          if (generation == latest_.load())
            Q_EMIT finished(result, generation);
          else
            dropped_.fetch_add(1);
        },
        Qt::QueuedConnection);
  }
}

}  // namespace wmr::ui
