// The two workers on their own: latest wins, and the PSO in the window gives the headless result.

#include <algorithm>
#include <mutex>
#include <thread>
#include <vector>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <gtest/gtest.h>

#include "support/paper_cases.hpp"
#include "support/qt_support.hpp"
#include "workers/simulation_worker.hpp"
#include "workers/thread_wake.hpp"
#include "workers/tuning_worker.hpp"

namespace wmr::ui {
namespace {

using testing::waitFor;

// The hand-over both workers use: data into a mailbox under a std::mutex, then post(); the owner
// is woken on its own thread, once for a burst of posts, and finds everything in the mailbox.
TEST(ThreadWakeTest, PostsFromOtherThreadsArriveOnTheOwnersThreadCoalescedAndComplete) {
  ThreadWake wake;
  std::mutex mutex;
  std::vector<int> mailbox, received;
  int woken = 0;
  bool on_owner_thread = true;
  QObject::connect(&wake, &ThreadWake::woken, [&] {
    ++woken;
    on_owner_thread = on_owner_thread && QThread::currentThread() == QCoreApplication::instance()->thread();
    const std::lock_guard lock(mutex);
    received.insert(received.end(), mailbox.begin(), mailbox.end());
    mailbox.clear();
  });
  constexpr int kThreads = 4, kPosts = 500;
  {
    std::vector<std::jthread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] {
        for (int i = 0; i < kPosts; ++i) {
          {
            const std::lock_guard lock(mutex);
            mailbox.push_back(t * kPosts + i);
          }
          wake.post();
        }
      });
  }  // all posted before the owner's event loop runs at all
  ASSERT_TRUE(waitFor([&] { return woken > 0; }));
  QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  EXPECT_EQ(woken, 1) << "2000 posts made while the owner was busy wake it once";
  EXPECT_TRUE(on_owner_thread);
  ASSERT_EQ(received.size(), static_cast<std::size_t>(kThreads * kPosts));
  std::vector<bool> seen(kThreads * kPosts, false);
  for (const int v : received) seen[static_cast<std::size_t>(v)] = true;
  EXPECT_EQ(std::count(seen.begin(), seen.end(), true), kThreads * kPosts);
  // A later post wakes it again.
  wake.post();
  ASSERT_TRUE(waitFor([&] { return woken == 2; }));
}

TEST(SimulationWorkerTest, OnlyTheLatestRequestIsDeliveredAndItIsTheHeadlessRun) {
  SimulationWorker worker;
  std::vector<std::pair<CaseRunPtr, quint64>> got;
  QObject::connect(&worker, &SimulationWorker::finished, [&](const CaseRunPtr& r, quint64 g) { got.push_back({r, g}); });
  Scenario s = testing::loadPaperCase("circle-1");
  quint64 last = 0;
  for (int i = 0; i < 20; ++i) {
    s.gains.k1 = 0.2 + 0.01 * i;
    last = worker.request(s);
  }
  ASSERT_TRUE(waitFor([&] { return !worker.busy() && !got.empty(); }));
  QCoreApplication::processEvents();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].second, last);
  EXPECT_EQ(got[0].first->scenario.gains.k1, s.gains.k1);
  // Each request either was replaced before it started or ran and was outdated: all but one.
  EXPECT_EQ(worker.resultsDropped(), 19u);
  EXPECT_GE(worker.runsStarted(), 1u);
  // Bit-identical with a direct simulation of the same scenario.
  RunLog log;
  const RunSummary direct = testing::simulate(s, &log);
  EXPECT_EQ(got[0].first->summary.metrics.mse_x, direct.metrics.mse_x);
  EXPECT_EQ(got[0].first->log.samples.size(), log.samples.size());
}

