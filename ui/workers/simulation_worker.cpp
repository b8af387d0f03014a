#include "workers/simulation_worker.hpp"

#include "common/demand.hpp"
#include "study/population.hpp"

namespace wmr::ui {

SimulationWorker::SimulationWorker(QObject* parent)
    : QObject(parent), thread_([this](std::stop_token stop) { loop(stop); }) {
  qRegisterMetaType<CaseRunPtr>();
  qRegisterMetaType<MonteCarloPtr>();
  connect(&wake_gui_, &ThreadWake::woken, this, &SimulationWorker::takeDeliveries);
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

SimulationWorker::Progress SimulationWorker::progress() const {
  const std::lock_guard lock(mutex_);
  Progress p;
  p.running = running_;
  if (!running_) return p;
  p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - running_since_).count();
  p.done = running_done_.load(std::memory_order_relaxed);
  p.total = running_total_;
  p.sample_period_s = running_period_;
  return p;
}

void SimulationWorker::stopRun() {
  const std::lock_guard lock(mutex_);
  if (pending_) {
    pending_.reset();
    dropped_.fetch_add(1);
  }
  if (running_) running_stop_.request_stop();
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
      running_since_ = std::chrono::steady_clock::now();
      running_total_ = job.second.simulation.sampleCount() + 1;
      running_period_ = job.second.simulation.sample_period_s;
      running_done_.store(0, std::memory_order_relaxed);
    }
    started_.fetch_add(1);
    const std::uint64_t generation = job.first;
    Delivery delivery{generation, nullptr, {}};
    try {
      delivery.result = std::make_shared<const CaseRun>(runCase(job.second, job_stop, &running_done_));
    } catch (const std::bad_alloc&) {
      delivery.error = "not enough memory for this run's log (" +
                       std::to_string(job.second.simulation.sampleCount() + 1) +
                       " samples): shorten the duration or lengthen T0";
    } catch (const std::exception& e) {
      delivery.error = failureText(e);
    }
    // A failure is never lost and never fatal: the window says why and keeps the last run on screen.
    // Stopped after its last sample is stopped all the same: never shown over "run stopped".
    const bool outdated = delivery.result &&
                          (generation != latest_.load() || delivery.result->summary.cancelled || job_stop.stop_requested());
    const bool population = delivery.result && !outdated && job.second.uncertainty.has_value();
    if (outdated)
      dropped_.fetch_add(1);
    else
      deliver(std::move(delivery));
    if (population) runPopulation(job.second, generation, job_stop);
    {
      const std::lock_guard lock(mutex_);
      running_ = false;
    }
  }
}

void SimulationWorker::runPopulation(const Scenario& scenario, std::uint64_t generation, std::stop_token stop) {
  Delivery delivery{generation, nullptr, {}, true, nullptr};
  try {
    MonteCarloOptions options;
    options.threads = 0;  // every core: the GUI thread only draws
    options.kept_runs = 16;
    auto result = std::make_shared<MonteCarloResult>(runMonteCarlo(samplePopulation(scenario), scenario.params(), options, stop));
    if (result->cancelled || generation != latest_.load()) {
      dropped_.fetch_add(1);
      return;
    }
    delivery.population = std::move(result);
  } catch (const std::bad_alloc&) {
    delivery.error = "not enough memory for the population's runs: fewer robots, a shorter duration or a longer T0";
  } catch (const std::exception& e) {
    delivery.error = failureText(e);
  }
  deliver(std::move(delivery));
}

void SimulationWorker::deliver(Delivery delivery) {
  {
    const std::lock_guard lock(mutex_);
    mailbox_.push_back(std::move(delivery));
  }
  wake_gui_.post();
}

void SimulationWorker::takeDeliveries() {
  std::vector<Delivery> deliveries;
  {
    const std::lock_guard lock(mutex_);
    deliveries.swap(mailbox_);
  }
  for (Delivery& d : deliveries) {
    if (d.band) {
      if (d.generation != latest_.load()) {
        dropped_.fetch_add(1);
      } else if (!d.population) {
        Q_EMIT bandFailed(QString::fromStdString(d.error), d.generation);
      } else {
        bands_.fetch_add(1);
        Q_EMIT bandFinished(std::move(d.population), d.generation);
      }
      continue;
    }
    if (!d.result) {
      Q_EMIT failed(QString::fromStdString(d.error), d.generation);
    } else if (d.generation == latest_.load()) {  // checked again: a request may have come meanwhile
      Q_EMIT finished(std::move(d.result), d.generation);
    } else {
      dropped_.fetch_add(1);
    }
  }
}

}  // namespace wmr::ui
