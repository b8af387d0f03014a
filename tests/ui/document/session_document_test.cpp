#include "document/session_document.hpp"

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "io/session_io.hpp"

#include "support/paper_cases.hpp"

namespace wmr::ui {
namespace {

SessionDocument paperDocument() {
  std::vector<Scenario> cases;
  for (const std::string& name : testing::kPaperCaseNames) cases.push_back(testing::loadPaperCase(name));
  return SessionDocument(std::move(cases));
}

TEST(SessionDocumentTest, LoadingClearsTheEditsAndSavingClearsEverythingUnsaved) {
  SessionDocument doc = paperDocument();
  doc.load(*doc.builtin("line-1"), "line-1");
  EXPECT_EQ(doc.edits().title(), "line-1");
  doc.markEdited();
  EXPECT_TRUE(doc.edited());
  EXPECT_TRUE(doc.modified());
  doc.load(*doc.builtin("circle-2"), "");
  EXPECT_FALSE(doc.edited());
  EXPECT_EQ(doc.edits().title(), "file: circle-2");
  doc.markModified();
  EXPECT_FALSE(doc.edited());
  doc.markSaved("/tmp/s.json");
  EXPECT_FALSE(doc.modified());
  EXPECT_EQ(doc.path(), "/tmp/s.json");
  EXPECT_EQ(doc.builtin("nowhere"), nullptr);
}

TEST(SessionDocumentTest, TheRecoveryFileIsDueOnlyWhenSomethingUnsavedChangedSinceItWasWritten) {
  SessionDocument doc = paperDocument();
  EXPECT_FALSE(doc.recoveryDue(true, false)) << "nothing unsaved: nothing to recover";
  doc.markEdited();
  EXPECT_TRUE(doc.recoveryDue(false, false));
  doc.markRecovered();
  EXPECT_FALSE(doc.recoveryDue(false, true));
  EXPECT_TRUE(doc.recoveryDue(false, false)) << "the file is gone";
  EXPECT_TRUE(doc.recoveryDue(true, true));
  doc.markModified();  // a baseline pinned
  EXPECT_TRUE(doc.recoveryDue(false, true));
  doc.markRecovered();
  doc.markSaved("/tmp/s.json");
  EXPECT_FALSE(doc.recoveryDue(true, true));
}

TEST(SessionDocumentTest, CtrlSAsksBeforeReplacingAFileThatHoldsAnotherCaseNow) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("wmr_overwrite_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  SessionDocument doc = paperDocument();
  doc.load(*doc.builtin("circle-1"), "circle-1");
  const QString file = QString::fromStdString((dir / "s.json").string());
  {
    std::ofstream(file.toStdString()) << sessionToJson(doc.session({}, {0, 1})).dump(2);
  }
  EXPECT_EQ(doc.overwriteQuestion(file, builtinRegistry()), std::nullopt) << "it holds this case";
  doc.load(*doc.builtin("line-1"), "line-1");
  EXPECT_EQ(doc.overwriteQuestion(file, builtinRegistry()),
            QString("s.json now holds the session of circle-1, not line-1. Replace it with this session?"));
  {
    std::ofstream(file.toStdString()) << "{not a session";
  }
  EXPECT_EQ(doc.overwriteQuestion(file, builtinRegistry()),
            QString("s.json now holds something other than a session of this window, not line-1. Replace it with this session?"));
  std::filesystem::remove_all(dir);
  EXPECT_EQ(doc.overwriteQuestion(file, builtinRegistry()), std::nullopt) << "gone: nothing to lose";
}

TEST(SessionDocumentTest, JointTuningTakesEachOtherCaseWithItsOwnSettingsAndTheCurrentControllerAndGains) {
  std::vector<Scenario> cases;
  for (const std::string& name : testing::kPaperCaseNames) cases.push_back(testing::loadPaperCase(name));
  for (Scenario& c : cases)
    if (c.name == "line-2") c.fractional.memory = 400;
  SessionDocument doc(std::move(cases));
  Scenario current = testing::loadPaperCase("circle-1");
  current.controller = builtinRegistry().controller("fopid");
  current.gains.k1 = 0.77;
  current.fractional.mu = 0.9;
  current.fractional.memory = 50;
  TuningRequest request;
  request.joint_with = {"line-2", "circle-1", "nowhere"};  // the current case and unknown names are skipped
  doc.load(current, "circle-1");
  const std::vector<Scenario> scenarios = doc.tuningScenarios(request);
  ASSERT_EQ(scenarios.size(), 2u);
  EXPECT_EQ(scenarios[0].name, "circle-1");
  EXPECT_EQ(scenarios[1].name, "line-2");
  EXPECT_EQ(scenarios[1].controllerName(), "fopid");
  EXPECT_EQ(scenarios[1].gains.k1, 0.77);
  EXPECT_EQ(scenarios[1].fractional.mu, 0.9);
  EXPECT_EQ(scenarios[0].fractional.memory, 50u);
  EXPECT_EQ(scenarios[1].fractional.memory, 400u) << "each case's own FOPID memory, as a joint tuning on the command line";
  EXPECT_EQ(scenarios[1].simulation.duration_s, testing::loadPaperCase("line-2").simulation.duration_s);
}

TEST(SessionDocumentTest, TheReportCarriesTheTuningRecordOnlyWhenTheGainsOnScreenAreItsBest) {
  SessionDocument doc = paperDocument();
  EXPECT_THROW((void)doc.reportCase(), std::runtime_error);  // nothing to export before a run
  const Scenario s = testing::loadPaperCase("circle-1");
  doc.setResult(std::make_shared<const CaseRun>(runCase(s)));
  auto record = std::make_shared<TuningRecord>();
  record->best = s.params();
  doc.setTuning(record);
  EXPECT_EQ(doc.reportCase().tuning, record);
  record->best.gains.k1 += 1.0;
  EXPECT_EQ(doc.reportCase().tuning, nullptr);
}

TEST(SessionDocumentTest, TheReportFormatIsTheFileNamesExtension) {
  SessionDocument doc = paperDocument();
  doc.setResult(std::make_shared<const CaseRun>(runCase(testing::loadPaperCase("circle-1"))));
  const std::vector<CaseResult> cases{doc.reportCase()};
  EXPECT_EQ(reportForExtension(cases, "v", "/tmp/r.JSON").front(), '{');
  EXPECT_EQ(reportForExtension(cases, "v", "r.md").rfind("# WMR Tuner report", 0), 0u);
  EXPECT_EQ(reportForExtension(cases, "v", "r.csv").rfind("case,", 0), 0u);
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)reportForExtension(cases, "v", "r.txt"); }),
            "r.txt: unknown report format '.txt' (use .json, .md or .csv)");
}

}  // namespace
}  // namespace wmr::ui
