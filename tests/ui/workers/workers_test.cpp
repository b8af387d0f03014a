// The two workers on their own: latest wins, and the PSO in the window gives the headless result.

#include <QCoreApplication>
#include <QElapsedTimer>
#include <gtest/gtest.h>

#include "support/paper_cases.hpp"
#include "support/qt_support.hpp"
#include "workers/simulation_worker.hpp"
#include "workers/tuning_worker.hpp"

namespace wmr::ui {
namespace {

using testing::waitFor;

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
