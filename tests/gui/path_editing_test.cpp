// A user's path drawn on the trajectory plot (issue 16): add, drag and delete waypoints with the
// mouse, each edit a new run and an undo step; the reference that asks more of the drive than it
// can give is flagged.

#include <QFile>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTextStream>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <qwt_plot.h>
#include <qwt_scale_map.h>

#include "document/edit_history.hpp"
#include "gui_test_main.hpp"
#include "io/scenario_io.hpp"
#include "panels/gains_panel.hpp"
#include "panels/scenario_panel.hpp"
#include <QLabel>
#include <QTableWidget>
#include "plots/path_editor.hpp"
#include "window_fixture.hpp"

using namespace wmr;
using namespace wmr::ui;

namespace {

Scenario corridor() { return loadScenarioFile(std::string(WMR_SOURCE_SCENARIO_DIR) + "/corridor.json"); }

const FigureWidget* trajectoryOf(const MainWindow& w) {
  for (const FigureWidget* f : w.figures())
    if (f->spec().trajectory) return f;
  return nullptr;
}

QPoint pixelOf(const QwtPlot* plot, double x, double y) {
  return QPointF(plot->canvasMap(QwtPlot::xBottom).transform(x), plot->canvasMap(QwtPlot::yLeft).transform(y)).toPoint();
}

QPointF dataOf(const QwtPlot* plot, const QPoint& p) {
  return {plot->canvasMap(QwtPlot::xBottom).invTransform(p.x()), plot->canvasMap(QwtPlot::yLeft).invTransform(p.y())};
}

/// A mouse move with the left button held (QTest::mouseMove moves the cursor only).
void dragTo(QWidget* canvas, const QPoint& p) {
  QMouseEvent move(QEvent::MouseMove, p, canvas->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(canvas, &move);
}

/// Until the trajectory plot shows the corridor (0 … 3 m along x): its maps are the new run's.
bool showsCorridor(const QwtPlot* plot) {
  return plot->canvasMap(QwtPlot::xBottom).s2() >= 3.0 && plot->canvasMap(QwtPlot::yLeft).s2() >= 1.5;
}

/// The closest the run's reference comes to p [m].
double referenceDistance(const RunLog& log, const QPointF& p) {
  double best = 1e9;
  for (const Sample& s : log.samples) best = std::min(best, std::hypot(s.x_r - p.x(), s.y_r - p.y()));
  return best;
}

}  // namespace

class PathEditingTest : public QObject {
  Q_OBJECT

 private:
  testing::WindowFixture fx_;

 private Q_SLOTS:
  void cleanup() { fx_.close(); }

  void addDragAndDeleteWaypointsWithTheMouseAndTheRunFollows() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    const Scenario loaded = corridor();
    QVERIFY(w.openScenario(loaded, "corridor.json"));
    QTRY_VERIFY(w.currentResult()->scenario.name == "corridor");
    PathEditor* editor = w.pathEditor();
    QCOMPARE(editor->points().size(), 16u);
    // The dock sums the path up: its length and time from rest to rest.
    const QLabel* summary = w.scenarioPanel()->findChild<QLabel*>("reference-path-summary");
    QVERIFY(summary != nullptr);
    QVERIFY2(summary->text().contains(" m, ") && summary->text().endsWith(" s from rest to rest"), qPrintable(summary->text()));
    // No paper MSE for a user's path: its column is not shown (circle-1's was).
    QVERIFY(w.gainsPanel()->scores()->isColumnHidden(GainsPanel::kPaper));
    QwtPlot* plot = trajectoryOf(w)->plot();
    QWidget* canvas = plot->canvas();
    QTRY_VERIFY(showsCorridor(plot));

