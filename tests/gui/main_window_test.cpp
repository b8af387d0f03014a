// The window on the offscreen platform, driven as a user would: sliders, buttons, legend
// clicks and the file actions (called directly, without their file dialogs).

#include <signal.h>

#include <filesystem>

#include <QComboBox>
#include <QProcess>
#include <QSettings>
#include <QDockWidget>
#include <QOpenGLWidget>
#include <QScrollArea>
#include <QSet>
#include <QDir>
#include <QElapsedTimer>
#include <QStatusBar>
#include <QWheelEvent>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QSvgRenderer>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <nlohmann/json.hpp>
#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>

#include <fstream>
#include <sstream>

#include "gui_test_main.hpp"
#include "window_fixture.hpp"
#include "main_window.hpp"
#include "io/session_io.hpp"
#include "panels/gains_panel.hpp"
#include "document/case_document.hpp"
#include "panels/plant_panel.hpp"
#include "plots/study_plots.hpp"
#include "panels/uncertainty_panel.hpp"
#include "panels/pso_panel.hpp"
#include "panels/robot_view.hpp"
#include "panels/scenario_panel.hpp"
#include "arena/arena_scene.hpp"
#include "plots/figure_widget.hpp"
#include "support/paper_cases.hpp"

using namespace wmr;
using namespace wmr::ui;
using wmr::testing::curvesOf;

namespace {

std::string slurp(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

constexpr std::size_t kK1 = 3;

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private:
  testing::WindowFixture fx_;
  MainWindow& open() { return fx_.open(); }

 private Q_SLOTS:
  void cleanup() { fx_.close(); }

  /// The process the kill test kills (runs only with WMR_RECOVERY_CHILD set): edits, pins a
  /// baseline, lets the recovery file be written, says so in a marker file, and waits to be killed.
  void recoveryChild() {
    if (qEnvironmentVariableIsEmpty("WMR_RECOVERY_CHILD")) QSKIP("the kill test's child process");
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QVERIFY(w.loadCase("line-1"));
    w.gainsPanel()->spinBox(3)->setValue(0.777);  // k1
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.777);
    w.pinBaseline();
    w.gainsPanel()->spinBox(0)->setValue(2.5);  // Kp
    QTRY_COMPARE(w.currentResult()->scenario.gains.Kp, 2.5);
    w.psoPanel()->seedBox()->setValue(42);
    w.saveRecoveryNow();
    QVERIFY(w.recoveryFile().exists());
    QFile marker(qEnvironmentVariable("WMR_RECOVERY_CHILD"));
    QVERIFY(marker.open(QIODevice::WriteOnly));
    marker.close();
    testing::waitFor([] { return false; }, 60000);  // killed long before this ends
  }

  void anUnsavedSessionSurvivesAKillAndIsRestored() {
    QTemporaryDir dir;
    const QString data = dir.path() + "/data", ready = dir.path() + "/ready";
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("WMR_TEST_DATA_HOME", data);
    env.insert("WMR_RECOVERY_CHILD", ready);
    child.setProcessEnvironment(env);
    // The child's diagnostics (ThreadSanitizer's reports in a TSan build) reach the test's output.
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QCoreApplication::applicationFilePath(), {"recoveryChild"});
    QVERIFY(child.waitForStarted());
    QVERIFY(testing::waitFor([&] { return QFile::exists(ready); }, 60000));
    ::kill(static_cast<pid_t>(child.processId()), SIGKILL);  // no chance to clean up
    QVERIFY(child.waitForFinished(10000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);

    const QByteArray data_home = qgetenv("XDG_DATA_HOME");
    qputenv("XDG_DATA_HOME", data.toLocal8Bit());
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QVERIFY(w.recoveryFile().exists());
    fx_.answer = QMessageBox::Yes;  // Restore
    QVERIFY(w.offerRecovery());
    QVERIFY(fx_.questions.last().contains("did not close properly"));
    // The state that was on screen when the process was killed.
    QTRY_COMPARE(w.currentResult()->scenario.gains.Kp, 2.5);
    QCOMPARE(QString::fromStdString(w.currentResult()->scenario.name), QString("line-1"));
    QCOMPARE(w.currentResult()->scenario.gains.k1, 0.777);
    QTRY_VERIFY(w.baselineResult() != nullptr);
    QCOMPARE(w.baselineResult()->scenario.gains.k1, 0.777);
    QCOMPARE(w.baselineResult()->scenario.gains.Kp, 1.0);
    QCOMPARE(w.psoPanel()->request().seed, std::uint64_t{42});
    QVERIFY(w.isModified());  // restored work is still unsaved
    // A clean exit removes the recovery file; Discard drops it without restoring.
    const std::filesystem::path file = w.recoveryFile().path();
    QVERIFY(file.string().rfind(data.toStdString(), 0) == 0);  // under the XDG data folder
    fx_.answer = QMessageBox::Discard;
    QVERIFY(w.close());
    QVERIFY(!std::filesystem::exists(file));
    qputenv("XDG_DATA_HOME", data_home);
  }

