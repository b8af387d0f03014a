#pragma once
// Re-simulation off the GUI thread, latest wins (a scenario with an uncertainty is followed, on the
// same request, by its population's run on every core: the nominal result first, the band as soon
// as it is ready, both dropped once a newer request comes): a request replaces any request that has not
// started, stops the run in flight (within 256 samples), and a result whose request has been
// superseded is dropped, never shown. So a slider dragged across a long case never waits for
// outdated runs. Results reach the GUI thread through a mailbox under the worker's mutex and a
// ThreadWake (the worker thread never calls into Qt: tests/tsan/README.md).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include <QObject>
#include <QString>

#include "scenario/case_run.hpp"
#include "study/monte_carlo.hpp"
#include "workers/thread_wake.hpp"

namespace wmr::ui {

using CaseRunPtr = std::shared_ptr<const CaseRun>;
using MonteCarloPtr = std::shared_ptr<const MonteCarloResult>;

/// A run's log, sharing the run's ownership (null for none).
inline std::shared_ptr<const RunLog> logOf(const CaseRunPtr& run) {
  return run ? std::shared_ptr<const RunLog>(run, &run->log) : nullptr;
}

class SimulationWorker : public QObject {
  Q_OBJECT

 public:
  explicit SimulationWorker(QObject* parent = nullptr);
  ~SimulationWorker() override;  ///< stops the thread (after the run in flight, if any)

  /// Queues the scenario (already validated) and returns its generation number.
  std::uint64_t request(Scenario scenario);
  std::uint64_t latestRequest() const { return latest_.load(); }
  /// Runs started, and results dropped because a newer request came (for tests and benchmarks).
  std::size_t runsStarted() const { return started_.load(); }
  std::size_t resultsDropped() const { return dropped_.load(); }
  /// Populations delivered (for tests and benchmarks).
  std::size_t bandsDelivered() const { return bands_.load(); }
  /// True while a request is waiting or running.
  bool busy() const;
  /// The run in flight, for a progress bar: how long it has run, and its samples done of all.
  struct Progress {
    bool running = false;
    double elapsed_s = 0.0;
    std::size_t done = 0, total = 0;
    double sample_period_s = 0.0;
  };
  Progress progress() const;
  /// Stops the run in flight and drops a request not started: the last result shown stays.
  void stopRun();

 Q_SIGNALS:
  /// On the GUI thread, only for the latest request.
  void finished(wmr::ui::CaseRunPtr result, quint64 generation);
  /// A run that could not be made (out of memory, or an exception of the model).
  void failed(QString message, quint64 generation);
  /// The population of the latest request's uncertainty, simulated with its gains (docs/model.md §11).
  void bandFinished(wmr::ui::MonteCarloPtr result, quint64 generation);
  /// Its population could not be drawn or run (a sample that is no valid robot).
  void bandFailed(QString message, quint64 generation);

 private:
  /// What a run left for the GUI thread: a result, or why there is none.
  struct Delivery {
    std::uint64_t generation = 0;
    CaseRunPtr result;  ///< null when the run failed
    std::string error;
    bool band = false;   ///< the population's delivery
    MonteCarloPtr population = nullptr;  ///< band: null when it failed
  };
  /// The population's run after the nominal one; false when a newer request stopped it.
  void runPopulation(const Scenario& scenario, std::uint64_t generation, std::stop_token stop);
  void loop(std::stop_token stop);
  void deliver(Delivery delivery);  ///< worker thread: into the mailbox, then wakes the GUI thread
  void takeDeliveries();            ///< GUI thread: empties the mailbox and emits

  mutable std::mutex mutex_;
  std::condition_variable_any wake_;
  std::optional<std::pair<std::uint64_t, Scenario>> pending_;
  bool running_ = false;
  std::stop_source running_stop_;  ///< of the run in flight (guarded by mutex_)
  std::chrono::steady_clock::time_point running_since_;  ///< guarded by mutex_
  std::size_t running_total_ = 0;                        ///< its samples (guarded by mutex_)
  double running_period_ = 0.0;                          ///< its T0 (guarded by mutex_)
  std::atomic<std::size_t> running_done_{0};             ///< written by the simulator
  std::vector<Delivery> mailbox_;  ///< guarded by mutex_
  ThreadWake wake_gui_;
  std::atomic<std::uint64_t> latest_{0};
  std::atomic<std::size_t> started_{0}, dropped_{0}, bands_{0};
  std::jthread thread_;  // last: joins before the members above go
};

}  // namespace wmr::ui

Q_DECLARE_METATYPE(wmr::ui::CaseRunPtr)
Q_DECLARE_METATYPE(wmr::ui::MonteCarloPtr)
