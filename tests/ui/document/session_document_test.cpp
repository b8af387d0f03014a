#include "document/session_document.hpp"

#include <gtest/gtest.h>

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

TEST(SessionDocumentTest, JointTuningTakesEachOtherCaseWithItsOwnSettingsAndTheCurrentControllerAndGains) {
  SessionDocument doc = paperDocument();
  Scenario current = testing::loadPaperCase("circle-1");
  current.controller = builtinRegistry().controller("fopid");
  current.gains.k1 = 0.77;
  current.fractional.mu = 0.9;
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