  void opensWithCircleOneSimulatedWithTheDefaultGains() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    const CaseResult& r = *w.currentResult();
    QCOMPARE(QString::fromStdString(r.scenario.name), QString("circle-1"));
    QCOMPARE(r.scenario.gains.k1, testing::loadPaperCase("circle-1").gains.k1);
    QVERIFY(r.summary.status == RunStatus::Ok);
    // The particle cloud starts on k1 × k2 (kParameters 3 and 4), and the reference form holds the
    // circle type's four fields.
    QVERIFY((w.psoPanel()->cloudAxes() == std::array<std::size_t, 2>{3, 4}));
    QCOMPARE(w.scenarioPanel()->referenceCount(), std::size_t{4});
    // The window's run is the headless run, bit for bit: the panels hand on the scenario's exact
    // values (20π s stays 20π s although the box shows 62.832).
    const RunSummary headless = testing::simulate(testing::loadPaperCase("circle-1"));
    QVERIFY(r.summary.metrics.mse_x == headless.metrics.mse_x);
    QVERIFY(r.summary.metrics.mse_theta == headless.metrics.mse_theta);
    QVERIFY(w.editedScenario().simulation.duration_s == testing::loadPaperCase("circle-1").simulation.duration_s);
    // Every plot shows the run: its curves hold all the samples.
    for (const FigureWidget* f : w.figures()) {
      const auto curves = curvesOf(f);
      QVERIFY(!curves.empty());
      for (const QwtPlotCurve* c : curves) QCOMPARE(c->dataSize(), r.log.samples.size());
    }
    // The readout shows our MSE beside the paper's.
    const QTableWidget* scores = w.gainsPanel()->scores();
    QCOMPARE(scores->item(0, 0)->text(), QString::number(r.summary.metrics.mse_x, 'e', 3));
    QCOMPARE(scores->item(0, 1)->text(), QString::number(r.scenario.paper_mse->x, 'e', 3));
    // Untuned circle-1 is above the paper's MSE x: marked red, not green.
    QVERIFY(r.summary.metrics.mse_x > r.scenario.paper_mse->x);
    QVERIFY(scores->item(0, 0)->foreground().color().red() > scores->item(0, 0)->foreground().color().green());
    QVERIFY(!w.isModified());
  }

  void movingAGainSliderChangesTheGainsAndShowsANewRun() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    const CaseRunPtr before = w.currentResult();
    const std::size_t shown = w.runsShown();
    QSlider* slider = w.gainsPanel()->slider(kK1);
    const int target = slider->value() + 150;
    slider->setValue(target);
    const double k1 = w.gainsPanel()->scale(kK1).valueAt(target);
    QCOMPARE(w.gainsPanel()->params().gains.k1, k1);
    // The box holds the gain exactly (issue 27: a box is never another number) and shows it to 5 decimals.
    QCOMPARE(w.gainsPanel()->spinBox(kK1)->value(), k1);
    QCOMPARE(w.gainsPanel()->spinBox(kK1)->cleanText(), QString::number(k1, 'f', 5));
    QTRY_VERIFY(w.runsShown() > shown);
    const CaseResult& after = *w.currentResult();
    QCOMPARE(after.scenario.gains.k1, k1);
    QVERIFY(after.summary.metrics.mse_x != before->summary.metrics.mse_x);
    // The trajectory plot draws the new run: its last point is the new run's last sample.
    const QwtPlotCurve* robot = curvesOf(w.figures()[0])[1];
    QCOMPARE(robot->sample(static_cast<int>(robot->dataSize()) - 1).x(), after.log.samples.back().x);
    QVERIFY(w.isModified());
  }

  void aBurstOfSliderMovesShowsOnlyTheLastValue() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QTRY_VERIFY(!w.simulationWorker()->busy());
    const std::size_t shown = w.runsShown();
    QSlider* slider = w.gainsPanel()->slider(kK1);
    for (int i = 1; i <= 60; ++i) slider->setValue(slider->value() + (i % 2 ? 7 : -3));
    const double last = w.gainsPanel()->params().gains.k1;
    QTRY_VERIFY(!w.simulationWorker()->busy());
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, last);
    QTest::qWait(50);
    // Latest wins: one run reaches the screen, the outdated ones are dropped.
    QCOMPARE(w.runsShown(), shown + 1);
    QVERIFY(w.simulationWorker()->resultsDropped() > 0);
    QVERIFY(w.simulationWorker()->runsStarted() < 60);
  }

  void pinningTheBaselineAddsGhostCurvesToEveryPlot() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    std::vector<std::size_t> counts;
    for (const FigureWidget* f : w.figures()) counts.push_back(curvesOf(f).size());
    w.gainsPanel()->pinButton()->click();
    QVERIFY(w.baselineResult() == w.currentResult());
    for (std::size_t i = 0; i < w.figures().size(); ++i) {
      const auto curves = curvesOf(w.figures()[i]);
      QCOMPARE(curves.size(), 2 * counts[i]);
      QVERIFY(curves.front()->title().text().endsWith("(baseline)"));
      QVERIFY(curves.front()->pen().color().alpha() < 255);
    }
    // A new run keeps the ghost; the baseline column holds the pinned scores.
    const CaseRunPtr pinned = w.currentResult();
    const std::size_t shown = w.runsShown();
    w.gainsPanel()->slider(kK1)->setValue(w.gainsPanel()->slider(kK1)->value() + 100);
    QTRY_VERIFY(w.runsShown() > shown);
    QCOMPARE(curvesOf(w.figures()[1]).size(), 2 * counts[1]);
    QCOMPARE(w.gainsPanel()->scores()->item(GainsPanel::kMseX, GainsPanel::kBaseline)->text(), QString::number(pinned->summary.metrics.mse_x, 'e', 3));
    w.unpinBaseline();
    QCOMPARE(curvesOf(w.figures()[1]).size(), counts[1]);
  }

  void legendClickHidesACurveAndTheTimeSliderMovesEveryCursor() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    FigureWidget* errors = w.figures()[1];
    auto* legend = qobject_cast<QwtLegend*>(errors->plot()->legend());
    QVERIFY(legend != nullptr);
    QwtPlotCurve* ex = curvesOf(errors)[0];
    auto* label = qobject_cast<QwtLegendLabel*>(legend->legendWidget(errors->plot()->itemToInfo(ex)));
    QVERIFY(label != nullptr);
    QTest::mouseClick(label, Qt::LeftButton);
    QVERIFY(errors->hiddenCurves().count("x_r − x") == 1);
    QVERIFY(!curvesOf(errors)[0]->isVisible());
    QTest::mouseClick(qobject_cast<QwtLegendLabel*>(legend->legendWidget(errors->plot()->itemToInfo(curvesOf(errors)[0]))),
                      Qt::LeftButton);
    QVERIFY(curvesOf(errors)[0]->isVisible());

    w.robotView()->timeSlider()->setValue(100);  // t = 100 T0 = 10 s
    const Sample& s = w.currentResult()->log.samples[100];
    for (const FigureWidget* f : w.figures()) QVERIFY2(f->cursorText().startsWith("t = 10.00 s"), qPrintable(f->cursorText()));
    QVERIFY(errors->cursorText().contains("x_r − x = " + QString::number(s.x_r - s.x, 'g', 4)));
  }

  void wheelZoomIsKeptAcrossRunsUntilReset() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    FigureWidget* f = w.figures()[2];
    const double width = f->plot()->axisInterval(QwtPlot::xBottom).width();
    QWidget* canvas = f->plot()->canvas();
    QWheelEvent wheel(QPointF(canvas->width() / 2.0, canvas->height() / 2.0), canvas->mapToGlobal(canvas->rect().center()),
                      QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(canvas, &wheel);
    QVERIFY(f->isZoomed());
    const double zoomed = f->plot()->axisInterval(QwtPlot::xBottom).width();
    QVERIFY(zoomed < 0.99 * width);
    const std::size_t shown = w.runsShown();
    w.gainsPanel()->slider(kK1)->setValue(w.gainsPanel()->slider(kK1)->value() + 50);
    QTRY_VERIFY(w.runsShown() > shown);
    QCOMPARE(f->plot()->axisInterval(QwtPlot::xBottom).width(), zoomed);
    w.resetZoom();
    QVERIFY(!f->isZoomed());
    QCOMPARE(f->plot()->axisInterval(QwtPlot::xBottom).width(), width);

    // A rubber band on the velocity plot zooms both its y axes.
    FigureWidget* velocity = w.figures()[3];
    QWidget* vcanvas = velocity->plot()->canvas();
    const double left = velocity->plot()->axisInterval(QwtPlot::yLeft).width();
    const double right = velocity->plot()->axisInterval(QwtPlot::yRight).width();
    const QPoint a(vcanvas->width() / 4, vcanvas->height() / 4), b(3 * vcanvas->width() / 4, 3 * vcanvas->height() / 4);
    // Mouse events as a drag delivers them (QTest::mouseMove carries no pressed button).
    const auto send = [vcanvas](QEvent::Type type, const QPoint& p, Qt::MouseButtons buttons) {
      QMouseEvent e(type, p, vcanvas->mapToGlobal(p), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons,
                    Qt::NoModifier);
      QApplication::sendEvent(vcanvas, &e);
    };
    send(QEvent::MouseButtonPress, a, Qt::LeftButton);
    send(QEvent::MouseMove, (a + b) / 2, Qt::LeftButton);
    send(QEvent::MouseMove, b, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, b, Qt::NoButton);
    QVERIFY(velocity->isZoomed());
    QVERIFY(velocity->plot()->axisInterval(QwtPlot::yLeft).width() < 0.8 * left);
    QVERIFY(velocity->plot()->axisInterval(QwtPlot::yRight).width() < 0.8 * right);
    // A right click goes back to the whole run, on both axes.
    QTest::mouseClick(vcanvas, Qt::RightButton, Qt::NoModifier, a);
    QVERIFY(!velocity->isZoomed());
    QCOMPARE(velocity->plot()->axisInterval(QwtPlot::yRight).width(), right);
  }

  void anotherOptimiserWithAPolishTunesInTheWindowAndIsSeenGenerationByGeneration() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    PsoPanel* pso = w.psoPanel();
    pso->optimiserBox()->setCurrentText("cmaes");
    QCOMPARE(pso->startButton()->text(), QString("Start cmaes"));
    QVERIFY(!pso->particlesBox()->isEnabled());  // the swarm's boxes are pso's
    QCOMPARE(pso->optionBoxes().size(), std::size_t{3});  // members, evaluations, sigma0
    pso->optionBoxes()[1]->setValue(200);  // evaluations
    pso->polishBox()->setCurrentText("neldermead");
    pso->polishShareBox()->setValue(0.25);
    QSignalSpy finished(&w, &MainWindow::psoFinished);
    pso->startButton()->click();
    QVERIFY(finished.wait(20000));
    const TuningRecordPtr record = w.tuningRecord();
    QVERIFY(record != nullptr);
    QCOMPARE(record->request.optimiser, std::string("cmaes"));
    QCOMPARE(record->request.polish.method, std::string("neldermead"));
    // 150 simulations of CMA-ES (15 generations of 10), then 50 of the polish in chunks of 10.
    QCOMPARE(record->result.evaluations, std::size_t{200});
    QCOMPARE(record->result.history.size(), std::size_t{15 + 5});
    QCOMPARE(pso->progressBar()->value(), 20);
    QCOMPARE(pso->cloudPoints(), std::size_t{10});
    QVERIFY(pso->statusText().contains("200 evaluations"));
    QCOMPARE(pso->convergence()->plot()->title().text(), QString("cmaes convergence"));
    QVERIFY(static_cast<QwtPlotCurve*>(pso->convergence()->plot()->itemList(QwtPlotItem::Rtti_PlotCurve).front())->dataSize() > 0);
    // Back to pso: its boxes again, and the request is the paper's optimiser without options.
    pso->optimiserBox()->setCurrentText("pso");
    QVERIFY(pso->particlesBox()->isEnabled());
    QVERIFY(pso->optionBoxes().empty());
    QVERIFY(pso->request().optimiser_options.empty());
  }

  void startAndStopThePsoUpdateTheProgressAndTheBestGains() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    PsoPanel* pso = w.psoPanel();
    pso->particlesBox()->setValue(8);
    pso->iterationsBox()->setValue(6);
    QSignalSpy finished(&w, &MainWindow::psoFinished);
    pso->startButton()->click();
    QVERIFY(w.tuningWorker()->isRunning());
    QVERIFY(!pso->startButton()->isEnabled());
    QVERIFY(finished.wait(20000));
    const TuningRecordPtr record = w.tuningRecord();
    QVERIFY(record != nullptr);
    QCOMPARE(record->result.history.size(), std::size_t{6});
    QCOMPARE(pso->progressBar()->value(), 6);
    QCOMPARE(pso->progressBar()->maximum(), 6);
    QVERIFY(w.tuningDraws() >= 1);
    QVERIFY2(pso->bestLabel()->toolTip().contains(QString::fromStdString(gainsText(record->best.gains))),
             qPrintable(pso->bestLabel()->toolTip()));
    QVERIFY(pso->bestLabel()->text().contains("k1 = " + QString::number(record->best.gains.k1, 'g', 5)));
    QCOMPARE(pso->cloudPoints(), std::size_t{8});
    QVERIFY(!pso->convergence()->plot()->itemList(QwtPlotItem::Rtti_PlotCurve).empty());
    QVERIFY(static_cast<QwtPlotCurve*>(pso->convergence()->plot()->itemList(QwtPlotItem::Rtti_PlotCurve).front())->dataSize() > 0);
    // Apply puts the best gains on the sliders, and the run on screen uses them.
    QVERIFY(pso->applyButton()->isEnabled());
    const std::size_t shown = w.runsShown();
    pso->applyButton()->click();
    QCOMPARE(w.gainsPanel()->params().gains, record->best.gains);
    QTRY_VERIFY(w.runsShown() > shown);
    QCOMPARE(w.currentResult()->scenario.gains, record->best.gains);

    // Stop: a long run ends promptly with its best so far, status cancelled.
    pso->iterationsBox()->setValue(5000);
    pso->startButton()->click();
    QTRY_VERIFY(pso->progressBar()->value() >= 1);
    pso->stopButton()->click();
    QVERIFY(finished.wait(10000));  // a guard against a hang, not a timing (the benchmark times it)
    QVERIFY(w.tuningRecord()->result.status == OptimiserStatus::Cancelled);
    QVERIFY(w.tuningRecord()->result.history.size() < 5000);
    QVERIFY(pso->startButton()->isEnabled());
    QVERIFY(pso->statusLabel()->text().contains("cancelled"));
  }

  void exportActionsWriteValidFiles() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.pinBaseline();
    QTemporaryDir dir;
    FigureOptions options;
    options.formats = {ImageFormat::Png, ImageFormat::Svg, ImageFormat::Pdf};
    options.render.size = QSize(640, 480);
    options.render.dpi = 96;
    QVERIFY(w.exportFigures(dir.path(), options));
    for (const FigureSpec& spec : runFigures()) {
      const QString base = dir.path() + "/circle-1-" + QString::fromStdString(spec.id);
      const QImage png(base + ".png");
      QCOMPARE(png.size(), QSize(640, 480));
      QVERIFY(QSvgRenderer(base + ".svg").isValid());
      QVERIFY(slurp(base + ".pdf").rfind("%PDF", 0) == 0);
    }
    QVERIFY(!QImage(dir.path() + "/circle-1-robot.png").isNull());
    // One figure only.
    QTemporaryDir one;
    options.formats = {ImageFormat::Png};
    QVERIFY(w.exportFigures(one.path(), options, "torque"));
    QCOMPARE(QDir(one.path()).entryList(QDir::Files), QStringList{"circle-1-torque.png"});

    const CaseResult& r = *w.currentResult();
    QVERIFY(w.exportReport(dir.path() + "/report.json"));
    const nlohmann::json report = nlohmann::json::parse(slurp(dir.path() + "/report.json"));
    QCOMPARE(QString::fromStdString(report["cases"][0]["name"].get<std::string>()), QString("circle-1"));
    QCOMPARE(report["cases"][0]["mse"]["x"].get<double>(), r.summary.metrics.mse_x);
    QVERIFY(w.exportReport(dir.path() + "/report.md"));
    QVERIFY(slurp(dir.path() + "/report.md").find("circle-1") != std::string::npos);
    QVERIFY(w.exportReport(dir.path() + "/report.csv"));
    const std::string report_csv = slurp(dir.path() + "/report.csv");
    QCOMPARE(std::count(report_csv.begin(), report_csv.end(), '\n'), 2L);  // header + the case
    QVERIFY(w.exportTimeSeries(dir.path() + "/run.csv"));
    const std::string csv = slurp(dir.path() + "/run.csv");
    QCOMPARE(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), r.log.samples.size() + 1);
    QVERIFY(fx_.errors.isEmpty());

    // No PSO yet: no history, one clear message.
    QVERIFY(!w.exportPsoHistory(dir.path() + "/pso.csv"));
    QCOMPARE(fx_.errors.size(), 1);
    QVERIFY(fx_.errors.back().contains("PSO"));
    QVERIFY(!QFile::exists(dir.path() + "/pso.csv"));
    // An unknown report type and an unwritable target: a message each, no file, the window works.
    QVERIFY(!w.exportReport(dir.path() + "/report.txt"));
    QVERIFY(fx_.errors.back().contains(".txt"));
    QVERIFY(!w.exportTimeSeries("/proc/wmr-tuner-cannot-write/run.csv"));
    QVERIFY(fx_.errors.back().contains("/proc/wmr-tuner-cannot-write"));
    QVERIFY(!w.exportFigures("/proc/wmr-tuner-cannot-write", options));
    QCOMPARE(fx_.errors.size(), 4);
    QVERIFY(w.currentResult() != nullptr);
  }

  void aBadScenarioOrSessionFileShowsAnErrorAndKeepsTheState() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    const CaseRunPtr before = w.currentResult();
    QTemporaryDir dir;
    const QString bad = dir.path() + "/bad.json";
    nlohmann::json json = nlohmann::json::parse(slurp(QString(WMR_SOURCE_SCENARIO_DIR) + "/line-1.json"));
    json["robot"]["mass_kg"] = -2.0;
    std::ofstream(bad.toStdString()) << json.dump();
    QVERIFY(!w.openScenarioFile(bad));
    QCOMPARE(fx_.errors.size(), 1);
    QVERIFY2(fx_.errors.back().contains("robot.mass_kg") && fx_.errors.back().contains("-2"), qPrintable(fx_.errors.back()));
    QVERIFY(!w.openFile(dir.path() + "/missing.json"));
    std::ofstream((dir.path() + "/session.json").toStdString()) << R"({"format": "wmr-tuner-session", "version": 1,)";
    QVERIFY(!w.openSessionFile(dir.path() + "/session.json"));
    QVERIFY(fx_.errors.back().contains("not valid JSON"));
    QCOMPARE(fx_.errors.size(), 3);
    QTest::qWait(50);
    QCOMPARE(QString::fromStdString(w.editedScenario().name), QString("circle-1"));
    QVERIFY(w.currentResult() == before);

    // A good scenario file opens and runs.
    json["robot"]["mass_kg"] = 0.65;
    json["name"] = "my-line";
    std::ofstream((dir.path() + "/good.json").toStdString()) << json.dump();
    QVERIFY(w.openFile(dir.path() + "/good.json"));
    QTRY_COMPARE(QString::fromStdString(w.currentResult()->scenario.name), QString("my-line"));
    QVERIFY(w.recentFiles().contains(QFileInfo(dir.path() + "/good.json").absoluteFilePath()));
  }

  void invalidInputInThePanelsIsShownInlineAndNotSimulated() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    const CaseRunPtr before = w.currentResult();
    w.scenarioPanel()->massBox()->setValue(0.0);
    QVERIFY2(w.scenarioPanel()->errorLabel()->text().contains("robot.mass_kg"),
             qPrintable(w.scenarioPanel()->errorLabel()->text()));
    QTest::qWait(50);
    QVERIFY(w.currentResult() == before);
    QVERIFY(fx_.errors.isEmpty());  // inline, not a dialog
    w.scenarioPanel()->massBox()->setValue(0.65);
    QTRY_VERIFY(w.currentResult() != before);
    QVERIFY(w.scenarioPanel()->errorLabel()->text().isEmpty());
  }

  void theReferenceAndTheStartCanBeEdited() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    // circle-1: centre (1, 0), radius 1. A radius of 1.5 moves the reference out to x = 2.5.
    w.scenarioPanel()->referenceBox(2)->setValue(1.5);
    QTRY_COMPARE(w.currentResult()->scenario.trajectory.get("radius_m"), 1.5);
    double max_xr = -1e9;
    for (const Sample& s : w.currentResult()->log.samples) max_xr = std::max(max_xr, s.x_r);
    QVERIFY(std::abs(max_xr - 2.5) < 1e-3);
    w.scenarioPanel()->initialThetaBox()->setValue(1.0);
    QTRY_COMPARE(w.currentResult()->log.samples.front().theta, 1.0);
    // The period stays exactly 20π s although its box shows 62.8319.
    QVERIFY(w.currentResult()->scenario.trajectory.get("period_s") ==
            testing::loadPaperCase("circle-1").trajectory.get("period_s"));
    // A line case shows the line's numbers.
    w.loadCase("line-1");
    QTRY_VERIFY(w.currentResult()->scenario.trajectory.typeName() == "line");
    QCOMPARE(w.scenarioPanel()->referenceCount(), std::size_t{4});  // the line type's field table
    QVERIFY(w.scenarioPanel()->referenceBox(3)->isVisibleTo(w.scenarioPanel()));
    QCOMPARE(w.scenarioPanel()->referenceBox(2)->value(), 0.463);
    w.loadCase("infinity-1");
    QTRY_VERIFY(w.currentResult()->scenario.trajectory.typeName() == "infinity");
    QCOMPARE(w.scenarioPanel()->referenceCount(), std::size_t{5});
  }

  /// A number beyond what a box once took by hand (a 150 kg plant robot, where the Plant box ended
  /// at 100 kg) is held as the file has it through every other edit, and each box's edit is told
  /// by its key in the history.
  void aNumberBeyondAnOldBoxMaximumSurvivesEveryOtherEditAndEachBoxIsToldByItsKey() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QTemporaryDir dir;
    nlohmann::json json = nlohmann::json::parse(slurp(QString(WMR_SOURCE_SCENARIO_DIR) + "/line-1.json"));
    json["name"] = "heavy";
    json["plant"] = {{"robot", {{"mass_kg", 150.0}}}, {"friction", {{"viscous_Nms", 0.001}, {"coulomb_Nm", 0.0}}}};
    std::ofstream((dir.path() + "/heavy.json").toStdString()) << json.dump();
    QVERIFY(w.openFile(dir.path() + "/heavy.json"));
    QTRY_COMPARE(QString::fromStdString(w.currentResult()->scenario.name), QString("heavy"));
    PlantPanel* plant = w.plantPanel();
    QCOMPARE(plant->box("robot.mass_kg")->value(), 150.0);
    // Edits elsewhere in the plant (a number, a group) and in the Scenario dock keep the 150 kg.
    plant->box("friction.viscous_Nms")->setValue(0.002);
    plant->group(PlantPanel::kSensing)->setChecked(true);
    w.scenarioPanel()->massBox()->setValue(0.7);
    QTRY_COMPARE(w.currentResult()->scenario.robot.mass_kg, 0.7);
    const Scenario& edited = w.caseDocument().scenario();
    QVERIFY(edited.plant.sensing.has_value());
    QCOMPARE(edited.plant.friction->viscous_Nms, 0.002);
    QCOMPARE(edited.plant.robot->mass_kg, 150.0);
    const QUndoStack* stack = w.caseDocument().undoStack();
    QCOMPARE(stack->count(), 3);
    QCOMPARE(stack->text(0), QString("plant.friction.viscous_Nms 0.001 → 0.002"));
    QCOMPARE(stack->text(2), QString("robot.mass_kg 0.65 → 0.7"));
  }

  /// The model error switched on after the Scenario dock's mass changed starts from that mass.
  void theModelErrorSwitchedOnStartsFromTheNominalRobotAsEdited() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.scenarioPanel()->massBox()->setValue(0.7);
    QTRY_COMPARE(w.currentResult()->scenario.robot.mass_kg, 0.7);
    w.plantPanel()->group(PlantPanel::kModelError)->setChecked(true);
    QTRY_VERIFY(w.currentResult()->scenario.plant.robot.has_value());
    QCOMPARE(w.currentResult()->scenario.plant.robot->mass_kg, 0.7);
  }

  void thePlantPanelSwitchesEffectsAndTheFiguresShowThem() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    PlantPanel* plant = w.plantPanel();
    QVERIFY(!w.currentResult()->scenario.plant.any());
    QCOMPARE(w.gainsPanel()->scores()->item(GainsPanel::kSaturated, GainsPanel::kThisRun)->text(), QString("–"));
    // Realistic: every effect on at share/plants/realistic.json's levels, simulated at once.
    plant->realisticButton()->click();
    QTRY_VERIFY(w.currentResult()->scenario.plant.any());
    const PlantSettings& on = w.currentResult()->scenario.plant;
    QVERIFY(on.robot && on.friction && on.disturbance && on.actuator && on.sensing);
    QCOMPARE(on.friction->coulomb_Nm, 0.002);
    QCOMPARE(on.robot->mass_kg, 0.78);
    QCOMPARE(on.robot->half_track_m, 0.105);  // a key the file leaves out: the nominal's
    QVERIFY(w.gainsPanel()->scores()->item(GainsPanel::kSaturated, GainsPanel::kThisRun)->text().endsWith("%"));
    // The torque plot draws the drive's bounds and the commanded torques; the trajectory the measured pose.
    const auto titles = [&](const char* id) {
      QStringList out;
      for (FigureWidget* f : w.figures())
        if (f->spec().id == id)
          for (QwtPlotCurve* c : curvesOf(f)) out << c->title().text();
      return out;
    };
    QVERIFY(titles("torque").contains("drive limit ±τ_max"));
    QVERIFY(titles("torque").contains("τ_r commanded"));
    QVERIFY(titles("trajectory").contains("robot (measured)"));
    for (FigureWidget* f : w.figures())
      if (f->spec().id == "torque")
        for (QwtPlotCurve* c : curvesOf(f))
          if (c->title().text() == "drive limit ±τ_max") QCOMPARE(c->sample(0).y(), 0.2);
    // One effect off, one number changed: each reaches the next run.
    plant->group(PlantPanel::kFriction)->setChecked(false);
    QTRY_VERIFY(!w.currentResult()->scenario.plant.friction);
    plant->box("actuator.max_torque_Nm")->setValue(0.05);
    QTRY_COMPARE(w.currentResult()->scenario.plant.actuator->max_torque_Nm, 0.05);
    // A part of a disturbance channel is there while its first number is not 0, with its second.
    plant->box("disturbance.torque_Nm.sine.amplitude")->setValue(0.003);
    QTRY_VERIFY(w.currentResult()->scenario.plant.disturbance->torque_Nm.sine.has_value());
    QCOMPARE(w.currentResult()->scenario.plant.disturbance->torque_Nm.sine->amplitude, 0.003);
    QCOMPARE(w.currentResult()->scenario.plant.disturbance->torque_Nm.sine->frequency_hz, 0.5);
    plant->box("disturbance.torque_Nm.sine.frequency_hz")->setValue(2.0);
    QTRY_COMPARE(w.currentResult()->scenario.plant.disturbance->torque_Nm.sine->frequency_hz, 2.0);
    plant->box("disturbance.force_N.step.value")->setValue(0.0);
    QTRY_VERIFY(!w.currentResult()->scenario.plant.disturbance->force_N.step.has_value());
    // A delay beyond T0 is refused inline, naming the key; the last valid run stays.
    const CaseRunPtr before = w.currentResult();
    plant->box("sensing.delay_s")->setValue(0.5);
    QTRY_VERIFY(w.statusBar()->currentMessage().contains("plant.sensing.delay_s"));
    QCOMPARE(w.currentResult(), before);
    plant->box("sensing.delay_s")->setValue(0.02);
    // Ideal: back to the paper's robot, the plain figures.
    plant->idealButton()->click();
    QTRY_VERIFY(!w.currentResult()->scenario.plant.any());
    QTRY_VERIFY(!titles("torque").contains("drive limit ±τ_max"));
    QVERIFY(!titles("trajectory").contains("robot (measured)"));
  }

  void theUncertaintyPanelDrawsTheBandOfItsPopulationAndTunesAgainstIt() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    UncertaintyPanel* u = w.uncertaintyPanel();
    // The label breaks key paths after their dots with zero-width spaces.
    const auto errorText = [u] { return u->findChild<QLabel*>("uncertainty-error")->text().remove(QChar(0x200B)); };
    const auto bands = [&](const char* id) {
      for (FigureWidget* f : w.figures())
        if (f->spec().id == id) return static_cast<std::size_t>(f->plot()->itemList(QwtPlotItem::Rtti_PlotIntervalCurve).size());
      return std::size_t{0};
    };
    QCOMPARE(bands("position-error"), std::size_t{0});
    QCOMPARE(w.gainsPanel()->scores()->item(GainsPanel::kMseX, GainsPanel::kP95)->text(), QString("–"));
    // Realistic: six uncertain settings, 64 robots, the band drawn after the nominal run.
    QSignalSpy shown(&w, &MainWindow::bandShown);
    u->realisticButton()->click();
    QVERIFY(shown.wait(20000));
    QVERIFY(w.currentResult()->scenario.uncertainty.has_value());
    QCOMPARE(w.currentResult()->scenario.uncertainty->parameters.size(), std::size_t{6});
    QCOMPARE(bands("position-error"), std::size_t{2});  // x_r − x and y_r − y
    QCOMPARE(bands("orientation-error"), std::size_t{1});
    QCOMPARE(bands("lyapunov"), std::size_t{0});
    const QString p95 = w.gainsPanel()->scores()->item(GainsPanel::kMseTheta, GainsPanel::kP95)->text();
    bool ok = false;
    const double p95_theta = p95.toDouble(&ok);
    QVERIFY2(ok, qPrintable(p95));
    QVERIFY(p95_theta >= w.currentResult()->summary.metrics.mse_theta * 0.5);
    QCOMPARE(w.gainsPanel()->scores()->item(GainsPanel::kDiverged, GainsPanel::kP95)->text(), QString("0.0 %"));
    QVERIFY(u->distribution()->isVisible() || !u->isVisible());
    QVERIFY(!u->distribution()->plot()->itemList(QwtPlotItem::Rtti_PlotHistogram).empty());
    {
      // Export writes the population's figures beside the run's, as the headless --monte-carlo does.
      QTemporaryDir dir;
      FigureOptions options;
      options.render.size = QSize(400, 300);
      QVERIFY(w.exportFigures(dir.path(), options));
      for (const char* f : {"circle-1-mc-trajectory.png", "circle-1-mc-position-error.png", "circle-1-mc-distribution.png"})
        QVERIFY2(QFile::exists(dir.path() + "/" + f), f);
    }
    // A gain change: the nominal run, then the band of the same gains.
    const std::size_t before = w.bandsShown();
    w.gainsPanel()->spinBox(kK1)->setValue(0.6);
    QTRY_VERIFY_WITH_TIMEOUT(w.bandsShown() > before, 20000);
    QCOMPARE(w.currentResult()->scenario.gains.k1, 0.6);
    // Fewer robots, and one setting of the user's own.
    u->samplesBox()->setValue(16);
    u->setRow(0, "plant.robot.mass_kg", "uniform", "0.5 0.7");
    QTRY_VERIFY_WITH_TIMEOUT(w.gainsPanel()->scores()->horizontalHeaderItem(GainsPanel::kP95)->text() == "p95 (16)", 20000);
    QCOMPARE(w.currentResult()->scenario.uncertainty->parameters[0].distribution.kind, Distribution::Kind::Uniform);
    // Bad values are one line in the panel, naming the row; the last valid run stays.
    const CaseRunPtr last = w.currentResult();
    u->setRow(0, "plant.robot.mass_kg", "uniform", "0.5");
    QTRY_VERIFY(errorText().contains("row 1 (plant.robot.mass_kg)"));
    QCOMPARE(w.currentResult(), last);
    u->setRow(0, "robot.mas_kg", "relative", "0.1");
    QTRY_VERIFY(errorText().contains("uncertainty.parameters.robot.mas_kg"));
    // Switching a row's distribution before its values fit it (as a user does), a duplicate key:
    // named, never thrown out of an event handler; a session saved meanwhile holds the last valid
    // uncertainty and opens again.
    static_cast<QComboBox*>(u->table()->cellWidget(0, 1))->setCurrentText("uniform");
    QTRY_VERIFY(errorText().contains("two numbers, lower upper"));
    u->table()->item(0, 2)->setText("abc");
    QTRY_VERIFY(errorText().contains("'abc'"));
    u->setRow(0, "plant.robot.inertia_c_kgm2", "relative", "0.1");
    QTRY_VERIFY(errorText().contains("one distribution per key"));
    {
      QTemporaryDir dir;
      const QString path = dir.path() + "/mid-edit.json";
      QVERIFY(w.saveSessionFile(path));
      const Session saved = loadSessionFile(path.toStdString());  // the strict reader: it opens
      QVERIFY(saved.scenario.uncertainty.has_value());
      QCOMPARE(saved.scenario.uncertainty->parameters[0].distribution.kind, Distribution::Kind::Uniform);
    }
    u->setRow(0, "plant.robot.mass_kg", "relative", "0.2");
    QTRY_VERIFY(u->findChild<QLabel*>("uncertainty-error")->isHidden());
    // Robust tuning from the PSO panel: K robots of this uncertainty, the swarm as usual.
    PsoPanel* pso = w.psoPanel();
    pso->particlesBox()->setValue(6);
    pso->iterationsBox()->setValue(3);
    pso->robustBox()->setCurrentText("worst");
    pso->robustSamplesBox()->setValue(4);
    QSignalSpy finished(&w, &MainWindow::psoFinished);
    pso->startButton()->click();
    QVERIFY(finished.wait(60000));
    const TuningRecordPtr record = w.tuningRecord();
    QVERIFY(record != nullptr);
    QVERIFY(record->request.tuning.robust.mode == RobustMode::Worst);
    QCOMPARE(record->request.tuning.robust.samples, std::size_t{4});
    QCOMPARE(record->result.history.size(), std::size_t{3});
    // Off: the plain figures again.
    u->group()->setChecked(false);
    QTRY_COMPARE(bands("position-error"), std::size_t{0});
    QVERIFY(!w.currentResult()->scenario.uncertainty.has_value());
    QCOMPARE(w.gainsPanel()->scores()->item(GainsPanel::kMseX, GainsPanel::kP95)->text(), QString("–"));
  }

  void aRowTheCaseRefusedIsTakenOnOnceTheCaseHasItsNumberAndAPlantErrorIsToldInThePlantDock() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    UncertaintyPanel* u = w.uncertaintyPanel();
    PlantPanel* plant = w.plantPanel();
    const QLabel* u_error = u->findChild<QLabel*>("uncertainty-error");
    // circle-1's plant has no friction: a friction draw is refused, named under the table.
    u->group()->setChecked(true);
    u->setRow(0, "plant.friction.coulomb_Nm", "relative", "0.2");
    QTRY_VERIFY2(u_error->text().contains("coulomb_Nm"), qPrintable(u_error->text()));  // (the dots carry break points)
    QVERIFY(!w.editedScenario().uncertainty.has_value());
    // Friction on: the row is taken on as it stands, and runs.
    plant->group(PlantPanel::kFriction)->setChecked(true);
    QVERIFY(w.editedScenario().uncertainty.has_value());
    QCOMPARE(QString::fromStdString(w.editedScenario().uncertainty->parameters[0].key), QString("plant.friction.coulomb_Nm"));
    QVERIFY(u_error->isHidden() || u_error->text().isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(w.currentResult()->scenario.uncertainty.has_value() && w.currentResult()->scenario.plant.friction, 20000);
    // A delay longer than T0: said under the Plant dock's groups and in place of the verdict (the
    // plots keep the last run); a valid one runs again.
    plant->group(PlantPanel::kSensing)->setChecked(true);
    plant->box("sensing.delay_s")->setValue(0.5);
    QVERIFY2(plant->errorLabel()->text().startsWith("plant.sensing.delay_s: expected at most one sample period"),
             qPrintable(plant->errorLabel()->text()));
    QVERIFY(w.verdictLabel()->text().startsWith("<span style=\"color:#b9770e\">not simulated</span>"));
    plant->box("sensing.delay_s")->setValue(0.01);
    QTRY_VERIFY_WITH_TIMEOUT(w.currentResult()->scenario.plant.sensing && w.currentResult()->scenario.plant.sensing->delay_s == 0.01, 20000);
    QVERIFY(!w.verdictLabel()->text().contains("not simulated"));
    QVERIFY(plant->errorLabel()->text().isEmpty());
  }

  void aDivergingGainSetIsReportedAsDivergedNeverAsANumber() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QVERIFY(w.loadCase("line-2"));
    QTRY_COMPARE(QString::fromStdString(w.currentResult()->scenario.name), QString("line-2"));
    w.gainsPanel()->spinBox(kK1)->setValue(0.5);  // diverges on line-2 (docs/reading-the-paper.md: the edge is not monotone)
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.5);
    QVERIFY(w.currentResult()->summary.status == RunStatus::Diverged);
    QCOMPARE(w.gainsPanel()->scores()->item(GainsPanel::kMseX, GainsPanel::kThisRun)->text(), QString("diverged"));
    QVERIFY(w.gainsPanel()->scores()->item(GainsPanel::kMseX, GainsPanel::kThisRun)->toolTip().startsWith("diverged at t = "));
    QVERIFY(w.gainsPanel()->scores()->item(GainsPanel::kDiverged, GainsPanel::kThisRun)->text().startsWith("at "));
    QVERIFY(w.statusBar()->currentMessage().contains("DIVERGED"));
    QVERIFY(!w.statusBar()->currentMessage().contains("nan", Qt::CaseInsensitive));
  }

  void sessionSaveThenLoadRoundTrips() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.loadCase("infinity-1");
    w.gainsPanel()->spinBox(kK1)->setValue(0.7);
    QTRY_COMPARE(w.currentResult()->scenario.gains.k1, 0.7);
    w.pinBaseline();
    w.gainsPanel()->spinBox(0)->setValue(2.5);
    w.psoPanel()->seedBox()->setValue(42);
    w.psoPanel()->presetBox()->setCurrentText("linear-inertia");  // puts its coefficients in the boxes
    QCOMPARE(w.psoPanel()->request().pso.inertia, 0.9);
    QCOMPARE(w.psoPanel()->request().pso.inertia_end, 0.4);
    w.psoPanel()->c1Box()->setValue(1.7);
    w.psoPanel()->particlesBox()->setValue(12);
    {
      // Options the panel has no box for (a session from another tool, or an older window) are kept.
      TuningRequest r = w.psoPanel()->request();
      r.pso.boundary = BoundaryRule::Reflect;
      r.pso.topology = Topology::Ring;
      r.pso.velocity_clamp = 0.5;
      w.psoPanel()->setRequest(r);
      QCOMPARE(w.psoPanel()->request().pso.velocity_clamp, 0.5);
      QVERIFY(w.psoPanel()->request().pso.topology == Topology::Ring);
    }
    const Scenario edited = w.editedScenario();
    const TuningRequest pso = w.psoPanel()->request();
    QTemporaryDir dir;
    const QString path = dir.path() + "/session.json";
    QVERIFY(w.saveSessionFile(path));
    QVERIFY(!w.isModified());

    MainWindow& again = open();
    QTRY_VERIFY(again.currentResult() != nullptr);
    QVERIFY(again.openSessionFile(path));
    const Scenario loaded = again.editedScenario();
    QCOMPARE(QString::fromStdString(loaded.name), QString("infinity-1"));
    QCOMPARE(loaded.gains, edited.gains);
    QCOMPARE(loaded.simulation.duration_s, edited.simulation.duration_s);
    QVERIFY(again.psoPanel()->request() == pso);
    QTRY_VERIFY(again.baselineResult() != nullptr);
    QCOMPARE(again.baselineResult()->scenario.gains.k1, 0.7);
    QCOMPARE(again.baselineResult()->scenario.gains.Kp, 1.0);  // pinned before Kp was changed
    QTRY_COMPARE(again.currentResult()->scenario.gains.Kp, 2.5);
    QVERIFY(!again.isModified());
  }

  /// Under a real X server (ctest runs it with xvfb-run; skipped, and so failed, elsewhere): the
  /// window as a user sees it, OpenGL robot view included.
  void underXvfbTheWindowShowsPlotsWithDataAndTheRobot() {
    if (QGuiApplication::platformName() == "offscreen") QSKIP("needs an X server (ctest runs it under xvfb-run)");
    MainWindow& w = open();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.robotView()->timeSlider()->setValue(200);
    QTest::qWait(300);
    QImage shot = w.grab().toImage().convertToFormat(QImage::Format_RGB32);
    if (const QByteArray dir = qgetenv("WMR_SCREENSHOT_DIR"); !dir.isEmpty()) shot.save(QString(dir) + "/window.png");
    QVERIFY(shot.width() >= 800 && shot.height() >= 500);
    // Not blank: a drawn window has many colours.
    QSet<QRgb> colours;
    for (int y = 0; y < shot.height(); y += 3)
      for (int x = 0; x < shot.width(); x += 3) colours.insert(shot.pixel(x, y));
    QVERIFY2(colours.size() > 100, qPrintable(QString::number(colours.size())));
    const auto countNear = [&](const QRect& area, const QColor& c, int tolerance) {
      int n = 0;
      for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x) {
          const QColor p = shot.pixelColor(x, y);
          if (std::abs(p.red() - c.red()) + std::abs(p.green() - c.green()) + std::abs(p.blue() - c.blue()) <= tolerance) ++n;
        }
      return n;
    };
    // Every plot's canvas shows its curves in the figures' blue (the Lyapunov plot: black).
    for (const FigureWidget* f : w.figures()) {
      QWidget* canvas = f->plot()->canvas();
      const QRect area(canvas->mapTo(&w, QPoint(0, 0)), canvas->size());
      const QColor colour = f->spec().id == "lyapunov" ? QColor(0, 0, 0) : QColor(31, 78, 156);
      QVERIFY2(countNear(area.adjusted(2, 2, -2, -2), colour, 60) > 30, f->spec().id.c_str());
    }
    // The robot view draws the robot in its orange: through a QOpenGLWidget when WMR_ROBOT_VIEW=gl
    // (the second ctest run), else by OSMesa, which the software GL of Xvfb selects.
    QWidget* arena = w.robotView()->arena();
    const bool forced_gl = qEnvironmentVariable("WMR_ROBOT_VIEW") == "gl";
    QCOMPARE(qobject_cast<QOpenGLWidget*>(arena) != nullptr, forced_gl);
    QVERIFY2(w.robotView()->backend().description.contains(forced_gl ? "OpenGL window" : "llvmpipe"),
             qPrintable(w.robotView()->backend().description));
    const QRect area(arena->mapTo(&w, QPoint(0, 0)), arena->size());
    const QColor robot = QColor::fromRgbF(kRobotColour.r, kRobotColour.g, kRobotColour.b);
    QVERIFY(countNear(area, robot, 40) > 20);
    // Still there after the window (and so the view) is resized: the OSMesa view once went blank
    // here, its new context's objects deleted by the old context's teardown.
    const QSize before = arena->size();
    w.resize(1200, 820);
    QTRY_VERIFY(arena->size() != before);
    QTest::qWait(200);
    shot = w.grab().toImage().convertToFormat(QImage::Format_RGB32);
    QVERIFY(countNear(QRect(arena->mapTo(&w, QPoint(0, 0)), arena->size()), robot, 40) > 20);

    // The PSO tab during a run: the particle cloud is drawn in its blue inside the plot.
    w.psoPanel()->particlesBox()->setValue(30);
    w.psoPanel()->iterationsBox()->setValue(25);
    QSignalSpy finished(&w, &MainWindow::psoFinished);
    QVERIFY(w.startPso());
    QVERIFY(finished.wait(30000));
    // In a narrow dock the cloud sits under the convergence plot: scrolled into view, as a user does.
    QWidget* cloud = w.psoPanel()->cloudPlot()->canvas();
    for (QWidget* p = cloud->parentWidget(); p; p = p->parentWidget())
      if (auto* scroll = qobject_cast<QScrollArea*>(p)) scroll->ensureWidgetVisible(cloud);
    QTest::qWait(100);
    const QImage pso = w.grab().toImage().convertToFormat(QImage::Format_RGB32);
    if (const QByteArray dir = qgetenv("WMR_SCREENSHOT_DIR"); !dir.isEmpty()) pso.save(QString(dir) + "/window-pso.png");
    QVERIFY(cloud->isVisible());
    const QRect cloud_area(cloud->mapTo(&w, QPoint(0, 0)), cloud->size());
    int blue = 0;
    for (int y = cloud_area.top(); y <= cloud_area.bottom(); ++y)
      for (int x = cloud_area.left(); x <= cloud_area.right(); ++x) {
        const QColor p = pso.pixelColor(x, y);
        if (p.blue() > p.red() + 60 && p.blue() > 120) ++blue;
      }
    QVERIFY2(blue > 20, qPrintable(QString::number(blue)));

    // The Scenario tab with the FOPID chosen (for the eye; the checks are in the offscreen tests).
    if (const QByteArray dir = qgetenv("WMR_SCREENSHOT_DIR"); !dir.isEmpty()) {
      w.scenarioPanel()->controllerBox()->setCurrentText("fopid");
      w.scenarioPanel()->parentWidget()->raise();
      w.findChild<QDockWidget*>("dock-scenario")->raise();
      QTest::qWait(200);
      w.grab().save(QString(dir) + "/window-scenario.png");
      w.findChild<QDockWidget*>("dock-gains")->raise();
      QTest::qWait(200);
      w.grab().save(QString(dir) + "/window-fopid.png");
    }
  }

  void choosingFopidShowsItsOrdersAndSimulatesIt() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    GainsPanel* gains = w.gainsPanel();
    QVERIFY(!gains->slider(ControllerParams::kLambda)->isVisible());
    w.scenarioPanel()->controllerBox()->setCurrentText("fopid");
    QVERIFY(gains->slider(ControllerParams::kLambda)->isVisibleTo(gains));
    QVERIFY(gains->slider(ControllerParams::kMu)->isVisibleTo(gains));
    QTRY_COMPARE(QString::fromStdString(w.currentResult()->scenario.controllerName()), QString("fopid"));
    gains->spinBox(ControllerParams::kLambda)->setValue(0.8);
    QTRY_COMPARE(w.currentResult()->scenario.fractional.lambda, 0.8);
    QVERIFY(w.currentResult()->summary.status == RunStatus::Ok);
    // computed-torque reads k1 … k4 only: the PID rows are disabled.
    w.scenarioPanel()->controllerBox()->setCurrentText("computed-torque");
    QVERIFY(!gains->slider(0)->isEnabled());
    QVERIFY(gains->slider(kK1)->isEnabled());
    QVERIFY(!gains->slider(ControllerParams::kLambda)->isVisibleTo(gains));
  }

  void playMovesTheTimeCursorForward() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    RobotView* view = w.robotView();
    view->setPlaying(true);
    QVERIFY(view->isPlaying());
    QTRY_VERIFY(view->time() > 0.2);
    view->setPlaying(false);
    const double t = view->time();
    QVERIFY(w.figures()[2]->cursorText().startsWith(QString("t = %1 s").arg(t, 0, 'f', 2)));
    QTest::qWait(100);
    QCOMPARE(view->time(), t);  // paused
  }

  void closingWithUnsavedChangesAsksFirst() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QVERIFY(w.close());  // nothing changed: no question
    QVERIFY(fx_.questions.isEmpty());
    MainWindow& edited = open();
    QTRY_VERIFY(edited.currentResult() != nullptr);
    edited.gainsPanel()->spinBox(kK1)->setValue(0.4);
    fx_.answer = QMessageBox::Cancel;
    QVERIFY(!edited.close());
    QCOMPARE(fx_.questions.size(), 1);
    QVERIFY(edited.isVisible());
    fx_.answer = QMessageBox::Discard;
    QVERIFY(edited.close());
    // The layout is kept for the next start.
    QVERIFY(!QSettings().value("window/state").toByteArray().isEmpty());
  }

  void loadingAnotherCaseAsksBeforeDroppingEdits() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    QVERIFY(w.loadCase("circle-2"));  // nothing edited: no question
    QVERIFY(fx_.questions.isEmpty());
    w.gainsPanel()->spinBox(kK1)->setValue(0.45);
    fx_.answer = QMessageBox::Cancel;
    QComboBox* cases = w.scenarioPanel()->caseBox();
    cases->setCurrentText("line-1");
    Q_EMIT cases->activated(cases->currentIndex());  // as a user's choice in the list
    QCOMPARE(fx_.questions.size(), 1);
    QCOMPARE(cases->currentText(), QString("circle-2"));  // the choice is undone
    QCOMPARE(w.gainsPanel()->params().gains.k1, 0.45);    // and the edit kept
    QCOMPARE(QString::fromStdString(w.editedScenario().name), QString("circle-2"));
    fx_.answer = QMessageBox::Discard;
    QVERIFY(w.loadCase("line-1"));
    QCOMPARE(fx_.questions.size(), 2);
    QCOMPARE(QString::fromStdString(w.editedScenario().name), QString("line-1"));
  }

  void closingDuringAPsoRunStopsItPromptly() {
    MainWindow& w = open();
    QTRY_VERIFY(w.currentResult() != nullptr);
    w.psoPanel()->iterationsBox()->setValue(100000);
    QVERIFY(w.startPso());
    QTRY_VERIFY(w.psoPanel()->progressBar()->value() >= 1);
    QVERIFY(w.close());
    QVERIFY(w.tuningWorker()->isRunning());  // asked to stop; the thread ends within one simulation
    fx_.close();  // joins it (the benchmark times this; a hang fails the test by ctest's timeout)
  }
};

WMR_GUI_TEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
