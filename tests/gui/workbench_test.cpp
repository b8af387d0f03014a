// The window as a tuning workbench (issue 15): each defect a new user tripped over, reproduced
// first, and each feature they asked for, driven as a user would on the offscreen platform.

#include <algorithm>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QScrollArea>
#include <QFileDialog>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QListWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QUndoView>
#include <QTimer>

#include <fstream>
#include <sstream>
#include <QSlider>
#include <QSpinBox>
#include <QWheelEvent>
#include <QDoubleSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QtTest>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_legend_label.h>

#include "gui_test_main.hpp"
#include "window_fixture.hpp"
#include "document/edit_history.hpp"
#include "panels/cases_panel.hpp"
#include "panels/gain_sets_panel.hpp"
#include "io/gain_sets.hpp"
#include "io/session_io.hpp"
#include "panels/gains_panel.hpp"
#include "plots/figure_widget.hpp"
#include "plots/study_plots.hpp"
#include "scenario/case_run.hpp"
#include "arena/arena_scene.hpp"
#include "control/parameters.hpp"
#include "panels/pso_panel.hpp"
#include "panels/scenario_panel.hpp"
#include "sim/tracking_metrics.hpp"
#include "panels/robot_view.hpp"

using namespace wmr;
using namespace wmr::ui;