    // Drag waypoint 9 (1.5, 0.9) 12 pixels to the right: the run's reference goes through it.
    std::size_t shown = w.runsShown();
    QCOMPARE(editor->points()[8].y, 0.9);
    const QPoint from = pixelOf(plot, 1.5, 0.9), to = from + QPoint(12, 0);
    QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, from);
    for (int dx = 3; dx <= 12; dx += 3) dragTo(canvas, from + QPoint(dx, 0));
    // While the mouse holds the waypoint, each run of the drag is drawn (the axes stay): what the
    // canvas shows is what a replot draws, not the run before the drag.
    QTRY_VERIFY(w.currentResult()->scenario.trajectory.points == editor->points());
    QCoreApplication::processEvents();
    const QImage during = canvas->grab().toImage();
    plot->replot();
    QCoreApplication::processEvents();
    QVERIFY2(canvas->grab().toImage() == during, "the trajectory plot shows the dragged path's run");
    QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, to);
    const QPointF moved = dataOf(plot, to);
    QVERIFY(std::abs(editor->points()[8].x - moved.x()) < 1e-9);
    QVERIFY(moved.x() > 1.52);
    QTRY_VERIFY(w.runsShown() > shown && w.currentResult()->scenario.trajectory.points == editor->points());
    QVERIFY2(referenceDistance(w.currentResult()->log, moved) < 0.005, "the reference passes the moved waypoint");
    QUndoStack* stack = w.caseDocument().undoStack();
    QCOMPARE(stack->text(stack->index() - 1), QString("move waypoint 9"));

    // A click on the canvas away from the handles adds a waypoint where it lengthens the path
    // least: between (0.5, 0) and (0.75, 0).
    shown = w.runsShown();
    QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, pixelOf(plot, 0.6, 0.3));
    QCOMPARE(editor->points().size(), 17u);
    QVERIFY(std::abs(editor->points()[3].x - 0.6) < 0.02 && std::abs(editor->points()[3].y - 0.3) < 0.02);
    QTRY_VERIFY(w.runsShown() > shown && w.currentResult()->scenario.trajectory.points.size() == 17u);
    QVERIFY(referenceDistance(w.currentResult()->log, {editor->points()[3].x, editor->points()[3].y}) < 0.005);
    QCOMPARE(stack->text(stack->index() - 1), QString("add waypoint 4"));

    // A right click on a handle removes it; so does Delete on the one last pressed.
    shown = w.runsShown();
    QTest::mouseClick(canvas, Qt::RightButton, Qt::NoModifier, pixelOf(plot, editor->points()[3].x, editor->points()[3].y));
    QCOMPARE(editor->points().size(), 16u);
    QTRY_VERIFY(w.runsShown() > shown && w.currentResult()->scenario.trajectory.points.size() == 16u);
    QCOMPARE(stack->text(stack->index() - 1), QString("remove waypoint 4"));
    QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, pixelOf(plot, 3.0, 1.5));  // press and release: selects
    QCOMPARE(editor->selected().value_or(99), 15u);
    QCOMPARE(editor->points().size(), 16u);  // a press without a move changes nothing
    canvas->setFocus();
    QTest::keyClick(canvas, Qt::Key_Delete);
    QCOMPARE(editor->points().size(), 15u);
    QTRY_VERIFY(w.currentResult()->scenario.trajectory.points.size() == 15u);

    // Undo goes back through every edit to the file's points, exactly; redo forward again.
    for (int k = 0; k < 4; ++k) QVERIFY(w.undo());
    QTRY_VERIFY(w.currentResult()->scenario.trajectory.points == loaded.trajectory.points);
    QVERIFY(editor->points() == loaded.trajectory.points);
    QVERIFY(w.redo());
    QTRY_VERIFY(w.currentResult()->scenario.trajectory.points[8].x == moved.x());
    QVERIFY(editor->points()[8].x == moved.x());

    // An edit that leaves a path no spline can follow (here a waypoint on its neighbour, which a
    // drag with the mouse can hardly make exactly) is not kept: the path goes back to where it
    // was before the edit, the message says why (no dialog), the history has no entry and the
    // last run stays on screen.
    const int index_before = stack->index();
    const std::vector<PathPoint> good = editor->points();
    QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, pixelOf(plot, good[2].x, good[2].y));  // an edit begins
    std::vector<PathPoint> reversal = good;
    reversal[2] = reversal[1];
    editor->setPath(reversal, false, 6);
    Q_EMIT editor->changed("move waypoint 3", true);
    QVERIFY2(w.statusBar()->currentMessage().startsWith("not changed: trajectory.points[2]: expected a point apart from points[1]"),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(fx_.errors.isEmpty());
    QVERIFY(editor->points() == good);
    QCOMPARE(stack->index(), index_before);
    QTRY_VERIFY(w.currentResult()->scenario.trajectory.points == good);

    // At its fewest waypoints a path keeps them, and says why.
    while (editor->points().size() > 6) {
      const PathPoint p = editor->points().back();
      QTest::mouseClick(canvas, Qt::RightButton, Qt::NoModifier, pixelOf(plot, p.x, p.y));
    }
    const PathPoint last = editor->points().back();
    QTest::mouseClick(canvas, Qt::RightButton, Qt::NoModifier, pixelOf(plot, last.x, last.y));
    QCOMPARE(editor->points().size(), 6u);
    QCOMPARE(w.statusBar()->currentMessage(), QString("not removed: this path needs at least 6 waypoints"));

    // Shift+click and Ctrl+drag stay the plot's own: no waypoint is added.
    QTest::mouseClick(canvas, Qt::LeftButton, Qt::ShiftModifier, pixelOf(plot, 0.6, 0.6));
    QCOMPARE(editor->points().size(), 6u);
  }

  void aPapersShapeHasNoHandlesAndADemandBeyondTheDriveIsFlagged() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QVERIFY(!w.pathEditor()->active());  // circle-1
    QVERIFY(!w.gainsPanel()->scores()->isColumnHidden(GainsPanel::kPaper));
    QVERIFY(w.pathEditor()->flagged().empty());
    // The corridor on a drive whose wheels turn at most 2 rad/s: cruising at 0.1 m/s needs
    // 0.1 / 0.033 = 3.0 rad/s.
    Scenario s = corridor();
    s.plant.actuator = ActuatorLimits{1.0, 2.0};
    QVERIFY(w.openScenario(s, "corridor.json"));
    QTRY_VERIFY(w.currentResult()->scenario.name == "corridor" && !w.pathEditor()->flagged().empty());
    const std::size_t flagged = w.pathEditor()->flagged().size();
    // All the way but the ramps, over the whole duration (this run diverges at once: the drive
    // cannot keep up).
    QVERIFY(flagged > s.simulation.sampleCount() / 2);
    QVERIFY(flagged <= s.simulation.sampleCount());
    QVERIFY2(w.statusBar()->currentMessage().contains(QString("the reference asks more than the drive's wheel speed at %1 samples").arg(flagged)),
             qPrintable(w.statusBar()->currentMessage()));
    // At 3.5 rad/s only the turns ask too much (the outer wheel runs faster there).
    s.plant.actuator = ActuatorLimits{1.0, 3.1};
    QVERIFY(w.openScenario(s, "corridor.json"));
    QTRY_VERIFY(w.pathEditor()->flagged().size() < flagged && !w.pathEditor()->flagged().empty());
  }

  void aRecordedRunsCsvBecomesTheReference() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // A logged run with a header, Unix times and a column the reader skips: an arc of 30 s.
    const QString csv = dir.filePath("run.csv");
    {
      QFile f(csv);
      QVERIFY(f.open(QIODevice::WriteOnly));
      QTextStream out(&f);
      out << "t,battery,x,y\n";
      for (int k = 0; k <= 60; ++k) {
        const double t = 0.5 * k, phase = 0.1 * t / 1.5;
        out << QString::number(1.7e9 + t, 'f', 3) << ",12.1," << QString::number(2 + 1.5 * std::sin(phase), 'g', 17) << ","
            << QString::number(1.5 * (1 - std::cos(phase)), 'g', 17) << "\n";
      }
    }
    const Gains before = w.currentResult()->scenario.gains;
    QVERIFY(w.openRecordedPath(csv));
    QTRY_VERIFY(w.currentResult()->scenario.trajectory.typeName() == "recorded");
    const Scenario& s = w.currentResult()->scenario;
    QCOMPARE(s.trajectory.points.size(), 61u);
    QCOMPARE(s.simulation.duration_s, 30.0);
    // The robot starts at rest on the reference's start, facing along it; the gains stay.
    QCOMPARE(s.initial.x_m, 2.0);
    QCOMPARE(s.initial.y_m, 0.0);
    QVERIFY(std::abs(s.initial.theta_rad) < 1e-6);
    QVERIFY(s.gains == before);
    // Named after its file; the paper's circle-1 MSE is not its own.
    QCOMPARE(QString::fromStdString(s.name), QString("run"));
    QVERIFY(!s.paper_mse && !s.target_mse);
    QTRY_VERIFY(w.gainsPanel()->scores()->isColumnHidden(GainsPanel::kPaper));
    QCOMPARE(w.currentResult()->summary.status, RunStatus::Ok);
    QVERIFY(fx_.errors.isEmpty());
    // It follows the recording: the reference at the run's end is the last sample.
    const Sample& last = w.currentResult()->log.samples.back();
    QVERIFY(std::hypot(last.x_r - (2 + 1.5 * std::sin(2.0)), last.y_r - 1.5 * (1 - std::cos(2.0))) < 1e-9);
    // A file that is no recording: one message naming the file and the row; the case stays.
    const QString bad = dir.filePath("bad.csv");
    {
      QFile f(bad);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("t,x,y\n0,0,0\n1,0.1,0\n1,0.2,0\n");
    }
    QVERIFY(!w.openRecordedPath(bad));
    QCOMPARE(fx_.errors.size(), 1);
    QVERIFY2(fx_.errors.front().startsWith("bad.csv"), qPrintable(fx_.errors.front()));
    QCOMPARE(w.currentResult()->scenario.trajectory.points.size(), 61u);
    QVERIFY(!w.openRecordedPath(dir.filePath("missing.csv")));
    QCOMPARE(fx_.errors.size(), 2);
  }
};

WMR_GUI_TEST_MAIN(PathEditingTest)
#include "path_editing_test.moc"
