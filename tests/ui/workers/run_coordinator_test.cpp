// The run coordinator without a window: what it refuses to run, what each built-in case runs for
// the edited one, and that the All cases view's runs wait until it is shown.

#include "workers/run_coordinator.hpp"

#include <algorithm>

#include <QCoreApplication>
#include <gtest/gtest.h>

#include "support/paper_cases.hpp"
#include "support/qt_support.hpp"

namespace wmr::ui {
namespace {

using testing::waitFor;

std::vector<Scenario> paperCases() {
  std::vector<Scenario> cases;
  for (const std::string& name : testing::kPaperCaseNames) cases.push_back(testing::loadPaperCase(name));
  return cases;
}

TEST(RunCoordinatorTest, ACaseThatIsNotValidOrSamplesANumberItLacksIsNotRunAndTheMessageNamesIt) {
  Scenario s = testing::loadPaperCase("circle-1");
  s.simulation.duration_s = -3.0;
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)RunCoordinator::runnable(s); }).rfind("simulation.duration_s", 0), 0u);
  s = testing::loadPaperCase("circle-1");
  UncertaintySettings u;
  u.parameters.push_back({"plant.friction.coulomb_Nm", {}});
  s.uncertainty = u;  // a friction draw on a plant without friction
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)RunCoordinator::runnable(s); }).rfind("uncertainty.parameters.plant.friction.coulomb_Nm", 0),
            0u);
  RunCoordinator runs(paperCases());
  EXPECT_THROW(runs.runEdited(s), std::invalid_argument);
  EXPECT_FALSE(runs.busy());
}

TEST(RunCoordinatorTest, EachBuiltInCaseRunsItsOwnSettingsWithTheEditedControllerAndGainsAndNoPopulation) {
  Scenario builtin = testing::loadPaperCase("line-2");
  builtin.fractional.memory = 400;
  Scenario edited = testing::loadPaperCase("circle-1");
  edited.controller = builtinRegistry().controller("fopid");
  edited.gains.k2 = 7.5;
  edited.fractional.lambda = 0.9;
  edited.fractional.memory = 50;
  UncertaintySettings u;
  u.parameters.push_back({"robot.mass_kg", {}});
  edited.uncertainty = u;
  const Scenario s = RunCoordinator::caseWith(builtin, edited);
  EXPECT_EQ(s.name, "line-2");
  EXPECT_EQ(s.simulation.duration_s, builtin.simulation.duration_s);
  EXPECT_EQ(s.trajectory.typeName(), builtin.trajectory.typeName());
  EXPECT_EQ(s.controllerName(), "fopid");
  EXPECT_EQ(s.gains.k2, 7.5);
  EXPECT_EQ(s.fractional.lambda, 0.9);
  EXPECT_EQ(s.fractional.memory, 400u) << "the case's own memory, not the edited case's";
  EXPECT_FALSE(s.uncertainty);
}

TEST(RunCoordinatorTest, TheAllCasesRunsWaitUntilTheViewIsShownAndThenRunTheLatestEdit) {
  RunCoordinator runs(paperCases());
  std::vector<CaseRunPtr> rows(runs.caseCount());
  std::size_t arrived = 0;
  QObject::connect(&runs, &RunCoordinator::caseRowFinished, [&](int row, const CaseRunPtr& r) {
    rows.at(static_cast<std::size_t>(row)) = r;
    ++arrived;
  });
  CaseRunPtr main;
  QObject::connect(runs.caseWorker(), &SimulationWorker::finished, [&](const CaseRunPtr& r, quint64) { main = r; });
  Scenario edited = testing::loadPaperCase("circle-1");
  edited.gains.k1 = 0.25;
  runs.runEdited(edited);
  edited.gains.k1 = 0.35;
  runs.runEdited(edited);
  ASSERT_TRUE(waitFor([&] { return main && main->scenario.gains.k1 == 0.35; }, 20000));
  EXPECT_EQ(arrived, 0u) << "hidden: no case runs";

  runs.setCasesActive(true);
  ASSERT_TRUE(waitFor([&] { return std::all_of(rows.begin(), rows.end(), [](const CaseRunPtr& r) { return r != nullptr; }); },
                      60000));
  QCoreApplication::processEvents(QEventLoop::AllEvents, 300);  // a late second run would be here by now
  EXPECT_EQ(arrived, rows.size()) << "the latest edit, once";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    // Each case's own file with the edited gain, by hand.
    Scenario expected = testing::loadPaperCase(testing::kPaperCaseNames[i]);
    expected.gains.k1 = 0.35;
    EXPECT_EQ(rows[i]->scenario.name, testing::kPaperCaseNames[i]);
    EXPECT_EQ(rows[i]->scenario.gains.k1, 0.35);
    EXPECT_EQ(rows[i]->summary.status, testing::simulate(expected).status);
    EXPECT_EQ(rows[i]->summary.metrics.mse_x, testing::simulate(expected).metrics.mse_x);
  }
}

TEST(RunCoordinatorTest, ATuningThatCannotRunIsRefusedBeforeItStarts) {
  RunCoordinator runs(paperCases());
  TuningJob job;
  job.scenarios = {testing::loadPaperCase("circle-1")};
  job.scenarios.front().simulation.step_s = 1.0;  // longer than T0
  EXPECT_EQ(testing::invalidArgumentMessage([&] { runs.startTuning(job); }).rfind("simulation.step_s", 0), 0u);
  job.scenarios = {testing::loadPaperCase("circle-1")};
  job.request.optimiser = "simplex-of-doom";
  EXPECT_NE(testing::invalidArgumentMessage([&] { runs.startTuning(job); }), "(no exception)");
  EXPECT_THROW(runs.startTuning(TuningJob{}), std::invalid_argument);
  EXPECT_FALSE(runs.tuning());
}

}  // namespace
}  // namespace wmr::ui
