// What a new user hit in the window (issue 27), each reproduced first: every test here failed on
// the main of b6cbc58 (the commit that adds each says how).

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QSignalSpy>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QWheelEvent>
#include <QtTest>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_map.h>
#include <QtTest/qtestspontaneevent.h>

#include <fstream>
#include <numbers>

#include "gui_test_main.hpp"
#include "window_fixture.hpp"
#include "io/scenario_io.hpp"
#include "io/session_io.hpp"
#include "dialogs/export_dialog.hpp"
#include "panels/gains_panel.hpp"
#include "plots/figure_widget.hpp"
#include "panels/number_box.hpp"
#include "panels/pso_panel.hpp"
#include "panels/robot_view.hpp"
#include "panels/scenario_panel.hpp"
#include "panels/uncertainty_panel.hpp"

using namespace wmr;
using namespace wmr::ui;

namespace {
constexpr std::size_t kK1 = 3;

QAction* actionNamed(MainWindow& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}

/// Triggers an action and returns the title of the modal dialog it opened (closed at once), or
/// nothing.
QString dialogOpenedBy(QAction* action) {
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
  action->trigger();
  QTest::qWait(50);
  return title;
}

std::string scenarioNameIn(const QString& session_file) {
  return loadSessionFile(session_file.toStdString()).scenario.name;
}

/// Types text into a box as a user does: select all, the keys, Enter.
void typeInto(QAbstractSpinBox* box, const QString& text) {
  box->setFocus();
  box->selectAll();
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Return);
}

/// A wheel notch over a widget as the window system delivers it: spontaneous, so that Qt gives the
/// focus to a box whose policy takes it by the wheel before the event reaches anyone.
void spontaneousWheel(QWidget* target) {
  const QPoint at = target->rect().center();
  QWheelEvent wheel(QPointF(at), QPointF(target->mapToGlobal(at)), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QSpontaneKeyEvent::setSpontaneous(&wheel);
  QApplication::instance()->notify(target, &wheel);
}
}  // namespace

class NewUserTest : public QObject {
  Q_OBJECT

 private:
  testing::WindowFixture fx_;

 private Q_SLOTS:
  void cleanup() { fx_.close(); }