namespace {
constexpr std::size_t kK1 = 3, kK2 = 4;

/// Presses keys on a widget and returns the title of the modal dialog they opened (closed at
/// once), or nothing; a file dialog's folder goes to *folder.
QString dialogOpenedBy(QWidget* target, Qt::Key key, Qt::KeyboardModifiers modifiers, QString* folder = nullptr) {
  QString title;
  QTimer closer;
  closer.setInterval(20);
  QObject::connect(&closer, &QTimer::timeout, [&] {
    if (QWidget* modal = QApplication::activeModalWidget()) {
      title = modal->windowTitle();
      if (auto* files = qobject_cast<QFileDialog*>(modal); files && folder) *folder = files->directory().absolutePath();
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
    const QString end = QString("t = %1 s, end (39.80 s kept)").arg(last.t, 0, 'f', 2);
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

    // A time between two samples (a plot's Shift+click, playback) is no run's end.
    w.robotView()->setTime(5.437);
    w.moveTimeCursors();
    QCOMPARE(robot->timeLabel()->text(), QString("t = 5.40 s"));
    for (const FigureWidget* f : w.figures()) QVERIFY2(f->cursorText().startsWith("t = 5.40 s\n"), qPrintable(f->cursorText()));

    // Past the end of a whole run (the time axis runs to 70 s, circle-1 to 62.83 s), or a shorter
    // case loaded: the run's end is the time chosen, and no box says "end (… kept)".
    const double run_end = w.currentResult()->log.samples.back().t;
    w.robotView()->setTime(67.51);
    w.moveTimeCursors();
    QCOMPARE(robot->chosenTime(), run_end);
    QVERIFY(!robot->endsBeforeChosenTime());
    QCOMPARE(robot->timeLabel()->text(), QString("t = %1 s").arg(run_end, 0, 'f', 2));
    for (const FigureWidget* f : w.figures()) QVERIFY2(!f->cursorText().contains("kept"), qPrintable(f->cursorText()));
    QVERIFY(w.loadCase("line-2"));  // 60 s
    QTRY_VERIFY(w.currentResult()->scenario.name == "line-2");
    QCOMPARE(robot->chosenTime(), w.currentResult()->log.samples.back().t);
    QVERIFY(!robot->timeLabel()->text().contains("kept"));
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
    // A click on the arena takes the focus from the case list (which Space would open again).
    QComboBox* cases = w.scenarioPanel()->caseBox();
    cases->setFocus();
    QTRY_VERIFY(cases->hasFocus());
    QTest::mouseClick(w.robotView()->arena(), Qt::LeftButton, Qt::NoModifier, w.robotView()->arena()->rect().center());
    QTRY_VERIFY(w.robotView()->arena()->hasFocus());
    QTest::keyClick(w.robotView()->arena(), Qt::Key_Space);
    QVERIFY(w.robotView()->isPlaying());
    QTest::keyClick(w.robotView()->arena(), Qt::Key_Space);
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

  /// Peaks in the scores table: the time series CSV's maxima of |v|, |ω| and the wheel |τ|.
  void thePeaksInTheScoresTableAreTheTimeSeriesMaxima() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QTemporaryDir dir;
    const QString path = dir.filePath("run.csv");
    QVERIFY(w.exportTimeSeries(path));
    std::ifstream in(path.toStdString());
    const testing::CsvPeaks peaks = testing::peaksOfTimeSeriesCsv(in);
    QCOMPARE(QString::fromStdString(peaks.header).section(',', 10, 11), QString("v,omega"));
    const double v = peaks.v, omega = peaks.omega, tau = peaks.tau;
    const QTableWidget* scores = w.gainsPanel()->scores();
    QCOMPARE(scores->item(GainsPanel::kPeakV, GainsPanel::kThisRun)->text(), QString::number(v, 'g', 4));
    QCOMPARE(scores->item(GainsPanel::kPeakOmega, GainsPanel::kThisRun)->text(), QString::number(omega, 'g', 4));
    QCOMPARE(scores->item(GainsPanel::kPeakTau, GainsPanel::kThisRun)->text(), QString::number(tau, 'g', 4));
    QCOMPARE(w.currentResult()->summary.metrics.peak_v, v);
    QCOMPARE(scores->verticalHeaderItem(GainsPanel::kPeakV)->text(), QString("peak |v|"));
  }

  /// Baseline as a comparison: Δ % per score against the pinned run, coloured by which is lower.
  void aPinnedBaselineShowsTheChangeOfEveryScoreInPercent() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    const QTableWidget* scores = w.gainsPanel()->scores();
    QVERIFY(scores->isColumnHidden(GainsPanel::kBaseline) && scores->isColumnHidden(GainsPanel::kDelta));
    QVERIFY(scores->isColumnHidden(GainsPanel::kP95));  // no population
    w.pinBaseline();
    const CaseRunPtr base = w.currentResult();
    QVERIFY(!scores->isColumnHidden(GainsPanel::kBaseline) && !scores->isColumnHidden(GainsPanel::kDelta));
    QCOMPARE(scores->item(GainsPanel::kMseX, GainsPanel::kDelta)->text(), QString("0.0 %"));
    w.gainsPanel()->spinBox(kK1)->setValue(0.6);
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.6);
    const TrackingMetrics& now = w.currentResult()->summary.metrics;
    const TrackingMetrics& was = base->summary.metrics;
    const auto expected = [](double a, double b) {
      const double change = 100.0 * (a - b) / std::abs(b);
      return QString(change > 0 ? "+" : "−") + QString::number(std::abs(change), 'f', std::abs(change) >= 99.95 ? 0 : 1) + " %";
    };
    const std::pair<int, double TrackingMetrics::*> rows[] = {{GainsPanel::kMseX, &TrackingMetrics::mse_x},
                                                             {GainsPanel::kMseTheta, &TrackingMetrics::mse_theta},
                                                             {GainsPanel::kItae, &TrackingMetrics::itae},
                                                             {GainsPanel::kPeakV, &TrackingMetrics::peak_v}};
    for (const auto& [row, field] : rows) {
      const QTableWidgetItem* cell = scores->item(row, GainsPanel::kDelta);
      QCOMPARE(cell->text(), expected(now.*field, was.*field));
      const bool lower = now.*field < was.*field;
      QVERIFY2(lower ? cell->foreground().color().green() > cell->foreground().color().red()
                     : cell->foreground().color().red() > cell->foreground().color().green(),
               qPrintable(cell->text()));
    }
    QVERIFY(now.mse_x < was.mse_x && now.itae > was.itae);  // k1 = 0.6 on circle-1: a green cell and a red one
    w.unpinBaseline();
    QVERIFY(scores->isColumnHidden(GainsPanel::kDelta));
  }

  /// The effort weight is offered in the tuning dock and reaches the run.
  void theTuningDockOffersTheEffortWeight() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    PsoPanel* pso = w.psoPanel();
    QCOMPARE(pso->request().tuning.effort_weight, 0.0);
    pso->effortWeightBox()->setValue(500);
    QCOMPARE(pso->request().tuning.effort_weight, 500.0);
    pso->particlesBox()->setValue(8);
    pso->iterationsBox()->setValue(3);
    QVERIFY(w.startPso());
    QVERIFY(!pso->effortWeightBox()->isEnabled());  // not changed under a running tuning
    QTRY_VERIFY_WITH_TIMEOUT(w.tuningRecord() != nullptr, 20000);
    QCOMPARE(w.tuningRecord()->request.tuning.effort_weight, 500.0);
    QTRY_VERIFY(pso->effortWeightBox()->isEnabled());
    // A request's exact weight is kept until the box is edited.
    TuningRequest r = pso->request();
    r.tuning.effort_weight = 123.45678;
    pso->setRequest(r);
    QCOMPARE(pso->request().tuning.effort_weight, 123.45678);
  }