TEST(SimulationWorkerTest, AFailingRunIsReportedNotFatal) {
  SimulationWorker worker;
  QString message;
  bool finished = false;
  QObject::connect(&worker, &SimulationWorker::failed, [&](const QString& m, quint64) { message = m; });
  QObject::connect(&worker, &SimulationWorker::finished, [&](const CaseRunPtr&, quint64) { finished = true; });
  Scenario s = testing::loadPaperCase("circle-1");
  s.gains.k2 = -1.0;  // not validated by the caller: the case assembly itself refuses it
  worker.request(s);
  ASSERT_TRUE(waitFor([&] { return !message.isEmpty(); }));
  EXPECT_TRUE(message.contains("controller.gains.k2")) << message.toStdString();
  EXPECT_FALSE(finished);
  // The worker goes on serving.
  worker.request(testing::loadPaperCase("circle-1"));
  ASSERT_TRUE(waitFor([&] { return finished; }));
}

TuningRecordPtr tuneInWorker(std::size_t threads) {
  TuningWorker worker;
  TuningRecordPtr record;
  std::size_t progress = 0;
  QObject::connect(&worker, &TuningWorker::finished, [&](const TuningRecordPtr& r) { record = r; });
  QObject::connect(&worker, &TuningWorker::progress, [&] {
    ++progress;
    (void)worker.snapshot();
  });
  TuningJob job;
  job.scenarios = {testing::loadPaperCase("circle-1")};
  job.request.pso.particles = 10;
  job.request.pso.iterations = 6;
  job.request.seed = 7;
  job.request.pso.threads = threads;
  EXPECT_TRUE(worker.start(job));
  EXPECT_FALSE(worker.start(job));  // one run at a time
  EXPECT_TRUE(waitFor([&] { return record != nullptr; }));
  EXPECT_GE(progress, 1u);
  EXPECT_FALSE(worker.isRunning());
  const TuningSnapshot last = worker.snapshot();
  EXPECT_EQ(last.iteration, 6u);
  EXPECT_EQ(last.history.size(), 6u);
  EXPECT_EQ(last.positions.size(), 10u);
  EXPECT_EQ(last.best, record->best);
  return record;
}

TEST(TuningWorkerTest, TheSameSeedGivesTheHeadlessResultWhateverTheThreadCount) {
  const TuningRecordPtr one = tuneInWorker(1), two = tuneInWorker(2);
  ASSERT_TRUE(one && two);
  EXPECT_EQ(one->best, two->best);
  EXPECT_EQ(one->result.best_fitness, two->result.best_fitness);
  PsoOptions pso;
  pso.particles = 10;
  pso.iterations = 6;
  const TuningRecord headless = tuneGains({testing::loadPaperCase("circle-1")}, testing::requestWith(pso, 7));
  EXPECT_EQ(one->best, headless.best);
}

TEST(TuningWorkerTest, InvalidOptionsArriveAsOneMessage) {
  TuningWorker worker;
  QString message;
  QObject::connect(&worker, &TuningWorker::failed, [&](const QString& m) { message = m; });
  TuningJob job;
  job.scenarios = {testing::loadPaperCase("circle-1")};
  job.request.pso.particles = 0;
  ASSERT_TRUE(worker.start(job));
  ASSERT_TRUE(waitFor([&] { return !message.isEmpty(); }));
  EXPECT_TRUE(message.contains("particles")) << message.toStdString();
  EXPECT_FALSE(worker.isRunning());
}

TEST(TuningWorkerTest, StopEndsARunWithItsBestSoFar) {
  TuningWorker worker;
  TuningRecordPtr record;
  QObject::connect(&worker, &TuningWorker::finished, [&](const TuningRecordPtr& r) { record = r; });
  TuningJob job;
  job.scenarios = {testing::loadPaperCase("circle-1")};
  job.request.pso.iterations = 100000;
  ASSERT_TRUE(worker.start(job));
  ASSERT_TRUE(waitFor([&] { return worker.snapshot().iteration >= 2; }));
  worker.stop();
  ASSERT_TRUE(waitFor([&] { return record != nullptr; }, 5000));
  EXPECT_EQ(record->result.status, OptimiserStatus::Cancelled);
  EXPECT_LT(record->result.history.size(), 100000u);
  EXPECT_GE(record->result.history.size(), 2u);
}

}  // namespace
}  // namespace wmr::ui
