// The window as a tuning workbench (issue 15): each defect a new user tripped over, reproduced
// first, and each feature they asked for, driven as a user would on the offscreen platform.

#include <QLabel>
#include <QSlider>
#include <QDoubleSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QtTest>

#include "gui_test_main.hpp"
#include "window_fixture.hpp"
#include "panels/gains_panel.hpp"
#include "panels/robot_view.hpp"

using namespace wmr;
using namespace wmr::ui;

namespace {
constexpr std::size_t kK2 = 4;
}  // namespace

class WorkbenchTest : public QObject {
  Q_OBJECT

 private:
  testing::WindowFixture fx_;

 private Q_SLOTS:
  void cleanup() { fx_.close(); }

  /// Item 1: a time chosen on a long run, then a run that diverges before it, then the long run.
  void aDivergedRunShowsItsLastSampleAndTheChosenTimeComesBack() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    RobotView* robot = w.robotView();
    robot->timeSlider()->setValue(398);  // t = 39.80 s on circle-1 (T0 = 0.1 s)
    for (const FigureWidget* f : w.figures()) QVERIFY2(f->cursorText().startsWith("t = 39.80 s\n"), qPrintable(f->cursorText()));

    w.gainsPanel()->spinBox(kK2)->setValue(500);  // diverges at 13.23 s (issue 15)
    QTRY_VERIFY(w.currentResult()->scenario.gains.k2 == 500);
    const RunLog& diverged = w.currentResult()->log;
    QVERIFY(w.currentResult()->summary.status == RunStatus::Diverged);
    const Sample& last = diverged.samples.back();
    QVERIFY(last.t < 39.0);
    const QString end = QString("t = %1 s, the run's end (39.80 s kept)").arg(last.t, 0, 'f', 2);
    QCOMPARE(robot->time(), last.t);
    QCOMPARE(robot->timeLabel()->text(), end);
    for (const FigureWidget* f : w.figures()) {
      // The readout names the sample whose values it shows.
      QVERIFY2(f->cursorText().startsWith(end + "\n"), qPrintable(f->cursorText()));
      QCOMPARE(*f->timeCursor(), last.t);
    }
    QVERIFY(w.figures()[1]->cursorText().contains("x_r − x = " + QString::number(last.x_r - last.x, 'g', 4)));

    w.resetGains();
    QTRY_VERIFY(w.currentResult()->summary.status == RunStatus::Ok);
    QCOMPARE(robot->time(), w.currentResult()->log.samples[398].t);
    QCOMPARE(robot->timeSlider()->value(), 398);
    QCOMPARE(robot->timeLabel()->text(), QString("t = 39.80 s"));
    for (const FigureWidget* f : w.figures()) QVERIFY2(f->cursorText().startsWith("t = 39.80 s\n"), qPrintable(f->cursorText()));
  }
};

WMR_GUI_TEST_MAIN(WorkbenchTest)
#include "workbench_test.moc"