  /// Item 4: a pinned baseline adds one legend entry per plot, which hides and shows every ghost.
  void aPinnedBaselineHasOneLegendEntryThatHidesItsGhostCurves() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    // The legend's entries: the plot's items that have one, each with its label widget.
    const auto entries = [](FigureWidget* f) {
      std::vector<std::pair<QString, QwtLegendLabel*>> out;
      auto* legend = qobject_cast<QwtLegend*>(f->plot()->legend());
      for (QwtPlotItem* item : f->plot()->itemList())
        if (item->testItemAttribute(QwtPlotItem::Legend))
          out.emplace_back(item->title().text(), qobject_cast<QwtLegendLabel*>(legend->legendWidget(f->plot()->itemToInfo(item))));
      return out;
    };
    std::vector<std::size_t> entries_before;
    for (FigureWidget* f : w.figures()) entries_before.push_back(entries(f).size());
    w.pinBaseline();
    for (std::size_t i = 0; i < w.figures().size(); ++i) {
      FigureWidget* f = w.figures()[i];
      QCOMPARE(entries(f).size(), entries_before[i] + 1);
      QwtLegendLabel* entry = nullptr;
      for (const auto& [title, label] : entries(f)) {
        QVERIFY2(!title.endsWith("(baseline)"), qPrintable(title));
        if (title == "baseline (faded)") entry = label;
      }
      QVERIFY(entry != nullptr);
      std::size_t ghosts = 0;
      for (QwtPlotCurve* c : testing::curvesOf(f)) ghosts += c->title().text().endsWith("(baseline)") && c->isVisible();
      QVERIFY(ghosts >= 1);
      QTest::mouseClick(entry, Qt::LeftButton);
      for (QwtPlotCurve* c : testing::curvesOf(f))
        QVERIFY2(c->isVisible() != c->title().text().endsWith("(baseline)"), qPrintable(c->title().text()));
      for (const auto& [title, label] : entries(f))
        if (title == "baseline (faded)") QTest::mouseClick(label, Qt::LeftButton);
      for (QwtPlotCurve* c : testing::curvesOf(f)) QVERIFY(c->isVisible());
    }
    // v and v_c are told apart in the legend: same hue, another shade, dashed.
    const auto curves = testing::curvesOf(w.figures()[3]);
    const auto named = [&](const QString& t) {
      for (QwtPlotCurve* c : curves)
        if (c->title().text() == t) return c;
      return static_cast<QwtPlotCurve*>(nullptr);
    };
    QVERIFY(named("v") && named("v_c (commanded)"));
    QVERIFY(named("v")->pen().color() != named("v_c (commanded)")->pen().color());
    QCOMPARE(named("v_c (commanded)")->pen().style(), Qt::DashLine);
    QVERIFY(named("v_c (commanded)")->legendIconSize().width() >= 16);
  }

  /// Undo and redo (Edit menu, Ctrl+Z / Ctrl+Shift+Z): the exact gains and settings come back.
  void undoAndRedoRestoreTheExactGainsAndSettings() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    const Scenario start = w.currentResult()->scenario;
    QUndoStack* stack = w.caseDocument().undoStack();
    QCOMPARE(stack->count(), 0);
    QVERIFY(!w.undo());

    // 1. a typed gain; 2. a slider drag (many steps, one entry); 3. a tuned set, exact to the bit;
    // 4. a setting of the scenario.
    w.gainsPanel()->spinBox(kK1)->setValue(0.6);
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.6);
    QSlider* k2 = w.gainsPanel()->slider(kK2);
    for (int step = 1; step <= 20; ++step) k2->setValue(k2->value() + 5);
    QTRY_VERIFY(w.currentResult()->scenario.gains.k2 == w.gainsPanel()->params().gains.k2);
    const Gains after_drag = w.gainsPanel()->params().gains;
    QCOMPARE(stack->count(), 2);
    QCOMPARE(stack->text(0), QString("k1 0.3 → 0.6"));
    QVERIFY2(stack->text(1).startsWith("k2 5 → "), qPrintable(stack->text(1)));
    PsoPanel* pso = w.psoPanel();
    pso->particlesBox()->setValue(8);
    pso->iterationsBox()->setValue(3);
    QVERIFY(w.startPso());
    QTRY_VERIFY_WITH_TIMEOUT(w.tuningRecord() != nullptr, 20000);
    w.applyBest();
    const Gains tuned = w.tuningRecord()->best.gains;
    QVERIFY(w.gainsPanel()->params().gains == tuned);
    QVERIFY2(stack->text(2).startsWith("Apply best gains: "), qPrintable(stack->text(2)));
    w.scenarioPanel()->massBox()->setValue(0.7);
    QTRY_COMPARE(w.currentResult()->scenario.robot.mass_kg, 0.7);
    QCOMPARE(stack->text(3), QString("robot.mass_kg 0.65 → 0.7"));

    // Back to the start, one step at a time, through the keys with a gain box focused.
    w.activateWindow();
    QDoubleSpinBox* box = w.gainsPanel()->spinBox(kK1);
    box->setFocus();
    QTRY_VERIFY(box->hasFocus());
    QTest::keyClick(box, Qt::Key_Z, Qt::ControlModifier);
    QTRY_COMPARE(w.currentResult()->scenario.robot.mass_kg, start.robot.mass_kg);
    QCOMPARE(w.scenarioPanel()->massBox()->value(), start.robot.mass_kg);
    QVERIFY(w.gainsPanel()->params().gains == tuned);
    QVERIFY(w.undo());
    QTRY_VERIFY(w.currentResult()->scenario.gains == after_drag);
    QVERIFY(w.gainsPanel()->params().gains == after_drag);
    QVERIFY(w.undo());
    QVERIFY(w.undo());
    QVERIFY(!w.undo());
    QTRY_VERIFY(w.currentResult()->scenario.gains == start.gains);
    QVERIFY(w.gainsPanel()->params().gains == start.gains);
    QCOMPARE(w.gainsPanel()->spinBox(kK1)->value(), 0.3);

    // And forward again: the tuned gains to the last bit, then the mass.
    QVERIFY(w.redo());
    QVERIFY(w.redo());
    QTest::keyClick(box, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_VERIFY(w.currentResult()->scenario.gains == tuned);
    QVERIFY(w.gainsPanel()->params().gains == tuned);
    QVERIFY(w.redo());
    QTRY_COMPARE(w.currentResult()->scenario.robot.mass_kg, 0.7);
    QVERIFY(!w.redo());
    QCOMPARE(stack->count(), 4);  // undoing and redoing recorded nothing new

    // A new edit after an undo drops the redo entries; loading a case starts a new history.
    QVERIFY(w.undo());
    w.gainsPanel()->spinBox(kK1)->setValue(0.45);
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.45);
    QCOMPARE(stack->count(), 4);
    QVERIFY(!stack->canRedo());
    fx_.answer = QMessageBox::Discard;
    QVERIFY(w.loadCase("line-1"));
    QCOMPARE(stack->count(), 0);
    QVERIFY(w.findChild<QUndoView*>("history-view") != nullptr);
  }

  /// The wheel over a scrolling dock scrolls it; a box under the pointer changes only with the focus.
  void theWheelScrollsADockAndChangesOnlyAFocusedBox() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.resize(1366, 728);
    w.findChild<QDockWidget*>("dock-pso")->raise();
    QTest::qWait(50);
    QSpinBox* particles = w.psoPanel()->particlesBox();
    const int before = particles->value();
    QWidget* target = particles;
    QWheelEvent up(QPointF(5, 5), particles->mapToGlobal(QPoint(5, 5)), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                   Qt::NoScrollPhase, false);
    QApplication::sendEvent(target, &up);
    QCOMPARE(particles->value(), before);  // not focused: the wheel went to the dock
    particles->setFocus();
    QTRY_VERIFY(particles->hasFocus());
    QWheelEvent again(QPointF(5, 5), particles->mapToGlobal(QPoint(5, 5)), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(target, &again);
    QCOMPARE(particles->value(), before + 1);
    // A box made later, as another optimiser's options are, is no different.
    w.psoPanel()->optimiserBox()->setCurrentText("cmaes");
    QVERIFY(!w.psoPanel()->optionBoxes().empty());
    QDoubleSpinBox* option = w.psoPanel()->optionBoxes().front();
    const double option_before = option->value();
    QWheelEvent third(QPointF(5, 5), option->mapToGlobal(QPoint(5, 5)), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(option, &third);
    QCOMPARE(option->value(), option_before);
  }

  /// Item 6: the robot view says its grid's step and what its colours are.
  void theRobotViewNamesItsScaleAndColours() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    const ArenaView v = ArenaView::fitting(w.currentResult()->log, 0, 0);
    const double step = gridStep(std::max(v.x_max - v.x_min, v.y_max - v.y_min));
    QCOMPARE(step, 0.5);  // circle-1: about 3 m across
    QVERIFY2(w.robotView()->keyLabel()->text().startsWith("grid 0.5 m (darker: x = 0 and y = 0) · "), qPrintable(w.robotView()->keyLabel()->text()));
    QVERIFY(w.robotView()->keyLabel()->text().contains("orange: the robot"));
  }

  /// Loading another case drops a pinned baseline: it would compare two different cases.
  void loadingAnotherCaseUnpinsTheBaseline() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.pinBaseline();
    QVERIFY(w.baselineResult() != nullptr);
    QVERIFY(w.loadCase("line-2"));
    QVERIFY(w.baselineResult() == nullptr);
    QTRY_COMPARE(QString::fromStdString(w.currentResult()->scenario.name), QString("line-2"));
    QVERIFY(w.gainsPanel()->scores()->isColumnHidden(GainsPanel::kDelta));
    for (FigureWidget* f : w.figures())
      for (QwtPlotCurve* c : testing::curvesOf(f)) QVERIFY(!c->title().text().endsWith("(baseline)"));
  }

  /// Item 6: the file dialogs open in the folder last used, not the start folder.
  void theFileDialogsOpenInTheFolderLastUsed() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QTemporaryDir dir;
    const QString folder = QDir(dir.path()).canonicalPath();
    QVERIFY(QDir(folder) != QDir::current());
    QVERIFY(w.exportTimeSeries(folder + "/run.csv"));
    w.activateWindow();
    QTRY_VERIFY(w.isActiveWindow());
    QString opened_in;
    QCOMPARE(dialogOpenedBy(&w, Qt::Key_R, Qt::ControlModifier, &opened_in), QString("Export the report"));
    QCOMPARE(QDir(opened_in).canonicalPath(), folder);
    w.activateWindow();
    QTRY_VERIFY(w.isActiveWindow());
    opened_in.clear();
    QCOMPARE(dialogOpenedBy(&w, Qt::Key_O, Qt::ControlModifier, &opened_in), QString("Open a scenario or a session"));
    QCOMPARE(QDir(opened_in).canonicalPath(), folder);
  }

  /// Item 3: the window fits a 1366 × 768 laptop with every dock open, and the docks come back to
  /// their widths when it grows again.
  void theWindowFitsALaptopScreenAndItsDocksKeepSensibleWidths() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) d->show();
    const QSize laptop(1366, 768 - 40);  // a taskbar's worth less
    QVERIFY2(w.minimumSizeHint().width() <= laptop.width() && w.minimumSizeHint().height() <= laptop.height(),
             qPrintable(QString("minimum %1 x %2").arg(w.minimumSizeHint().width()).arg(w.minimumSizeHint().height())));
    w.resize(laptop);
    QTRY_COMPARE(w.size(), laptop);
    QTest::qWait(50);
    // Every plot is whole inside the central area, with room for its curves.
    const QRect central = w.centralWidget()->rect();
    for (FigureWidget* f : w.figures()) {
      const QRect r(f->mapTo(w.centralWidget(), QPoint(0, 0)), f->size());
      QVERIFY2(central.contains(r), qPrintable(QString("%1 at %2,%3 %4x%5").arg(f->objectName()).arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height())));
      QVERIFY(f->width() >= 240 && f->height() >= 150);
    }
    // Every dock shows its panel at no less than the panel's minimum, or scrolls it.
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
      if (d->isFloating() || d->visibleRegion().isEmpty()) continue;  // a tab behind another
      QWidget* content = d->widget();
      if (auto* scroll = qobject_cast<QScrollArea*>(content)) {
        // Up and down only: never narrower than the panel.
        QVERIFY2(scroll->widget()->width() >= scroll->widget()->minimumSizeHint().width(), qPrintable(d->objectName()));
        continue;
      }
      QVERIFY2(content->width() >= content->minimumSizeHint().width() && content->height() >= content->minimumSizeHint().height(),
               qPrintable(d->objectName()));
    }
    const int narrow_gains = w.findChild<QDockWidget*>("dock-gains")->width();
    w.resize(1920, 1080);
    QTRY_COMPARE(w.size(), QSize(1920, 1080));
    QTest::qWait(50);
    QDockWidget* gains = w.findChild<QDockWidget*>("dock-gains");
    QVERIFY2(gains->width() >= std::max(narrow_gains, 300), qPrintable(QString::number(gains->width())));
    QVERIFY(w.findChild<QDockWidget*>("dock-robot")->width() >= 380);
  }

  /// All six cases at once: the table equals six headless runs of the gains on the sliders, and
  /// follows them live while its dock is shown.
  void theSixCaseTableEqualsSixHeadlessRunsAndFollowsTheGains() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    CasesPanel* cases = w.casesPanel();
    QVERIFY(!w.runs().casesActive());  // a tab behind the robot view
    w.gainsPanel()->spinBox(kK1)->setValue(0.45);
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.45);
    QCOMPARE(cases->rowsShown(), 0u);  // hidden: nothing simulated
    w.findChild<QDockWidget*>("dock-cases")->show();
    w.findChild<QDockWidget*>("dock-cases")->raise();
    QTRY_VERIFY_WITH_TIMEOUT(w.runs().casesActive() && cases->rowsShown() >= 6, 20000);
    const auto check = [&](double k1) {
      QTRY_VERIFY_WITH_TIMEOUT(std::all_of(cases->results().begin(), cases->results().end(),
                                           [&](const CaseRunPtr& r) { return r && r->scenario.gains.k1 == k1; }),
                               20000);
      for (std::size_t i = 0; i < testing::kPaperCaseNames.size(); ++i) {
        // What `wmr-tuner --headless --scenario CASE --gains …` runs: the case file with these gains.
        Scenario s = testing::loadPaperCase(testing::kPaperCaseNames[i]);
        s.gains = w.currentResult()->scenario.gains;
        const CaseRun headless = runCase(s);
        const RunSummary& shown = cases->results()[i]->summary;
        QCOMPARE(shown.status, headless.summary.status);
        QCOMPARE(shown.metrics.mse_x, headless.summary.metrics.mse_x);
        QCOMPARE(shown.metrics.itae, headless.summary.metrics.itae);
        QCOMPARE(shown.metrics.peak_v, headless.summary.metrics.peak_v);
        const int row = static_cast<int>(i);
        QCOMPARE(cases->table()->verticalHeaderItem(row)->text(), QString::fromStdString(testing::kPaperCaseNames[i]));
        if (headless.summary.status == RunStatus::Ok) {
          QCOMPARE(cases->table()->item(row, CasesPanel::kMseX)->text(), CasesPanel::cellText(headless.summary.metrics.mse_x));
          QCOMPARE(cases->table()->item(row, CasesPanel::kItae)->text(), CasesPanel::cellText(headless.summary.metrics.itae));
          QVERIFY(cases->table()->item(row, CasesPanel::kMseY)->text().size() <= 7);
          QCOMPARE(cases->table()->item(row, CasesPanel::kItae)->toolTip(), QString::number(headless.summary.metrics.itae, 'g', 17));
          QCOMPARE(cases->table()->item(row, CasesPanel::kStatus)->text(), QString("ok"));
        } else {
          QVERIFY(cases->table()->item(row, CasesPanel::kStatus)->text().startsWith("div. "));
        }
        QVERIFY(!testing::curvesOf(cases->trajectories()[i]).empty());
      }
    };
    QCOMPARE(CasesPanel::cellText(0.000310563), QString("3.11e-4"));
    QCOMPARE(CasesPanel::cellText(0.000190312), QString("1.90e-4"));  // not "0.00019" beside "3.11e-4"
    QCOMPARE(CasesPanel::cellText(0.00402345), QString("0.00402"));
    QCOMPARE(CasesPanel::cellText(28.563), QString("28.6"));
    QCOMPARE(CasesPanel::cellText(0.0573214), QString("0.0573"));
    QCOMPARE(CasesPanel::cellText(8.09999998e-06), QString("8.10e-6"));
    check(0.45);
    w.gainsPanel()->spinBox(kK1)->setValue(0.5);  // line-2 diverges at k1 = 0.5 (docs/reading-the-paper.md)
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.5);
    check(0.5);
  }

  /// Item 4: before any run, the convergence plot shows plain axes, not an empty log range of
  /// 1e-100 … 1; the cloud shows the two parameters' search box.
  void theIdleTuningPlotsShowSensibleAxes() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QwtPlot* convergence = w.psoPanel()->convergence()->plot();
    convergence->replot();
    const QwtInterval y = convergence->axisInterval(QwtPlot::yLeft), x = convergence->axisInterval(QwtPlot::xBottom);
    QVERIFY2(y.minValue() >= 1e-3 && y.maxValue() <= 1e3, qPrintable(QString("%1 … %2").arg(y.minValue()).arg(y.maxValue())));
    QCOMPARE(x.minValue(), 0.0);
    QVERIFY(x.maxValue() <= 100.0);
    const QwtInterval k2 = w.psoPanel()->cloudPlot()->axisInterval(QwtPlot::yLeft);
    const TuningRequest r = w.psoPanel()->request();
    QCOMPARE(k2.maxValue(), r.tuning.bounds.upper[kK2]);
    // And with a run, they follow it.
    w.psoPanel()->particlesBox()->setValue(8);
    w.psoPanel()->iterationsBox()->setValue(30);
    QVERIFY(w.startPso());
    QTRY_VERIFY_WITH_TIMEOUT(w.tuningRecord() != nullptr, 20000);
    convergence->replot();
    QVERIFY(convergence->axisInterval(QwtPlot::xBottom).maxValue() >= 29.0);
  }

  /// Named gain sets: a set stored, saved with the session, reloaded and applied gives the exact
  /// gains and the run; a library exported and imported in another window holds the same sets.
  void aGainSetIsStoredSavedReloadedAndAppliedExactly() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    GainSetsPanel* sets = w.gainSetsPanel();
    QVERIFY(sets->isVisible());
    // A tuned set (exact values no box shows), stored under a name typed in the panel.
    w.psoPanel()->particlesBox()->setValue(8);
    w.psoPanel()->iterationsBox()->setValue(3);
    QVERIFY(w.startPso());
    QTRY_VERIFY_WITH_TIMEOUT(w.tuningRecord() != nullptr, 20000);
    w.applyBest();
    const Gains tuned = w.tuningRecord()->best.gains;
    QTest::keyClicks(sets->nameBox(), "quick tune");
    QTest::mouseClick(sets->storeButton(), Qt::LeftButton);
    QCOMPARE(sets->sets().size(), 1u);
    QCOMPARE(QString::fromStdString(sets->sets()[0].name), QString("quick tune"));
    QVERIFY(sets->sets()[0].params.gains == tuned);
    QCOMPARE(sets->list()->item(0)->text(), QString("quick tune"));
    // The same name again is refused with a message; an empty name gets one.
    QTest::keyClicks(sets->nameBox(), "quick tune");
    QTest::mouseClick(sets->storeButton(), Qt::LeftButton);
    QCOMPARE(sets->sets().size(), 1u);
    QVERIFY(sets->messageLabel()->text().contains("exists already"));
    sets->nameBox()->clear();
    w.resetGains();
    QTRY_VERIFY(w.currentResult()->scenario.gains == testing::loadPaperCase("circle-1").gains);
    QTest::mouseClick(sets->storeButton(), Qt::LeftButton);
    QCOMPARE(QString::fromStdString(sets->sets()[1].name), QString("set 2"));

    // Saved with the session, reloaded in another window, applied.
    QTemporaryDir dir;
    const QString path = dir.filePath("with-sets.json");
    QVERIFY(w.saveSessionFile(path));
    QCOMPARE(loadSessionFile(path.toStdString()).gain_sets.size(), 2u);
    fx_.close();
    MainWindow& again = fx_.open();
    QTRY_VERIFY(again.currentResult() != nullptr);
    QVERIFY(again.openFile(path));
    GainSetsPanel* reloaded = again.gainSetsPanel();
    QCOMPARE(reloaded->sets().size(), 2u);
    reloaded->list()->setCurrentRow(0);
    QTest::mouseClick(reloaded->applyButton(), Qt::LeftButton);
    QTRY_VERIFY(again.currentResult()->scenario.gains == tuned);
    QVERIFY(again.gainsPanel()->params().gains == tuned);
    QVERIFY(again.caseDocument().undoStack()->text(again.caseDocument().undoStack()->count() - 1).startsWith("Apply gain set 'quick tune'"));

    // Exported, then imported into a window with none: the same sets; importing twice adds nothing.
    const QString library = dir.filePath("library.json");
    QVERIFY(again.exportGainSets(library));
    QCOMPARE(loadGainLibraryFile(library.toStdString()), reloaded->sets());
    fx_.close();
    MainWindow& third = fx_.open();
    QTRY_VERIFY(third.currentResult() != nullptr);
    QVERIFY(third.importGainSets(library));
    QVERIFY(third.importGainSets(library));
    QCOMPARE(third.gainSetsPanel()->sets(), loadGainLibraryFile(library.toStdString()));
    // The shipped library of docs/tuning.md's tuned sets imports too, and a bad file is one message.
    QVERIFY(third.importGainSets(QString(WMR_SOURCE_SCENARIO_DIR) + "/../gain-sets/paper-itae-seed1.json"));
    QCOMPARE(third.gainSetsPanel()->sets().size(), 2u + 6u);
    QFile bad(dir.filePath("bad.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write(R"({"format": "wmr-tuner gain sets", "version": 1, "sets": [{"name": "x", "controller": "paper-pid"}]})");
    bad.close();
    fx_.errors.clear();
    QVERIFY(!third.importGainSets(bad.fileName()));
    QCOMPARE(fx_.errors.size(), 1);
    QVERIFY2(fx_.errors[0].contains("sets[0].gains"), qPrintable(fx_.errors[0]));
    QCOMPARE(third.gainSetsPanel()->sets().size(), 8u);
  }
};

WMR_GUI_TEST_MAIN(WorkbenchTest)
#include "workbench_test.moc"