  /// Item 1: Ctrl+S after opening a scenario file wrote it over the session saved before (on
  /// b6cbc58 s1.json held oval-lap afterwards, without a question).
  void saveNeverReplacesASessionOfAnotherCaseWithoutAsking() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QTemporaryDir dir;
    const QString s1 = dir.path() + "/s1.json";
    QVERIFY(w.saveSessionFile(s1));
    QVERIFY2(w.windowTitle().contains("s1.json"), qPrintable(w.windowTitle()));
    QVERIFY(w.openFile(QString(WMR_SOURCE_SCENARIO_DIR) + "/oval-lap.json"));
    // The title says Ctrl+S writes nowhere yet.
    QVERIFY2(w.windowTitle().contains("unsaved"), qPrintable(w.windowTitle()));
    QVERIFY2(!w.windowTitle().contains("s1.json"), qPrintable(w.windowTitle()));
    w.gainsPanel()->spinBox(kK1)->setValue(0.45);
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.45);
    // Ctrl+S asks where (a save dialog), and the circle-1 session is as it was.
    QCOMPARE(dialogOpenedBy(actionNamed(w, "&Save session")), QString("Save the session"));
    QCOMPARE(scenarioNameIn(s1), std::string("circle-1"));
    // A recorded CSV and a built-in case drop the link too.
    QVERIFY(w.openSessionFile(s1));
    QVERIFY(w.windowTitle().contains("s1.json"));
    QVERIFY(w.loadCase("line-2"));
    QVERIFY2(w.windowTitle().contains("unsaved"), qPrintable(w.windowTitle()));
    QVERIFY(w.openSessionFile(s1));
    QVERIFY(w.openRecordedPath(QString(WMR_SOURCE_SCENARIO_DIR) + "/recorded-infinity.csv"));
    QVERIFY2(w.windowTitle().contains("unsaved"), qPrintable(w.windowTitle()));
    QCOMPARE(dialogOpenedBy(actionNamed(w, "&Save session")), QString("Save the session"));
    QCOMPARE(scenarioNameIn(s1), std::string("circle-1"));
    // The file changed under the window to hold another case: Ctrl+S asks first, and a "no" keeps it.
    QVERIFY(w.openSessionFile(s1));
    {
      Session other = loadSessionFile(s1.toStdString());
      other.scenario = testing::loadPaperCase("line-2");
      std::ofstream(s1.toStdString()) << sessionToJson(other).dump(2);
    }
    fx_.questions.clear();
    fx_.answer = QMessageBox::Cancel;
    actionNamed(w, "&Save session")->trigger();
    QCOMPARE(fx_.questions.size(), 1);
    QVERIFY2(fx_.questions.front().contains("line-2"), qPrintable(fx_.questions.front()));
    QCOMPARE(scenarioNameIn(s1), std::string("line-2"));
    fx_.answer = QMessageBox::Save;
    actionNamed(w, "&Save session")->trigger();
    QCOMPARE(scenarioNameIn(s1), std::string("circle-1"));
  }

  /// Item 2: on b6cbc58 "5e-5" in I_c gave 55 kg·m², "4e-1" in k1 gave 41, "1e308" in the mass
  /// gave 1308 kg, each simulated at once.
  void numberBoxesTakeScientificNotationOrRefuseTheTextVisibly() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QDoubleSpinBox* inertia = nullptr;
    for (QDoubleSpinBox* b : w.scenarioPanel()->findChildren<QDoubleSpinBox*>())
      if (b->suffix() == " kg·m²") inertia = b;
    QVERIFY(inertia != nullptr);
    typeInto(inertia, "5e-5");
    QCOMPARE(inertia->value(), 5e-5);
    QTRY_COMPARE(w.currentResult()->scenario.robot.inertia_c_kgm2, 5e-5);
    typeInto(w.gainsPanel()->spinBox(kK1), "4e-1");
    QCOMPARE(w.gainsPanel()->spinBox(kK1)->value(), 0.4);
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.4);
    // A value that needs it is shown in scientific notation, not as 0.00000.
    typeInto(w.gainsPanel()->spinBox(kK1), "2.5e-5");
    QCOMPARE(w.gainsPanel()->spinBox(kK1)->value(), 2.5e-5);
    QCOMPARE(w.gainsPanel()->spinBox(kK1)->cleanText(), QString("2.5e-05"));
    // Beyond the box's range: refused, marked, told; the value stays and nothing new is run.
    QDoubleSpinBox* mass = w.scenarioPanel()->massBox();
    const double mass_before = mass->value();
    QTRY_VERIFY(w.currentResult()->scenario.gains.k1 == 2.5e-5);
    typeInto(mass, "-1");
    QCOMPARE(mass->value(), mass_before);
    QVERIFY(mass->property("refused").toBool());
    QVERIFY2(mass->toolTip().startsWith("'-1' refused: expected a number > 0 kg"), qPrintable(mass->toolTip()));
    // Its examples of spelling are numbers the box takes (no "-3" for a mass).
    QVERIFY2(mass->toolTip().contains("kg (e.g. 0.5, 20 or 5e-5)"), qPrintable(mass->toolTip()));
    QVERIFY2(w.statusBar()->currentMessage().startsWith("'-1' refused"), qPrintable(w.statusBar()->currentMessage()));
    if (const QByteArray dir = qgetenv("WMR_SCREENSHOT_DIR"); !dir.isEmpty()) {
      w.findChild<QDockWidget*>("dock-scenario")->raise();
      QTest::qWait(100);
      w.grab().save(QString(dir) + "/refused-box.png");
    }
    QTest::qWait(100);
    QCOMPARE(w.currentResult()->scenario.robot.mass_kg, mass_before);
    // A value set from elsewhere (here a scenario file's) clears the mark too.
    {
      nlohmann::json j = scenarioToJson(testing::loadPaperCase("circle-1"));
      j["robot"]["mass_kg"] = 0.8;
      QTemporaryDir dir;
      std::ofstream((dir.path() + "/heavier.json").toStdString()) << j.dump();
      fx_.answer = QMessageBox::Discard;
      QVERIFY(w.openFile(dir.path() + "/heavier.json"));
      QCOMPARE(mass->value(), 0.8);
      w.findChild<QDockWidget*>("dock-scenario")->raise();  // the mark goes when the box is drawn again
      QTRY_VERIFY(!mass->property("refused").toBool());
      QVERIFY2(!mass->toolTip().contains("refused"), qPrintable(mass->toolTip()));
      typeInto(mass, "-1");
      QVERIFY(mass->property("refused").toBool());
    }
    // The next value taken clears the mark.
    typeInto(mass, "0.7");
    QCOMPARE(mass->value(), 0.7);
    QVERIFY(!mass->property("refused").toBool());
    // A count takes 1e2 as 100, and refuses 2.5.
    QSpinBox* particles = w.psoPanel()->particlesBox();
    typeInto(particles, "1e2");
    QCOMPARE(particles->value(), 100);
    typeInto(particles, "2.5");
    QCOMPARE(particles->value(), 100);
    QVERIFY(particles->property("refused").toBool());
    // An optimiser's count, held as a double, takes whole numbers only.
    w.psoPanel()->optimiserBox()->setCurrentText("cmaes");
    NumberBox* members = nullptr;
    for (QDoubleSpinBox* b : w.psoPanel()->optionBoxes())
      if (b->decimals() > 20 && static_cast<NumberBox*>(b)->shownDecimals() == 0) members = static_cast<NumberBox*>(b);
    QVERIFY(members != nullptr);
    const double members_before = members->value();
    typeInto(members, "2.5");
    QCOMPARE(members->value(), members_before);
    QVERIFY2(members->refusal().startsWith("'2.5' refused: expected a whole number"), qPrintable(members->refusal()));
    typeInto(members, "1.2e1");
    QCOMPARE(members->value(), 12.0);
    // A decimal comma is refused visibly, never dropped (that made "0,5" the number 5).
    QDoubleSpinBox* k1 = w.gainsPanel()->spinBox(kK1);
    typeInto(k1, "0.3");
    typeInto(k1, "0,5");
    QCOMPARE(k1->value(), 0.3);
    QVERIFY(k1->property("refused").toBool());
    // Return in a box not edited keeps the value it holds: circle-1's duration is 20π s, shown 62.832.
    QDoubleSpinBox* duration = w.scenarioPanel()->durationBox();
    duration->setFocus();
    QTest::keyClick(duration, Qt::Key_Return);
    QCOMPARE(w.editedScenario().simulation.duration_s, 20.0 * std::numbers::pi);
    QVERIFY(!duration->property("refused").toBool());
    // A box's special text ("all cores") is its value, not a refused text.
    QSpinBox* threads = w.psoPanel()->threadsBox();
    threads->setValue(threads->minimum());
    threads->setFocus();
    QTest::keyClick(threads, Qt::Key_Return);
    QVERIFY2(!threads->property("refused").toBool(), qPrintable(threads->toolTip()));
    QCOMPARE(threads->value(), threads->minimum());
    // A text refused on the way (an arrow key re-read it) is forgotten once typing goes on.
    w.psoPanel()->optimiserBox()->setCurrentText("pso");
    QDoubleSpinBox* c1 = w.psoPanel()->c1Box();
    QVERIFY(c1->isEnabled());
    c1->setFocus();
    c1->selectAll();
    QTest::keyClicks(c1, "20");
    QTest::keyClick(c1, Qt::Key_Up);
    c1->selectAll();
    QTest::keyClicks(c1, "5");
    QTest::keyClick(c1, Qt::Key_Return);
    QCOMPARE(c1->value(), 5.0);
    QVERIFY(!c1->property("refused").toBool());
    // Every number box of the window is one of these.
    for (QAbstractSpinBox* b : w.findChildren<QAbstractSpinBox*>())
      QVERIFY2(qobject_cast<NumberBox*>(b) || qobject_cast<IntegerBox*>(b), qPrintable(b->objectName() + " " + b->toolTip()));
  }

  /// Item 3: a wheel notch over a box that was never clicked changed it (effort W 0 → 100; on
  /// b6cbc58 a spontaneous wheel gave it the focus first, so the guard let it through).
  void theWheelChangesNoBoxThatWasNeverClickedInAnyDock() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QDoubleSpinBox* effort = w.psoPanel()->effortWeightBox();
    w.findChild<QDockWidget*>("dock-pso")->raise();
    QTest::qWait(50);
    const double before = effort->value();
    spontaneousWheel(effort);
    QCOMPARE(effort->value(), before);
    QVERIFY(!effort->hasFocus());
    // Every box, combo and slider of every dock, whether its dock is in front or not.
    int checked = 0;
    for (QDockWidget* dock : w.findChildren<QDockWidget*>()) {
      dock->raise();
      QTest::qWait(20);
      for (QWidget* box : dock->findChildren<QWidget*>()) {
        const bool wheel_box = qobject_cast<QAbstractSpinBox*>(box) || qobject_cast<QComboBox*>(box) || qobject_cast<QSlider*>(box);
        if (!wheel_box || !box->isVisible()) continue;
        bool scrolls = false;  // the robot view's time slider, in no scroll area, keeps its wheel
        for (QWidget* p = box->parentWidget(); p; p = p->parentWidget()) scrolls = scrolls || qobject_cast<QScrollArea*>(p);
        if (qobject_cast<QSlider*>(box) && !scrolls) continue;
        QVERIFY2((box->focusPolicy() & Qt::WheelFocus) != Qt::WheelFocus, qPrintable(dock->objectName() + ": " + box->objectName()));
        const QString text = qobject_cast<QComboBox*>(box) ? qobject_cast<QComboBox*>(box)->currentText()
                             : qobject_cast<QSlider*>(box)  ? QString::number(qobject_cast<QSlider*>(box)->value())
                                                            : qobject_cast<QAbstractSpinBox*>(box)->text();
        spontaneousWheel(box);
        const QString after = qobject_cast<QComboBox*>(box) ? qobject_cast<QComboBox*>(box)->currentText()
                              : qobject_cast<QSlider*>(box)  ? QString::number(qobject_cast<QSlider*>(box)->value())
                                                             : qobject_cast<QAbstractSpinBox*>(box)->text();
        QVERIFY2(after == text, qPrintable(dock->objectName() + ": " + box->objectName() + " " + text + " → " + after));
        ++checked;
      }
    }
    QVERIFY2(checked > 40, qPrintable(QString::number(checked)));
    // A clicked box takes the wheel.
    QTest::mouseClick(effort, Qt::LeftButton);
    QTRY_VERIFY(effort->hasFocus());
    spontaneousWheel(effort);
    QCOMPARE(effort->value(), before + effort->singleStep());
  }

  /// Item 8: on b6cbc58 the status bar said "ok" and nothing else for a run whose drives were
  /// saturated 100 % of the time and whose robot turned at 46 rad/s on a 0.1 rad/s circle.
  void anOkRunThatSaturatesIsNeverShownAsOkAlone() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    // The ideal plant and the paper's gains: the peaks as plain figures beside the "ok".
    QTRY_VERIFY(w.verdictLabel()->text().startsWith("ok · |v| "));
    QVERIFY(!w.verdictLabel()->text().contains("color"));
    nlohmann::json j = scenarioToJson(testing::loadPaperCase("circle-1"));
    j["plant"] = nlohmann::json::parse(realisticPlantJson());
    j["name"] = "stiff";
    j["controller"]["gains"]["Kp"] = 20;
    for (const char* k : {"k2", "k3", "k4"}) j["controller"]["gains"][k] = 50;
    QTemporaryDir dir;
    const QString file = dir.path() + "/stiff.json";
    std::ofstream(file.toStdString()) << j.dump();
    QVERIFY(w.openFile(file));
    QTRY_VERIFY(w.currentResult() && w.currentResult()->scenario.name == "stiff");
    QCOMPARE(w.currentResult()->summary.status, RunStatus::Ok);
    const QString verdict = w.verdictLabel()->text();
    QVERIFY2(verdict.startsWith("ok · <b style=\"color:#c0392b\">saturated 100 %</b>"), qPrintable(verdict));
    QVERIFY2(verdict.contains("<b style=\"color:#c0392b\">|ω| "), qPrintable(verdict));
    QVERIFY2(w.verdictLabel()->toolTip().startsWith("ok · drives saturated 100 % of the time · peak |v| "),
             qPrintable(w.verdictLabel()->toolTip()));
    // The verdict stays in its corner of the status bar while messages come and go.
    w.statusBar()->showMessage("another message");
    QVERIFY(w.verdictLabel()->isVisible());
    QCOMPARE(w.verdictLabel()->text(), verdict);
  }

  /// Item 6: on b6cbc58 99999999 typed into the duration was clamped to 99999 s in silence, and the
  /// run then showed nothing for minutes: no progress, no way to stop but another edit. (The box
  /// now takes any duration the file takes, and the run refuses one of more than 1e7 samples.)
  void aLongRunShowsItsProgressAndStops() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    const CaseRunPtr before = w.currentResult();
    QDoubleSpinBox* duration = w.scenarioPanel()->durationBox();
    // Taken as typed, never clamped, and refused by the run, which says why (at most 1e7 samples).
    typeInto(duration, "99999999");
    QCOMPARE(duration->value(), 99999999.0);
    QVERIFY2(w.scenarioPanel()->errorLabel()->text().contains("simulation.duration_s"),
             qPrintable(w.scenarioPanel()->errorLabel()->text()));
    QTest::qWait(50);
    QCOMPARE(w.currentResult(), before);
    typeInto(duration, "1e5");
    QCOMPARE(duration->value(), 1e5);
    // Past half a second the status bar shows the run's progress and a Stop button.
    QTRY_VERIFY_WITH_TIMEOUT(w.runProgress()->isVisible(), 5000);
    QVERIFY(w.stopRunButton()->isVisible());
    QVERIFY2(w.runProgress()->format().startsWith("simulating: t = "), qPrintable(w.runProgress()->format()));
    QVERIFY2(w.runProgress()->format().endsWith(" of 100000 s"), qPrintable(w.runProgress()->format()));
    const int first = w.runProgress()->value();
    QTRY_VERIFY_WITH_TIMEOUT(w.runProgress()->value() > first, 5000);  // it moves
    // Esc stops it promptly; the plots keep the last run that finished, and the bar goes.
    QTest::keyClick(&w, Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(!w.runProgress()->isVisible(), 2000);
    QVERIFY(!w.stopRunButton()->isVisible());
    QVERIFY2(w.statusBar()->currentMessage().startsWith("run stopped at t = "), qPrintable(w.statusBar()->currentMessage()));
    QTest::qWait(300);
    QCOMPARE(w.currentResult().get(), before.get());
  }

  /// Item 4: on b6cbc58 pinning a baseline on circle-1 wrapped the trajectory's legend onto another
  /// row, and the unit circle was drawn as an ellipse 11 % off, also after Reset zoom.
  void theTrajectoryKeepsEqualScalesWhenItsLegendWraps() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.resize(1366, 768);
    QTest::qWait(200);
    const auto ratio = [&] {
      const QwtPlot* plot = w.figures()[0]->plot();
      const QwtScaleMap x = plot->canvasMap(QwtPlot::xBottom), y = plot->canvasMap(QwtPlot::yLeft);
      const double px_x = std::abs(x.p2() - x.p1()) / std::abs(x.s2() - x.s1());
      const double px_y = std::abs(y.p2() - y.p1()) / std::abs(y.s2() - y.s1());
      return px_x / px_y;
    };
    QVERIFY2(std::abs(ratio() - 1.0) < 0.01, qPrintable(QString::number(ratio())));
    w.pinBaseline();
    QTRY_VERIFY(w.baselineResult() != nullptr);
    QTest::qWait(300);  // the legend's new row is laid out after the run is drawn
    QVERIFY2(std::abs(ratio() - 1.0) < 0.01, qPrintable(QString::number(ratio())));
    // A resize that only changes the legend's rows, and the zoom's reset, keep them equal too.
    w.resize(1200, 768);
    QTest::qWait(300);
    QVERIFY2(std::abs(ratio() - 1.0) < 0.01, qPrintable(QString::number(ratio())));
    w.figures()[0]->resetZoom();
    QTest::qWait(100);
    QVERIFY2(std::abs(ratio() - 1.0) < 0.01, qPrintable(QString::number(ratio())));
  }

  /// Item 5: on b6cbc58 choosing CMA-ES or DE widened the PSO dock's content past the dock: the
  /// share, sigma0, the objective, the progress bar, the status line, the cloud and the best
  /// gains were cut off, with no scrollbar. At 1366×768 and 1920×1080, with every optimiser, each
  /// of the dock's widgets lies inside the width the dock shows (WMR_SCREENSHOT_DIR: the docks'
  /// pictures).
  void everyOptimisersOptionsFitThePsoDock() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QDockWidget* dock = w.findChild<QDockWidget*>("dock-pso");
    auto* area = qobject_cast<QScrollArea*>(dock->widget());
    QVERIFY(area != nullptr);
    const QByteArray shots = qgetenv("WMR_SCREENSHOT_DIR");
    for (const QSize size : {QSize(1366, 768), QSize(1920, 1080)}) {
      w.resize(size);
      dock->raise();
      QComboBox* optimisers = w.psoPanel()->optimiserBox();
      for (int i = 0; i < optimisers->count(); ++i) {
        optimisers->setCurrentIndex(i);
        QTest::qWait(150);
        const QString name = optimisers->itemText(i);
        const int shown = area->viewport()->width();
        QVERIFY2(w.psoPanel()->width() <= shown + 1,
                 qPrintable(QString("%1 at %2: the panel is %3 px wide in a %4 px dock")
                                .arg(name).arg(size.width()).arg(w.psoPanel()->width()).arg(shown)));
        for (QWidget* child : w.psoPanel()->findChildren<QWidget*>()) {
          if (!child->isVisibleTo(w.psoPanel()) || child->width() == 0) continue;
          const int right = child->mapTo(w.psoPanel(), QPoint(child->width(), 0)).x();
          QVERIFY2(right <= shown + 1, qPrintable(QString("%1 at %2: %3 (%4) ends at %5 of %6 px")
                                                      .arg(name).arg(size.width()).arg(child->metaObject()->className(),
                                                                                        child->objectName())
                                                      .arg(right).arg(shown)));
        }
        if (!shots.isEmpty())
          dock->grab().save(QString("%1/pso-dock-%2-%3x%4.png").arg(QString(shots), name).arg(size.width()).arg(size.height()));
      }
    }
  }

  /// Item 7, the Uncertainty panel: on b6cbc58 a key too long for its cell showed its end
  /// (`plant.robot.mass_kg` read as `robot.mass_kg`, another setting), and opening a recorded CSV
  /// emptied the table without a word.
  void theUncertaintyTableShowsKeysFromTheirStartAndKeepsItsRowsThroughACsv() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.resize(1366, 768);
    w.findChild<QDockWidget*>("dock-uncertainty")->raise();
    UncertaintyPanel* u = w.uncertaintyPanel();
    u->group()->setChecked(true);
    u->realisticButton()->click();
    const int rows = u->table()->rowCount();
    QVERIFY(rows >= 4);
    u->setRow(0, "plant.robot.mass_kg", "relative", "0.2");
    QTest::qWait(50);
    auto* key = static_cast<QComboBox*>(u->table()->cellWidget(0, 0));
    QCOMPARE(key->currentText(), QString("plant.robot.mass_kg"));
    QTest::qWait(100);
    QCOMPARE(key->lineEdit()->cursorPosition(), 0);  // scrolled to its start
    // The keys a row may name, in the scenario file's order (scenario/parameter_paths.hpp).
    QCOMPARE(key->itemText(0), QString("robot.mass_kg"));
    // and each whole in the list, however narrow the cell.
    QVERIFY(key->view()->minimumWidth() >= key->view()->sizeHintForColumn(0));
    if (const QByteArray dir = qgetenv("WMR_SCREENSHOT_DIR"); !dir.isEmpty()) {
      key->showPopup();
      QTest::qWait(200);
      key->view()->window()->grab().save(QString(dir) + "/uncertainty-keys.png");
      key->hidePopup();
    }
    u->setRow(rows, "trajectory.radius_m", "relative", "0.1");  // a circle's: a recorded path has none
    QTRY_VERIFY(w.currentResult()->scenario.uncertainty.has_value());
    QTRY_COMPARE(static_cast<int>(w.currentResult()->scenario.uncertainty->parameters.size()), rows + 1);
    // A recorded path: the rows that still name a number of the scenario stay; the one dropped is named.
    QVERIFY(w.openRecordedPath(QString(WMR_SOURCE_SCENARIO_DIR) + "/recorded-infinity.csv"));
    QVERIFY2(w.statusBar()->currentMessage().contains("trajectory.radius_m"), qPrintable(w.statusBar()->currentMessage()));
    QCOMPARE(u->table()->rowCount(), rows);
    QVERIFY(u->group()->isChecked());
    QTRY_VERIFY(w.currentResult()->scenario.name == "recorded-infinity");
    QVERIFY(w.currentResult()->scenario.uncertainty.has_value());
    QCOMPARE(static_cast<int>(w.currentResult()->scenario.uncertainty->parameters.size()), rows);
    // The recorded case is held by no file: opening another asks first (on b6cbc58 it did not).
    fx_.questions.clear();
    fx_.answer = QMessageBox::Cancel;
    QVERIFY(!w.openFile(QString(WMR_SOURCE_SCENARIO_DIR) + "/line-1.json"));
    QCOMPARE(fx_.questions.size(), 1);
    QCOMPARE(w.currentResult()->scenario.name, std::string("recorded-infinity"));
  }

  /// Item 7: on b6cbc58 a restart on a smaller screen restored a 1600 × 1000 window off it, and
  /// each restart moved the window 20 px down.
  void aRestartOpensTheWindowInsideTheScreenWhereItWas() {
    {
      QSettings settings;
      settings.setValue("window/rect", QRect(300, 500, 1600, 1000));
      settings.remove("window/state");
    }
    const auto start = [] {
      auto w = std::make_unique<MainWindow>(testing::builtins(), "test", builtinRegistry());
      w->setDialogHandlers([](const QString&) {}, [](const QString&) { return QMessageBox::Discard; });
      w->show();
      QTest::qWait(50);
      return w;
    };
    auto w = start();
    const QRect free = w->screen()->availableGeometry();
    // Inside the screen (as far as the window's least size allows: the offscreen screen is 800 × 600).
    const QSize least = w->minimumSizeHint();
    QVERIFY2(free.contains(w->geometry().topLeft()) && w->width() <= std::max(free.width(), least.width()) &&
                 w->height() <= std::max(free.height(), least.height()) &&
                 (w->width() > free.width() || w->geometry().right() <= free.right()) &&
                 (w->height() > free.height() || w->geometry().bottom() <= free.bottom()),
             qPrintable(QString("%1,%2 %3×%4 in %5×%6").arg(w->x()).arg(w->y()).arg(w->width()).arg(w->height())
                            .arg(free.width()).arg(free.height())));
    // Moved by the user to a place of its own on the screen.
    const QSize size = w->size();
    w->move(free.left() + std::max(0, std::min(10, free.width() - size.width())),
            free.top() + std::max(0, std::min(20, free.height() - size.height())));
    QTest::qWait(50);
    const QRect placed = w->geometry();
    w->close();
    for (int restart = 0; restart < 3; ++restart) {
      w = start();
      QCOMPARE(w->geometry(), placed);  // where it was left, restart after restart
      w->close();
    }
  }

  /// Item 7: on b6cbc58 the View menu's dock items were the docks' own toggles: on a dock tabbed
  /// behind another they hid it, so no key brought the PSO dock to the front.
  void theKeysBringATabbedDockToTheFront() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QVERIFY(QTest::qWaitForWindowActive(&w) || QGuiApplication::platformName() == "offscreen");
    QDockWidget* pso = w.findChild<QDockWidget*>("dock-pso");
    QDockWidget* robot = w.findChild<QDockWidget*>("dock-robot");
    robot->raise();
    QTest::qWait(50);
    QVERIFY(pso->visibleRegion().isEmpty());  // tabbed behind the robot view
    QTest::keyClick(&w, Qt::Key_6, Qt::ControlModifier);
    QTRY_VERIFY(!pso->visibleRegion().isEmpty());
    QVERIFY(!pso->isHidden());
    QVERIFY(robot->visibleRegion().isEmpty());
    QVERIFY2(pso->isAncestorOf(QApplication::focusWidget()), "the focus is in the dock brought forward");
    // The same key on the dock in front hides it; again, it comes back.
    QTest::keyClick(&w, Qt::Key_6, Qt::ControlModifier);
    QTRY_VERIFY(pso->isHidden());
    QTest::keyClick(&w, Qt::Key_6, Qt::ControlModifier);
    QTRY_VERIFY(!pso->visibleRegion().isEmpty());
    QTest::keyClick(&w, Qt::Key_5, Qt::ControlModifier);
    QTRY_VERIFY(!robot->visibleRegion().isEmpty());
    // F1 tells of waypoint editing, undo and these keys too (on b6cbc58 it said nothing of them).
    QString help;
    QTimer closer;
    closer.setInterval(20);
    QObject::connect(&closer, &QTimer::timeout, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        help = box->text();
        box->close();
      }
    });
    closer.start();
    actionNamed(w, "&Mouse and keys")->trigger();
    QVERIFY(help.contains("a click away from the round handles adds a waypoint"));
    QVERIFY(help.contains("Undo and redo: Ctrl+Z"));
    QVERIFY(help.contains("Ctrl+1 … Ctrl+8"));
  }

  /// Item 7: on b6cbc58 Tab walked into every legend entry of every plot.
  void tabNeverStopsOnALegendEntry() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QApplication::setActiveWindow(&w);
    w.pinBaseline();  // more entries
    QTRY_VERIFY(w.baselineResult() != nullptr);
    // The window's focus chain as Tab walks it (a table keeps Tab for its cells, so the keys
    // themselves would stay there): a widget that takes the focus by Tab, shown and enabled.
    int stops = 0, in_legends = 0;
    QWidget* start = &w;
    QWidget* next = start->nextInFocusChain();
    for (int guard = 0; next != start && guard < 100000; ++guard, next = next->nextInFocusChain()) {
      if (!(next->focusPolicy() & Qt::TabFocus) || !next->isVisible() || !next->isEnabled()) continue;
      ++stops;
      for (QWidget* p = next; p; p = p->parentWidget())
        if (qobject_cast<QwtLegend*>(p)) {
          ++in_legends;
          break;
        }
    }
    QVERIFY(stops > 20);
    QCOMPARE(in_legends, 0);
  }

  /// Item 7, exporting: on b6cbc58 every figure of corridor included a line-2-convergence.* of
  /// the tuning run before corridor was loaded, and the export dialog forgot its ticks (PNG
  /// alone again) after an export that did not happen.
  void exportingFiguresWritesThisCasesOnlyAndTheDialogKeepsItsChoices() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QVERIFY(w.loadCase("line-2"));
    QTRY_VERIFY(w.currentResult()->scenario.name == "line-2");
    w.psoPanel()->particlesBox()->setValue(4);
    w.psoPanel()->iterationsBox()->setValue(2);
    QSignalSpy finished(&w, &MainWindow::psoFinished);
    QVERIFY(w.startPso());
    QVERIFY(finished.wait(30000));
    FigureOptions options;
    options.render.size = QSize(320, 240);
    QTemporaryDir tuned;
    QVERIFY(w.exportFigures(tuned.path(), options));
    QVERIFY(QFile::exists(tuned.path() + "/line-2-convergence.png"));  // its own case's record
    QVERIFY(w.openFile(QString(WMR_SOURCE_SCENARIO_DIR) + "/corridor.json"));
    QTRY_VERIFY(w.currentResult()->scenario.name == "corridor");
    QTemporaryDir dir;
    QVERIFY(w.exportFigures(dir.path(), options));
    const QStringList files = QDir(dir.path()).entryList(QDir::Files);
    QVERIFY(!files.isEmpty());
    for (const QString& f : files) QVERIFY2(f.startsWith("corridor-"), qPrintable(f));
    // The dialog: SVG and PDF ticked, 800 × 600, accepted; the folder dialog cancelled; the next
    // dialog opens with the same choices.
    int opened = 0;
    FigureOptions seen;
    QString seen_figure;
    w.setExportDialogHook([&](ExportFiguresDialog& dialog) -> int {
      if (++opened == 1) {
        FigureOptions choice;
        choice.formats = {ImageFormat::Svg, ImageFormat::Pdf};
        choice.render.size = QSize(800, 600);
        choice.render.dpi = 150;
        dialog.setChoice("trajectory", choice);
        return int(QDialog::Accepted);
      }
      seen = dialog.options();
      seen_figure = dialog.figure();
      return int(QDialog::Rejected);
    });
    QTimer closer;
    closer.setInterval(20);
    QObject::connect(&closer, &QTimer::timeout, [&] {
      if (QWidget* modal = QApplication::activeModalWidget()) modal->close();
    });
    closer.start();
    actionNamed(w, "Export &figures…")->trigger();
    QTest::qWait(50);
    actionNamed(w, "Export &figures…")->trigger();
    QCOMPARE(opened, 2);
    QVERIFY(seen.formats == std::vector<ImageFormat>({ImageFormat::Svg, ImageFormat::Pdf}));
    QCOMPARE(seen.render.size, QSize(800, 600));
    QCOMPARE(seen.render.dpi, 150);
    // Return on a refused width is taken by the box: the dialog is not accepted with the old width.
    {
      ExportFiguresDialog dialog(false, &w);
      dialog.show();
      QTest::qWait(20);
      IntegerBox* width = nullptr;
      for (IntegerBox* b : dialog.findChildren<IntegerBox*>())
        if (b->suffix() == " px" && !width) width = b;
      QVERIFY(width != nullptr);
      const int before = width->value();
      typeInto(width, "20000");
      QCOMPARE(width->value(), before);
      QVERIFY(width->property("refused").toBool());
      QVERIFY(dialog.isVisible());
      QCOMPARE(dialog.result(), int(QDialog::Rejected));
      typeInto(width, "900");  // a good value: Return accepts
      QTRY_VERIFY(!dialog.isVisible());
      QCOMPARE(dialog.result(), int(QDialog::Accepted));
      QCOMPARE(dialog.options().render.size.width(), 900);
    }
    QCOMPARE(seen_figure, QString("trajectory"));
  }

  /// Item 7: the cursor's box of values jumped corners between identical runs (on b6cbc58 it kept
  /// the corner an earlier, other run had put it in). A new run chooses its corner from the run
  /// and the cursor's time alone; while the cursor plays it keeps its corner on a tie.
  void theCursorBoxTakesTheSameCornerForTheSameRun() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.resize(1366, 768);
    QTest::qWait(200);
    const auto rerun = [&](double k1) {
      const CaseRunPtr last = w.currentResult();
      w.gainsPanel()->spinBox(kK1)->setValue(k1);
      QTRY_VERIFY(w.currentResult()->scenario.gains.k1 == k1 && w.currentResult() != last);
      QTest::qWait(100);
    };
    for (const int t : {50, 200, 390}) {
      w.robotView()->timeSlider()->setValue(t);
      QTest::qWait(50);
      rerun(0.35);
      rerun(0.3);
      std::vector<QRectF> first;
      for (const FigureWidget* f : w.figures()) first.push_back(f->cursorBox());
      rerun(0.6);  // another run between: its own corners
      rerun(0.3);
      if (const QByteArray dir = qgetenv("WMR_SCREENSHOT_DIR"); !dir.isEmpty())
        w.grab().save(QString("%1/cursor-box-t%2.png").arg(QString(dir)).arg(t));
      for (std::size_t i = 0; i < w.figures().size(); ++i)
        QVERIFY2(w.figures()[i]->cursorBox() == first[i],
                 qPrintable(QString("t %1, figure %2").arg(t).arg(QString::fromStdString(w.figures()[i]->spec().id))));
    }
  }

  /// Item 7: the cursor's box covered the start of curves. On circle-1 at t = 39 s the top right
  /// corner of V* would cover the cursor's line, so the box went to the top left, over V*'s start
  /// (0.33 m² falling): it now may sit beside the cursor's line too, where it hides least.
  void theCursorBoxLeavesTheStartOfTheCurvesInSight() {
    MainWindow& w = fx_.open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.resize(1366, 768);
    QTest::qWait(200);
    w.robotView()->timeSlider()->setValue(390);
    QTest::qWait(200);
    for (const FigureWidget* f : w.figures()) {
      if (f->spec().trajectory) continue;
      const QwtPlot* plot = f->plot();
      const QRectF box = f->cursorBox();
      QVERIFY(!box.isNull());
      // The first second of every curve is in sight.
      for (const QwtPlotCurve* curve : testing::curvesOf(f)) {
        if (!curve->isVisible() || curve->dataSize() < 12) continue;
        const QwtScaleMap cx = plot->canvasMap(curve->xAxis()), cy = plot->canvasMap(curve->yAxis());
        for (int i = 0; i <= 10; ++i) {
          const QPointF p = curve->sample(i);
          const QPointF px(cx.transform(p.x()), cy.transform(p.y()));
          QVERIFY2(!box.contains(px), qPrintable(QString("%1: %2 at t = %3").arg(QString::fromStdString(f->spec().id),
                                                                                  curve->title().text()).arg(p.x())));
        }
      }
    }
  }
};

WMR_GUI_TEST_MAIN(NewUserTest)
#include "new_user_test.moc"
