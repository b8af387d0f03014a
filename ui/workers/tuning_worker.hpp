#pragma once
// The PSO off the GUI thread. The tuning thread writes the latest progress into a snapshot under
// a mutex and posts at most one "progress" notification at a time; the GUI takes the snapshot
// when it draws, so a fast swarm never floods the event loop. stop() returns at once; the run
// ends within one simulation and then reports "finished" with its best so far. The record (or
// the failure) goes through the same mutex, and a ThreadWake wakes the GUI thread: the tuning
// thread never calls into Qt (tests/tsan/README.md).

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QObject>
#include <QString>

#include "tuning/tuning_run.hpp"
#include "workers/thread_wake.hpp"

namespace wmr::ui {

using TuningRecordPtr = std::shared_ptr<const TuningRecord>;

/// The latest iteration as the GUI draws it.
struct TuningSnapshot {
  std::string label;
  std::size_t iteration = 0, total_iterations = 0, evaluations = 0;
  double best_fitness = 0.0;
  double elapsed_s = 0.0;
  double eta_s = 0.0;  ///< seconds left at the current pace (remainingSeconds)
  std::vector<std::size_t> tuned;  ///< the ControllerParams indices of the points' coordinates
  ControllerParams best;
  std::vector<Point> positions;    ///< this iteration's particles
  Point global_best;
  std::vector<OptimiserIteration> history;  ///< per iteration, without the particles (for the convergence plot)
};

/// What a run needs, all checked by start().
struct TuningJob {
  std::vector<Scenario> scenarios;  ///< the first is the one on screen; the rest are tuned jointly with it
  TuningRequest request;
};

class TuningWorker : public QObject {
  Q_OBJECT

 public:
  explicit TuningWorker(QObject* parent = nullptr);
  ~TuningWorker() override;  ///< stops and joins (within one simulation)

  /// Starts a run; false if one is going on. Invalid options arrive as failed().
  bool start(TuningJob job);
  /// Asks the run to stop; returns at once.
  void stop();
  bool isRunning() const { return running_.load(); }
  TuningSnapshot snapshot() const;

 Q_SIGNALS:
  void started();
  /// A new snapshot is there; not sent again until snapshot() has been taken.
  void progress();
  void finished(wmr::ui::TuningRecordPtr record);
  void failed(QString message);

 private:
  /// How a run ended: its record, or why there is none.
  struct Outcome {
    TuningRecordPtr record;  ///< null when the run failed
    std::string error;
  };
  void takeNews();  ///< GUI thread, when woken: emits progress, then finished or failed

  mutable std::mutex mutex_;
  TuningSnapshot snapshot_;        ///< guarded by mutex_
  mutable bool notified_ = false;  ///< a progress was posted and snapshot() not yet taken (mutex_)
  bool progress_due_ = false;      ///< a progress is to be emitted when woken (mutex_)
  std::optional<Outcome> outcome_;  ///< guarded by mutex_
  std::atomic<bool> running_{false};
  ThreadWake wake_gui_;
  std::jthread thread_;  // last: joins before the members above go
};

}  // namespace wmr::ui

Q_DECLARE_METATYPE(wmr::ui::TuningRecordPtr)
