// The gains panel's scores table on a laptop's dock: every score is whole, not cut to "4.023e-…".
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QTableWidget>

#include "panels/gains_panel.hpp"
#include "scenario/case_run.hpp"
#include "support/paper_cases.hpp"

namespace wmr::ui {
namespace {

TEST(GainsPanelTest, WithABaselineEveryScoreIsWholeInALaptopsDock) {
  Scenario s = testing::loadPaperCase("circle-1");
  const CaseRun baseline = runCase(s);
  s.gains.k1 = 0.8;  // peak |τ| +160.5 %: a wide Δ column
  const CaseRun run = runCase(s);
  GainsPanel panel;
  // What the Gains dock gives the panel at 1366 × 768: 348 px, less its scroll bar.
  panel.resize(334, 900);
  panel.show();
  QCoreApplication::processEvents();
  panel.showScores(&run, &baseline);
  QCoreApplication::processEvents();
  QTableWidget* scores = panel.scores();
  ASSERT_LE(scores->width(), 334);
  int checked = 0;
  for (int r = 0; r < scores->rowCount(); ++r)
    for (int c = 0; c < scores->columnCount(); ++c) {
      if (scores->isColumnHidden(c) || scores->item(r, c) == nullptr) continue;
      const QString text = scores->item(r, c)->text();
      const int needed = scores->fontMetrics().horizontalAdvance(text) + 6;  // the cell's padding
      EXPECT_LE(needed, scores->columnWidth(c)) << text.toStdString() << " in column " << c;
      ++checked;
    }
  EXPECT_GE(checked, 4 * 7);  // this run, paper, baseline and Δ % of the seven scores at least
  EXPECT_EQ(scores->item(GainsPanel::kMseX, GainsPanel::kThisRun)->text(), QString::number(run.summary.metrics.mse_x, 'e', 3));
  // From 100 % on, Δ has no decimals: peak |τ| rose 160.5 %.
  EXPECT_EQ(scores->item(GainsPanel::kPeakTau, GainsPanel::kDelta)->text(), QString("+161 %"));
}

}  // namespace
}  // namespace wmr::ui
