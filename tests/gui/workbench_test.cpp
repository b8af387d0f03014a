// The window as a tuning workbench (issue 15): each defect a new user tripped over, reproduced
// first, and each feature they asked for, driven as a user would on the offscreen platform.

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QListWidget>
#include <QTimer>
#include <QSlider>
#include <QDoubleSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QtTest>

#include "gui_test_main.hpp"
#include "window_fixture.hpp"
#include "panels/gains_panel.hpp"
#include "control/parameters.hpp"
#include "panels/pso_panel.hpp"
#include "panels/scenario_panel.hpp"
#include "panels/robot_view.hpp"

using namespace wmr;
using namespace wmr::ui;

namespace {
constexpr std::size_t kK1 = 3, kK2 = 4;

/// Presses keys on a widget and returns the title of the modal dialog they opened (closed at
/// once), or nothing.
QString dialogOpenedBy(QWidget* target, Qt::Key key, Qt::KeyboardModifiers modifiers) {
  QString title;
  QTimer closer;
  closer.setInterval(20);
  QObject::connect(&closer, &QTimer::timeout, [&] {
    if (QWidget* modal = QApplication::activeModalWidget()) {
      title = modal->windowTitle();
      modal->close();
    }
  });
  closer.start();
  QTest::keyClick(target, key, modifiers);
  QTest::qWait(50);
  return title;
}

QAction* actionNamed(MainWindow& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}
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

  /// Item 2: the window's keys while a box has the focus, as after typing a gain and Return.
  void theWindowsShortcutsWorkWhileABoxHasTheFocusAndSpaceTicksAFocusedBox() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.activateWindow();
    QDoubleSpinBox* k1 = w.gainsPanel()->spinBox(kK1);
    k1->setFocus();
    QTRY_VERIFY(k1->hasFocus());
    k1->selectAll();
    QTest::keyClicks(k1, "0.4");
    QTest::keyClick(k1, Qt::Key_Return);
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.4);
    QVERIFY(k1->hasFocus());
    QCOMPARE(dialogOpenedBy(k1, Qt::Key_E, Qt::ControlModifier), QString("Export figures"));
    // Ctrl+Shift+S is bound and named in the menu.
    QAction* save_as = actionNamed(w, "Save session as…");
    QVERIFY(save_as != nullptr);
    QCOMPARE(save_as->shortcut(), QKeySequence("Ctrl+Shift+S"));
    w.activateWindow();  // as a window manager does when a dialog closes
    QTRY_VERIFY(w.isActiveWindow() && k1->hasFocus());
    QCOMPARE(dialogOpenedBy(k1, Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier), QString("Save the session"));
    w.activateWindow();
    QTRY_VERIFY(w.isActiveWindow() && k1->hasFocus());
    // The box keeps its own editing keys: Ctrl+A selects its text, and what is typed replaces it.
    QTest::keyClick(k1, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(k1, "0.5");
    QTest::keyClick(k1, Qt::Key_Return);
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.5);

    // Space ticks a focused tick box of the joint cases, and does not play the robot view.
    QListWidget* joint = w.psoPanel()->jointList();
    w.psoPanel()->window()->activateWindow();
    joint->setFocus();
    joint->setCurrentRow(0);
    QTRY_VERIFY(joint->hasFocus());
    const Qt::CheckState before = joint->item(0)->checkState();
    QTest::keyClick(joint, Qt::Key_Space);
    QVERIFY(joint->item(0)->checkState() != before);
    QVERIFY(!w.robotView()->isPlaying());
    // Elsewhere (the robot view's time slider) Space still plays and pauses.
    w.robotView()->timeSlider()->setFocus();
    QTRY_VERIFY(w.robotView()->timeSlider()->hasFocus());
    QTest::keyClick(w.robotView()->timeSlider(), Qt::Key_Space);
    QVERIFY(w.robotView()->isPlaying());
    QTest::keyClick(w.robotView()->timeSlider(), Qt::Key_Space);
    QVERIFY(!w.robotView()->isPlaying());
  }

  /// Item 5: what the window says agrees with the code and names what the user sees.
  void theTextsNameTheUnitsTheLabelsAndTheProjectsOwnModelDocument() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    // No text points outside the repository; the model document is docs/model.md.
    for (QWidget* child : w.findChildren<QWidget*>()) {
      QVERIFY2(!child->toolTip().contains("MODEL.md"), qPrintable(child->toolTip()));
      QVERIFY2(!child->toolTip().contains("shared/"), qPrintable(child->toolTip()));
    }
    // Each gain's box shows its unit; its tooltip cites the equation the gain enters (22, 23-24, 35).
    for (std::size_t i = 0; i < 7; ++i) {
      const QString unit = QString::fromUtf8(kParameters[i].unit.data(), static_cast<int>(kParameters[i].unit.size()));
      QCOMPARE(w.gainsPanel()->spinBox(i)->suffix(), unit == "-" ? QString() : " " + unit);
      const QString tip = w.gainsPanel()->slider(i)->toolTip();
      const char* eq = i < 3 ? "eq. (35)" : i < 6 ? "eq. (22)" : "eq. (23-24)";
      QVERIFY2(tip.contains(eq) && tip.contains("[" + unit + "]"), qPrintable(tip));
    }
    QCOMPARE(w.gainsPanel()->spinBox(kK1)->text(), QString("0.30000 1/s"));
    // A scenario error names the box's label, then the file key.
    w.scenarioPanel()->massBox()->setValue(0.0);
    const QString error = w.scenarioPanel()->errorLabel()->text();
    QVERIFY2(error.startsWith("mass m: ") && error.endsWith("(file key robot.mass_kg)"), qPrintable(error));
  }
};

WMR_GUI_TEST_MAIN(WorkbenchTest)
#include "workbench_test.moc"
