// The words the window says of a run: its status line and the verdict beside it, with each
// remark in the colour of its weight.

#include "panels/run_verdict.hpp"

#include <gtest/gtest.h>

#include "common/value_check.hpp"
#include "support/paper_cases.hpp"

namespace wmr::ui {
namespace {

TEST(RunVerdictTest, AnOkRunSaysItsScoresAndEachPeakInTheColourOfItsWeight) {
  CaseRun run = runCase(testing::loadPaperCase("circle-1"));
  ASSERT_EQ(run.summary.status, RunStatus::Ok);
  RunVerdict v = runVerdict(run);
  EXPECT_EQ(v.status_line.toStdString(), "circle-1 · paper-pid · ok · MSE x " + formatScientific(run.summary.metrics.mse_x) +
                                             ", y " + formatScientific(run.summary.metrics.mse_y) + ", θ " +
                                             formatScientific(run.summary.metrics.mse_theta) + " · ITAE " +
                                             formatScientific(run.summary.metrics.itae));
  // The paper's gains on its circle: peaks within 3 times the reference's, so plain words.
  EXPECT_EQ(v.html.toStdString(), "ok · |v| " + formatSignificant(run.summary.metrics.peak_v) + " m/s · |ω| " +
                                      formatSignificant(run.summary.metrics.peak_omega) + " rad/s");
  EXPECT_TRUE(v.tooltip.startsWith("ok · peak |v| "));

  // A spin of 12 times the reference's ω is red, a speed of 4 times its v amber; a reference
  // beyond the drive is counted.
  run.summary.metrics.peak_omega = 12.0 * std::max(run.reference_peak_omega, 1.0);
  run.summary.metrics.peak_v = 4.0 * std::max(run.reference_peak_v, 0.1);
  run.reference_beyond_drive = {{0.0, 0.0}, {1.0, 1.0}};
  v = runVerdict(run);
  EXPECT_TRUE(v.status_line.endsWith(" · the reference asks more than the drive's wheel speed at 2 samples (red on the trajectory)"));
  EXPECT_TRUE(v.html.contains("<span style=\"color:#b9770e\">|v| ")) << v.html.toStdString();
  EXPECT_TRUE(v.html.contains("<b style=\"color:#c0392b\">|ω| ")) << v.html.toStdString();
}

TEST(RunVerdictTest, ADivergedRunSaysWhenInRedAndNoNumberOfItsDivergence) {
  Scenario s = testing::loadPaperCase("line-2");
  s.gains.k1 = 0.5;  // diverges on line-2 (docs/reading-the-paper.md: the edge is not monotone)
  const CaseRun run = runCase(s);
  ASSERT_EQ(run.summary.status, RunStatus::Diverged);
  const RunVerdict v = runVerdict(run);
  EXPECT_EQ(v.status_line, QString("line-2 · paper-pid · DIVERGED at t = %1 s: these gains do not track the reference")
                               .arg(*run.summary.diverged_at_s, 0, 'f', 2));
  EXPECT_EQ(v.html, "<b style=\"color:#c0392b\">diverged</b>");  // no peak: a diverged run's are the divergence's
  EXPECT_FALSE(v.status_line.contains("nan", Qt::CaseInsensitive));
  EXPECT_TRUE(v.tooltip.startsWith("diverged\n\n"));
}

}  // namespace
}  // namespace wmr::ui
