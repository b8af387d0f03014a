#include "main_window.hpp"

#include "common/demand.hpp"
#include "dialogs/export_dialog.hpp"
#include "plots/path_editor.hpp"
#include "input/shortcut_router.hpp"
#include "input/wheel_guard.hpp"

#include <algorithm>
#include <stdexcept>

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QTimer>
#include <QShortcut>
#include <QPushButton>
#include <QProgressBar>
#include <QMenuBar>
#include <QResizeEvent>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSignalBlocker>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QUndoView>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>

#include "io/scenario_io.hpp"
#include "common/value_check.hpp"
#include "panels/cases_panel.hpp"
#include "panels/gain_sets_panel.hpp"
#include "panels/gains_panel.hpp"
#include "panels/pso_panel.hpp"
#include "panels/robot_view.hpp"
#include "panels/run_verdict.hpp"
#include "panels/plant_panel.hpp"
#include "panels/uncertainty_panel.hpp"
#include "panels/scenario_panel.hpp"
#include "plots/figure_widget.hpp"
#include "tuning/optimisers.hpp"

namespace wmr::ui {

namespace {

constexpr int kDrawIntervalMs = 40;  // the PSO views redraw at most 25 times a second
constexpr int kRecoveryIntervalMs = 3000;  // unsaved work is at most this old in the recovery file

/// A user's path as the Scenario dock sums it up: its length and how long it takes, and whether
/// the run ends before it does (empty for the paper's shapes).
QString pathSummary(const Scenario& s, const Trajectory& made);

QString pathSummary(const Scenario& s) {
  if (s.trajectory.type->points == PathPoints::None) return {};
  try {
    return pathSummary(s, *s.trajectory.shared());
  } catch (const std::invalid_argument& e) {
    return QString::fromStdString(e.what());
  }
}

/// The same for the reference already made from s.
QString pathSummary(const Scenario& s, const Trajectory& made) {
  const std::optional<PathExtent> e = made.extent();
  if (!e) return {};
  const double duration = s.simulation.duration_s;
  const auto seconds = [](double t) { return QString::number(t, 'f', 1) + " s"; };
  const QString late = " — the run ends at " + seconds(duration) + ", before the ";
  switch (e->kind) {
    case PathExtent::Kind::Path:
      return QString("%1 m, %2 from rest to rest").arg(e->length_m, 0, 'f', 2).arg(seconds(e->end_s)) +
             (e->end_s > duration ? late + "path does" : QString());
    case PathExtent::Kind::Lap:
      return QString("one lap %1 m, %2 a lap at speed").arg(e->length_m, 0, 'f', 2).arg(seconds(e->lap_s));
    case PathExtent::Kind::Recording:
      return "recorded over " + seconds(e->end_s) + (e->end_s > duration ? late + "recording does" : QString());
  }
  return {};
}



}  // namespace

MainWindow::MainWindow(std::vector<Scenario> builtins, std::string version, const Registry& registry,
                       const std::string& first_case, QWidget* parent)
    : QMainWindow(parent), registry_(registry), doc_(std::move(builtins)), version_(std::move(version)) {
  setObjectName("main-window");
  runs_ = new RunCoordinator(doc_.builtins(), this);

  auto* central = new QWidget(this);
  auto* grid = new QGridLayout(central);
  grid->setContentsMargins(4, 4, 4, 4);
  grid->setSpacing(4);
  int cell = 0;
  for (const FigureSpec& spec : runFigures()) {
    auto* figure = new FigureWidget(spec, central);
    figure->setObjectName(QString::fromStdString("figure-" + spec.id));
    figure->setMinimumSize(260, 180);
    figure->enableInteraction([this](double t) {
      robot_->setTime(t);
      moveTimeCursors();
    });
    figures_.push_back(figure);
    grid->addWidget(figure, cell / 2, cell % 2);
    ++cell;
    if (spec.trajectory) {
      trajectory_figure_ = figure;
      path_editor_ = new PathEditor(figure->plot());
    }
  }
  setCentralWidget(central);

  verdict_ = new QLabel(this);
  verdict_->setObjectName("run-verdict");
  verdict_->setTextFormat(Qt::RichText);
  statusBar()->addPermanentWidget(verdict_);
  // A run longer than a moment says so, and can be stopped (Esc): the plots show the last run
  // finished until it ends.
  run_progress_ = new QProgressBar(this);
  run_progress_->setObjectName("run-progress");
  run_progress_->setRange(0, 1000);
  run_progress_->setMaximumWidth(260);
  run_progress_->hide();
  stop_run_ = new QPushButton("Stop run", this);
  stop_run_->setObjectName("stop-run");
  stop_run_->setToolTip("Stop the simulation in flight (Esc); the plots keep the last run that finished");
  stop_run_->hide();
  statusBar()->addPermanentWidget(run_progress_);
  statusBar()->addPermanentWidget(stop_run_);
  progress_timer_ = new QTimer(this);
  progress_timer_->setInterval(200);
  connect(progress_timer_, &QTimer::timeout, this, &MainWindow::showRunProgress);
  connect(stop_run_, &QPushButton::clicked, this, [this] {
    if (!runs_->progress().running) return;
    const SimulationWorker::Progress p = runs_->progress();
    runs_->stopRun();
    statusBar()->showMessage(QString("run stopped at t = %1 s of %2 s: the plots show the last run that finished")
                                 .arg(static_cast<double>(p.done) * p.sample_period_s, 0, 'f', 1)
                                 .arg(static_cast<double>(p.total - 1) * p.sample_period_s, 0, 'f', 1));
    showRunProgress();
  });
  auto* escape = new QShortcut(QKeySequence(Qt::Key_Escape), this);
  connect(escape, &QShortcut::activated, stop_run_, [this] {
    if (stop_run_->isVisible()) stop_run_->click();
  });
  // The wheel scrolls a scrolling panel; a box under the pointer changes only once it has the focus.
  wheel_guard_ = new WheelGuard(this, this);
  const auto dock = [this](const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area,
                           bool scrollable = false) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    if (scrollable) {
      // The form panels: a panel taller than a small screen stays usable.
      auto* scroll = new QScrollArea(d);
      scroll->setWidget(content);
      scroll->setWidgetResizable(true);
      scroll->setFrameShape(QFrame::NoFrame);
      // It scrolls up and down only: the dock is never narrower than its panel, so that no value
      // is cut off on a small screen (the window's minimum width is the docks' and the plots').
      scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
      scroll->setMinimumWidth(content->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width());
      d->setWidget(scroll);
    } else {
      d->setWidget(content);
    }
    addDockWidget(area, d);
    return d;
  };
  scenario_ = new ScenarioPanel(doc_.builtinNames(), registry_, this);
  gains_ = new GainsPanel(this);
  plant_ = new PlantPanel(registry_, this);
  uncertainty_ = new UncertaintyPanel(this);
  pso_ = new PsoPanel(doc_.builtinNames(), this);
  robot_ = new RobotView(this);
  auto* history_view = new QUndoView(doc_.edits().undoStack(), this);
  history_view->setEmptyLabel("as loaded");
  history_view->setObjectName("history-view");
  history_view->setToolTip("Every change of the gains and the settings since the case was loaded: click one to go back "
                           "to it (Ctrl+Z undoes, Ctrl+Shift+Z redoes)");
  scenario_dock_ = dock("Scenario", "dock-scenario", scenario_, Qt::LeftDockWidgetArea, true);
  gain_sets_ = new GainSetsPanel(registry_, this);
  auto* gains_column = new QWidget(this);
  auto* gains_layout = new QVBoxLayout(gains_column);
  gains_layout->setContentsMargins(0, 0, 0, 0);
  gains_layout->addWidget(gains_);
  gains_layout->addWidget(gain_sets_, 1);  // the list takes the column's spare height
  gains_dock_ = dock("Gains", "dock-gains", gains_column, Qt::LeftDockWidgetArea, true);
  plant_dock_ = dock("Plant", "dock-plant", plant_, Qt::LeftDockWidgetArea, true);
  uncertainty_dock_ = dock("Uncertainty", "dock-uncertainty", uncertainty_, Qt::LeftDockWidgetArea, true);

  robot_dock_ = dock("Robot view", "dock-robot", robot_, Qt::RightDockWidgetArea);
  pso_dock_ = dock("PSO", "dock-pso", pso_, Qt::RightDockWidgetArea, true);
  history_dock_ = dock("History", "dock-history", history_view, Qt::RightDockWidgetArea);
  cases_ = new CasesPanel(doc_.builtins(), this);
  cases_dock_ = dock("All cases", "dock-cases", cases_, Qt::RightDockWidgetArea, true);
  connect(cases_dock_, &QDockWidget::visibilityChanged, runs_, &RunCoordinator::setCasesActive);
  connect(runs_, &RunCoordinator::caseRowFinished, cases_, &CasesPanel::showResult);
  connect(runs_, &RunCoordinator::caseRowFailed, cases_, &CasesPanel::showFailure);
  tabifyDockWidget(scenario_dock_, gains_dock_);
  tabifyDockWidget(gains_dock_, plant_dock_);
  tabifyDockWidget(plant_dock_, uncertainty_dock_);
  tabifyDockWidget(robot_dock_, pso_dock_);
  tabifyDockWidget(pso_dock_, history_dock_);
  tabifyDockWidget(history_dock_, cases_dock_);
  gains_dock_->raise();
  robot_dock_->raise();
  // Before restoreGeometry: 1600 × 1000, or the screen's free area if that is smaller (a laptop;
  // without a window manager nothing else would cap it).
  QSize size(1600, 1000);
  if (const QScreen* screen = QGuiApplication::primaryScreen()) size = size.boundedTo(screen->availableGeometry().size());
  resize(size);

  buildMenus();
  statusBar()->showMessage("ready");

  SimulationWorker* sim = runs_->caseWorker();
  connect(sim, &SimulationWorker::finished, this, &MainWindow::onRunFinished);
  // A run the scenario cannot make (a path dragged into a reversal) is told inline, as a value
  // being typed is: a dialog at every move of a drag would stop the drag.
  connect(sim, &SimulationWorker::failed, this, [this](const QString& message, quint64) {
    scenario_->showError(message);
    statusBar()->showMessage("not simulated: " + message);
  });
  connect(runs_->baselineWorker(), &SimulationWorker::failed, this,
          [this](const QString& message, quint64) { showError("the session's baseline: " + message); });
  connect(runs_->baselineWorker(), &SimulationWorker::finished, this, [this](const CaseRunPtr& r, quint64) {
    doc_.setBaseline(r);
    for (FigureWidget* f : figures_) f->setBaseline(logOf(doc_.baseline()));
    gains_->showScores(doc_.result().get(), doc_.baseline().get());
  });
  // The panels' edits go to the document; what it holds after each is run (and what an undo or
  // redo restores is shown on the panels first).
  CaseDocument& edits = doc_.edits();
  connect(&edits, &CaseDocument::changed, this, [this] {
    // A row the case refused (a friction draw while friction is off) is tried again after every
    // edit: taken on, it is a step of its own, which runs.
    if (uncertainty_pending_ && takeUncertainty()) return;
    markEdited();
    requestRun();
  });
  connect(&edits, &CaseDocument::restored, this, [this] {
    showEdited();
    markEdited();
    requestRun();
  });
  connect(scenario_, &ScenarioPanel::edited, this, [this] {
    const std::shared_ptr<const ControllerType> controller = scenario_->controller();
    gains_->setController(*controller);
    pso_->setContext(*controller, doc_.edits().caseName());
    doc_.edits().edit([this](Scenario& s) { s = scenario_->applyChoicesTo(s); });
  });
  // A box's number, as typed, by its key: the case has every number the Scenario panel shows.
  connect(scenario_, &ScenarioPanel::numberEdited, this, [this](const QString& key, double value) {
    const bool present = doc_.edits().setNumber(key.toStdString(), value);
    WMR_DEMAND(present && "a Scenario box whose number the case lacks");
    if (key.startsWith("robot.")) plant_->setNominal(doc_.edits().scenario().robot);
  });
  connect(plant_, &PlantPanel::edited, this,
          [this](const QString& action) { doc_.edits().setPlant(plant_->plant(), action.toStdString()); });
  connect(plant_, &PlantPanel::numberEdited, this, [this](const QString& key, double value) {
    if (!doc_.edits().setNumber(key.toStdString(), value)) doc_.edits().setPlant(plant_->plant());
  });
  connect(uncertainty_, &UncertaintyPanel::edited, this, [this] { takeUncertainty(); });
  connect(sim, &SimulationWorker::bandFinished, this, &MainWindow::onBandFinished);
  connect(sim, &SimulationWorker::bandFailed, this, [this](const QString& message, quint64) {
    uncertainty_->showError("not sampled: " + message);
    uncertainty_->showStatus({});
    uncertainty_->showDistribution(nullptr);
    band_ = nullptr;
    gains_->showPopulation(nullptr, false);
    for (FigureWidget* f : figures_)
      if (f->hasUncertainty()) f->setUncertainty(nullptr);
  });
  connect(scenario_, &ScenarioPanel::caseChosen, this, [this](const QString& name) {
    if (!loadCase(name.toStdString())) scenario_->revertCaseChoice();
  });
  connect(scenario_, &ScenarioPanel::openRequested, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open a scenario", lastFolder(), "Scenario files (*.json)");
    if (!path.isEmpty()) openScenarioFile(path);
  });
  connect(scenario_, &ScenarioPanel::saveRequested, this, &MainWindow::saveScenarioDialog);
  connect(gains_, &GainsPanel::paramsChanged, this, [this] { doc_.edits().setTunable(gains_->params()); });
  // A waypoint edited on the trajectory plot: each move of a drag runs (latest wins), the history
  // takes the edit once it is finished.
  connect(path_editor_, &PathEditor::changed, this, [this](const QString& action, bool finished) {
    scenario_->setPoints(path_editor_->points());
    trajectory_figure_->holdView(!finished);
    // An edit is kept only if a spline can follow the path (no reversal, no stop): else the path
    // goes back to where it was (and that runs), and the message says why. The path is fitted
    // once, for this check, the dock's summary and the run (TrajectorySpec::shared).
    std::shared_ptr<const Trajectory> made;
    if (finished) scenario_->showError({});  // a failed run of the drag's, inline: the run below says anew
    try {
      made = doc_.edits().setPoints(path_editor_->points(), action.toStdString(), finished);
    } catch (const std::invalid_argument& e) {
      path_editor_->revert();
      scenario_->setPoints(path_editor_->points());
      statusBar()->showMessage(QString("not changed: ") + e.what());
      return;
    }
    if (!made) return;  // a drag goes on
    scenario_->setPathSummary(pathSummary(doc_.edits().scenario(), *made));
    showWaypointBounds();
  });
  connect(path_editor_, &PathEditor::refused, this, [this](const QString& why) { statusBar()->showMessage(why); });
  connect(gains_, &GainsPanel::resetRequested, this, &MainWindow::resetGains);
  connect(gain_sets_, &GainSetsPanel::storeRequested, this, &MainWindow::storeGainSet);
  connect(gain_sets_, &GainSetsPanel::applyRequested, this, &MainWindow::applyGainSet);
  connect(gain_sets_, &GainSetsPanel::changed, this, [this] { markModified(); });
  connect(gain_sets_, &GainSetsPanel::importRequested, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Import gain sets", lastFolder(), "Gain set files (*.json)");
    if (!path.isEmpty()) importGainSets(path);
  });
  connect(gain_sets_, &GainSetsPanel::exportRequested, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export the gain sets", startIn("gain-sets.json"), "Gain set files (*.json)");
    if (!path.isEmpty()) exportGainSets(path);
  });
  connect(gains_, &GainsPanel::pinRequested, this, &MainWindow::pinBaseline);
  connect(gains_, &GainsPanel::unpinRequested, this, &MainWindow::unpinBaseline);
  connect(pso_, &PsoPanel::startRequested, this, &MainWindow::startPso);
  connect(pso_, &PsoPanel::stopRequested, this, &MainWindow::stopPso);
  connect(pso_, &PsoPanel::applyRequested, this, &MainWindow::applyBest);
  connect(pso_, &PsoPanel::settingsChanged, this, [this] { markModified(); });
  connect(robot_, &RobotView::timeChanged, this, [this](double) { moveTimeCursors(); });
  tuning_throttle_ = new DrawThrottle(kDrawIntervalMs, [this] { drawTuning(); }, this);
  connect(runs_->tuner(), &TuningWorker::progress, tuning_throttle_, &DrawThrottle::request);
  connect(runs_->tuner(), &TuningWorker::finished, this, &MainWindow::onTuningFinished);
  connect(runs_->tuner(), &TuningWorker::failed, this, [this](const QString& message) {
    pso_->showFailure(message);
    showError("PSO: " + message);
  });

  const QSettings settings;
  restoreWindowRect(settings);
  if (!restoreState(settings.value("window/state").toByteArray())) {
    // First start: the plots get the middle; the docks take their widths once the window is laid out.
    QTimer::singleShot(0, this, [this] { fitDocks(true); });
  }
  recovery_ = std::make_unique<RecoveryFile>();
  recovery_timer_ = new QTimer(this);
  recovery_timer_->setInterval(kRecoveryIntervalMs);
  connect(recovery_timer_, &QTimer::timeout, this, [this] { updateRecovery(false); });
  recovery_timer_->start();
  if (!loadCase(first_case)) loadCase(doc_.builtins().front().name);
  doc_.markClean();
  showModified();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus() {
  shortcuts_ = new ShortcutRouter(this, this);
  const auto action = [this](QMenu* menu, const QString& text, const QKeySequence& keys, auto slot) {
    QAction* a = menu->addAction(text);
    if (!keys.isEmpty()) {
      a->setShortcut(keys);
      shortcuts_->addCommand(a);
    }
    connect(a, &QAction::triggered, this, slot);
    return a;
  };
  QMenu* file = menuBar()->addMenu("&File");
  action(file, "&Open scenario or session…", QKeySequence::Open, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open a scenario or a session", lastFolder(), "JSON files (*.json)");
    if (!path.isEmpty()) openFile(path);
  });
  action(file, "Open recorded &path (CSV)…", QKeySequence("Ctrl+Shift+O"), [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open a recorded path: t, x, y (and theta) a row", lastFolder(),
                                                      "CSV files (*.csv);;All files (*)");
    if (!path.isEmpty()) openRecordedPath(path);
  });
  recent_menu_ = file->addMenu("Open &recent");
  rebuildRecentMenu();
  action(file, "Save scenario &as…", QKeySequence("Ctrl+Shift+A"), [this] { saveScenarioDialog(); });
  file->addSeparator();
  action(file, "&Save session", QKeySequence::Save, [this] {
    QString path = doc_.path();
    if (path.isEmpty())
      path = QFileDialog::getSaveFileName(this, "Save the session", startIn("session.json"), "Session files (*.json)");
    else if (!confirmOverwrite(path))
      return;
    if (!path.isEmpty()) saveSessionFile(path);
  });
  // Spelled out: QKeySequence::SaveAs is empty on platforms without a theme (offscreen, bare X).
  action(file, "Save session as…", QKeySequence("Ctrl+Shift+S"), [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save the session", doc_.path().isEmpty() ? startIn("session.json") : doc_.path(),
                                                      "Session files (*.json)");
    if (!path.isEmpty()) saveSessionFile(path);
  });
  file->addSeparator();
  action(file, "Export &figures…", QKeySequence("Ctrl+E"), [this] { exportFiguresDialog(); });
  action(file, "Export &report…", QKeySequence("Ctrl+R"), [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export the report", startIn("report.json"),
                                                      "JSON (*.json);;Markdown (*.md);;CSV (*.csv)");
    if (!path.isEmpty()) exportReport(path);
  });
  action(file, "Export &time series (CSV)…", QKeySequence("Ctrl+T"), [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export the run's time series",
                                                      startIn(QString::fromStdString(doc_.edits().loaded().name + ".csv")), "CSV (*.csv)");
    if (!path.isEmpty()) exportTimeSeries(path);
  });
  action(file, "Export &PSO history (CSV)…", QKeySequence("Ctrl+H"), [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export the PSO history", startIn("pso.csv"), "CSV (*.csv)");
    if (!path.isEmpty()) exportPsoHistory(path);
  });
  file->addSeparator();
  action(file, "&Quit", QKeySequence::Quit, [this] { close(); });

  QMenu* edit = menuBar()->addMenu("&Edit");
  for (const bool is_undo : {true, false}) {
    QUndoStack* stack = doc_.edits().undoStack();
    QAction* a = is_undo ? stack->createUndoAction(this, "&Undo") : stack->createRedoAction(this, "&Redo");
    a->setObjectName(is_undo ? "action-undo" : "action-redo");
    // Spelled out: the standard keys are empty on platforms without a theme; Ctrl+Y redoes too.
    a->setShortcuts(is_undo ? QList<QKeySequence>{QKeySequence("Ctrl+Z")}
                            : QList<QKeySequence>{QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")});
    edit->addAction(a);
    shortcuts_->addCommand(a);
  }
  edit->addSeparator();
  action(edit, "History", QKeySequence(), [this] { bringDock(history_dock_); });

  QMenu* run = menuBar()->addMenu("&Run");
  action(run, "&Pin as baseline", QKeySequence("Ctrl+B"), [this] { pinBaseline(); });
  action(run, "&Unpin baseline", QKeySequence("Ctrl+Shift+B"), [this] { unpinBaseline(); });
  action(run, "&Reset gains", QKeySequence("Ctrl+Shift+R"), [this] { resetGains(); });
  run->addSeparator();
  action(run, "&Start tuning", QKeySequence("F5"), [this] { startPso(); });
  action(run, "S&top tuning", QKeySequence("Shift+F5"), [this] { stopPso(); });
  action(run, "&Apply best gains", QKeySequence("Ctrl+Return"), [this] { applyBest(); });

  QMenu* view = menuBar()->addMenu("&View");
  action(view, "&Reset zoom", QKeySequence("Ctrl+0"), [this] { resetZoom(); });
  action(view, "&Play / pause", QKeySequence("Space"), [this] { robot_->setPlaying(!robot_->isPlaying()); });
  view->addSeparator();
  // Each dock by Ctrl+1 … Ctrl+8: shown and brought to the front of its tabs with the focus in it,
  // or hidden when it is in front already (a dock's own toggle hid a dock tabbed behind another
  // instead of showing it, so that the keyboard could not reach it).
  int number = 1;
  for (QDockWidget* d :
       {scenario_dock_, gains_dock_, plant_dock_, uncertainty_dock_, robot_dock_, pso_dock_, history_dock_, cases_dock_}) {
    QAction* a = action(view, d->windowTitle(), QKeySequence(QString("Ctrl+%1").arg(number++)), [this, d] { bringDock(d); });
    a->setObjectName("show-" + d->objectName());
    a->setCheckable(true);
    a->setChecked(!d->isHidden());
    connect(d, &QDockWidget::visibilityChanged, a, [a, d] { a->setChecked(!d->isHidden()); });
  }

  QMenu* help = menuBar()->addMenu("&Help");
  action(help, "&Mouse and keys", QKeySequence::HelpContents, [this] {
    QMessageBox::information(this, "Mouse and keys",
                             "Plots: wheel zooms; left-drag zooms into a rectangle; right click goes back to the whole "
                             "run; middle-drag or Ctrl+left-drag pans; Shift+click moves the time cursor; a click on a "
                             "legend entry hides or shows its curve; Ctrl+0 resets every plot.\n\n"
                             "Space plays or pauses the robot view (a focused button, tick box or list takes Space "
                             "itself); F5 starts the tuning, Shift+F5 stops it; Ctrl+B pins the run as a baseline; "
                             "Ctrl+S saves the session, Ctrl+Shift+S saves it as; Ctrl+E exports figures. The menu "
                             "keys work while a box has the focus; a box keeps copy, paste, cut, select all and its "
                             "own undo.\n\n"
                             "Your own path (a waypoints or lap case), on the trajectory plot: a click away from the "
                             "round handles adds a waypoint; a drag moves one; a right click on a handle, or Delete on "
                             "the one last pressed, removes it.\n\n"
                             "Undo and redo: Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y, for every change of the gains, the "
                             "scenario, the plant, the uncertainty and the path (a slider drag is one step); the History "
                             "dock lists them, and a click goes back to any.\n\n"
                             "Docks: Ctrl+1 … Ctrl+8 bring Scenario, Gains, Plant, Uncertainty, Robot view, PSO, "
                             "History and All cases to the front with the focus in them (or hide the one in front). "
                             "Number boxes take 5e-5 as typed, on Return; Esc stops a long run.");
  });
  action(help, "&About WMR Tuner", QKeySequence(), [this] {
    QMessageBox::about(this, "About WMR Tuner",
                       QString("<b>WMR Tuner %1</b><p>Trajectory-tracking control of a differential-drive mobile robot: "
                               "backstepping + PID, gains tuned by Particle Swarm Optimisation.</p>"
                               "<p>Built from the paper <i>Motion Control of Non-Holonomic Wheeled Mobile Robot Based "
                               "on Particle Swarm Optimization Method (PSO)</i>, published online 31 March 2019. "
                               "Equation numbers in the source and in docs/ are the paper's.</p>"
                               "<p>Robot view: %2.</p>")
                           .arg(QString::fromStdString(version_), robot_->backend().description.toHtmlEscaped()));
  });
}

void MainWindow::setDialogHandlers(std::function<void(const QString&)> error,
                                   std::function<QMessageBox::StandardButton(const QString&)> ask) {
  error_handler_ = std::move(error);
  ask_handler_ = std::move(ask);
}

void MainWindow::showError(const QString& message) {
  statusBar()->showMessage(message, 10000);
  if (error_handler_)
    error_handler_(message);
  else
    QMessageBox::warning(this, "WMR Tuner", message);
}

bool MainWindow::takeUncertainty() {
  // The Uncertainty panel as it is now: taken on when it parses and fits the case, else named
  // under its table (the case, its runs and its files keep the last valid one).
  uncertainty_pending_ = false;  // before the edit: its changed() must not try again
  try {
    doc_.edits().setUncertainty(uncertainty_->uncertainty());  // says changed(): it runs
  } catch (const std::invalid_argument& e) {
    uncertainty_pending_ = true;
    uncertainty_->showError(QString::fromStdString(e.what()));
    statusBar()->showMessage(QString("not simulated: ") + e.what());
    return false;
  }
  uncertainty_->showError({});
  return true;
}

void MainWindow::showRunProgress() {
  const SimulationWorker::Progress p = runs_->progress();
  const bool show = p.running && p.elapsed_s >= 0.5 && p.total > 0;
  if (!p.running && !runs_->busy()) progress_timer_->stop();
  run_progress_->setVisible(show);
  stop_run_->setVisible(show);
  if (!show) return;
  const double fraction = static_cast<double>(p.done) / static_cast<double>(p.total);
  run_progress_->setValue(static_cast<int>(1000.0 * fraction));
  run_progress_->setFormat(QString("simulating: t = %1 of %2 s")
                               .arg(static_cast<double>(p.done) * p.sample_period_s, 0, 'f', 0)
                               .arg(static_cast<double>(p.total - 1) * p.sample_period_s, 0, 'f', 0));
}

void MainWindow::requestRun() {
  const Scenario& s = doc_.edits().scenario();
  // Refused: said inline (the user is typing, no dialog), in the status bar, and in place of the
  // verdict, which would otherwise still be the last run's while the boxes show another case.
  const auto refuse = [this](const std::invalid_argument& e) {
    statusBar()->showMessage(QString("not simulated: ") + e.what());
    verdict_->setText("<span style=\"color:#b9770e\">not simulated</span> · the plots show the last run that was");
    verdict_->setToolTip(QString("not simulated: ") + e.what());
  };
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    // Under the panel whose box set it: the plant's numbers under the Plant dock's groups.
    const QString message = QString::fromStdString(e.what());
    const bool plant = message.startsWith("plant.");
    scenario_->showError(plant ? QString() : message);
    plant_->showError(plant ? message : QString());
    refuse(e);
    return;
  }
  scenario_->showError({});
  plant_->showError({});
  try {
    runs_->runEdited(s);  // and every built-in case with these gains, while its dock is shown
  } catch (const std::invalid_argument& e) {
    // Valid, but its uncertainty names a number it no longer has (friction switched off).
    uncertainty_->showError(QString::fromStdString(e.what()));
    refuse(e);
    return;
  }
  if (!uncertainty_pending_) uncertainty_->showError({});  // a refusal or a failed band of before
  progress_timer_->start();
}

void MainWindow::onRunFinished(const CaseRunPtr& result, quint64 generation) {
  doc_.setResult(result);
  run_generation_ = generation;
  const auto log = logOf(doc_.result());
  for (FigureWidget* f : figures_) {
    f->setPlant(doc_.result()->scenario.plant, doc_.result()->scenario.robot);
    f->setRun(log);
  }
  robot_->setRun(log, doc_.result()->scenario.robot, doc_.result()->summary.status == RunStatus::Ok);
  std::vector<QPointF> beyond;
  for (const auto& [x, y] : doc_.result()->reference_beyond_drive) beyond.emplace_back(x, y);
  path_editor_->setFlagged(beyond);
  // The cursors follow the robot view to the new run's sample (a diverged run's last one), and
  // back to the chosen time with the next run that reaches it.
  if (figures_.front()->timeCursor()) moveTimeCursors();
  gains_->showScores(doc_.result().get(), doc_.baseline().get());
  if (const auto& u = doc_.result()->scenario.uncertainty) {
    // The population follows on the worker; the band on screen stays until the new one is drawn.
    gains_->showPopulation(nullptr, true);
    uncertainty_->showStatus(QString("simulating %1 sampled robots …").arg(u->samples));
  } else {
    gains_->showPopulation(nullptr, false);
    uncertainty_->showStatus({});
    uncertainty_->showDistribution(nullptr);
    band_ = nullptr;
    for (FigureWidget* f : figures_)
      if (f->hasUncertainty()) f->setUncertainty(nullptr);
  }
  ++runs_shown_;
  const RunVerdict verdict = runVerdict(*doc_.result());
  verdict_->setText(verdict.html);
  verdict_->setToolTip(verdict.tooltip);
  statusBar()->showMessage(verdict.status_line);
  Q_EMIT runShown(generation);
}

void MainWindow::onBandFinished(const MonteCarloPtr& result, quint64 generation) {
  band_ = result;
  band_generation_ = generation;
  for (FigureWidget* f : figures_) f->setUncertainty(result);
  uncertainty_->showDistribution(result.get());
  gains_->showPopulation(result.get(), false);
  QString text = QString("%1 sampled robots: %2 diverged (%3 %)")
                     .arg(result->size())
                     .arg(result->diverged)
                     .arg(100.0 * result->divergenceRate(), 0, 'f', 1);
  if (result->mse_theta)
    text += QString(" · MSE θ median %1, p95 %2")
                .arg(QString::fromStdString(formatScientific(result->mse_theta->median)),
                     QString::fromStdString(formatScientific(result->mse_theta->p95)));
  uncertainty_->showStatus(text);
  ++bands_shown_;
  Q_EMIT bandShown(generation);
}

void MainWindow::showScenario(const Scenario& scenario, const std::string& case_name) {
  doc_.load(scenario, case_name);  // a new document: a new history
  showEdited();
  updateTitle();
  requestRun();
}

bool MainWindow::loadCase(const std::string& name) {
  const Scenario* scenario = doc_.builtin(name);
  if (scenario == nullptr) {
    showError(QString::fromStdString("no built-in case named '" + name + "'"));
    return false;
  }
  if (!confirmReplace()) return false;
  if (doc_.baseline()) unpinBaseline();  // another case's baseline would compare nothing
  doc_.forgetPath();
  showScenario(*scenario, name);
  markModified();
  return true;
}

void MainWindow::pinBaseline() {
  if (!doc_.result()) return;
  doc_.setBaseline(doc_.result());
  for (FigureWidget* f : figures_) f->setBaseline(logOf(doc_.baseline()));
  gains_->showScores(doc_.result().get(), doc_.baseline().get());
  markModified();
  statusBar()->showMessage("pinned this run as the baseline: it stays drawn faintly in every plot");
}

void MainWindow::unpinBaseline() {
  doc_.setBaseline(nullptr);
  for (FigureWidget* f : figures_) f->setBaseline(nullptr);
  gains_->showScores(doc_.result().get(), nullptr);
  markModified();
}

bool MainWindow::startPso() {
  if (runs_->tuning()) return false;
  TuningJob job;
  job.request = pso_->request();
  job.scenarios = doc_.tuningScenarios(job.request);
  const QString method = QString::fromStdString(methodText(job.request));
  try {
    runs_->startTuning(std::move(job));  // refused here, the last run's results stay on screen
  } catch (const std::invalid_argument& e) {
    showError(QString("Tuning: ") + e.what());
    return false;
  }
  tuning_throttle_->reset();
  pso_->setRunning(true);
  pso_dock_->raise();
  statusBar()->showMessage(method + " running… (Shift+F5 stops it with the best so far)");
  return true;
}

void MainWindow::moveTimeCursors() {
  // The chosen time goes along only when the run ends before it: between two samples the
  // cursor is simply at the sample shown.
  const std::optional<double> kept = robot_->endsBeforeChosenTime() ? std::optional<double>(robot_->chosenTime()) : std::nullopt;
  for (FigureWidget* f : figures_) f->setTimeCursor(robot_->time(), kept);
}

void MainWindow::stopPso() {
  if (!runs_->tuning()) return;
  runs_->stopTuning();
  statusBar()->showMessage("stopping the tuning…");
}

void MainWindow::drawTuning() {
  pso_->showSnapshot(runs_->tuner()->snapshot());
  ++tuning_draws_;
}

void MainWindow::onTuningFinished(const TuningRecordPtr& record) {
  tuning_throttle_->flush();
  doc_.setTuning(record);
  pso_->showFinished(*record);
  statusBar()->showMessage(pso_->statusText() + " · Apply (Ctrl+Return) puts the best gains on the sliders");
  Q_EMIT psoFinished();
}

void MainWindow::applyBest() {
  if (!doc_.tuning() || doc_.tuning()->result.history.empty()) return;
  const ControllerParams best = doc_.tuning()->best;
  gains_->setParams(best);
  doc_.edits().setTunable(best, "Apply best gains");
}

void MainWindow::resetGains() {
  const ControllerParams loaded = doc_.edits().loaded().params();
  gains_->setParams(loaded);
  doc_.edits().setTunable(loaded, "Reset gains");
}

Session MainWindow::currentSession() const {
  Session session = doc_.session(pso_->request(), pso_->cloudAxes());
  session.gain_sets = gain_sets_->sets();
  return session;
}

void MainWindow::storeGainSet() {
  GainSet set;
  set.controller = doc_.edits().scenario().controllerName();
  set.params = doc_.edits().scenario().params();
  if (doc_.result() && doc_.result()->summary.status == RunStatus::Ok)
    set.note = "stored from " + doc_.result()->scenario.name + ": ITAE " + formatSignificant(doc_.result()->summary.metrics.itae);
  if (gain_sets_->store(std::move(set))) statusBar()->showMessage("stored the gains as '" + QString::fromStdString(gain_sets_->sets().back().name) + "'");
}

void MainWindow::applyGainSet(int index) {
  if (index < 0 || index >= static_cast<int>(gain_sets_->sets().size())) return;
  const GainSet set = gain_sets_->sets()[static_cast<std::size_t>(index)];
  // The set's controller and gains in one edit (one undo step).
  const std::shared_ptr<const ControllerType> controller = registry_.controller(set.controller);
  {
    const QSignalBlocker block(scenario_->controllerBox());
    scenario_->controllerBox()->setCurrentText(QString::fromStdString(set.controller));
  }
  gains_->setController(*controller);
  pso_->setContext(*controller, doc_.edits().caseName());
  gains_->setParams(set.params);
  doc_.edits().setControllerAndGains(controller, set.params, "Apply gain set '" + set.name + "'");
  statusBar()->showMessage("applied the gain set '" + QString::fromStdString(set.name) + "'");
}

void MainWindow::showEdited() {
  // The panels show the case without sending edits back; what Reset gains returns to stays.
  const Scenario& s = doc_.edits().scenario();
  const std::string& case_name = doc_.edits().caseName();
  scenario_->setScenario(s, case_name);
  plant_->setPlant(s.plant, s.robot);
  uncertainty_->setScenario(s);
  uncertainty_->showError({});
  uncertainty_pending_ = false;  // the panel shows the case's
  gains_->setParams(s.params());
  gains_->setController(*s.controller);
  pso_->setContext(*s.controller, case_name);
  showPath(s);
}

void MainWindow::showPath(const Scenario& s) {
  const TrajectoryType& type = *s.trajectory.type;
  if (type.points == PathPoints::Waypoints)
    path_editor_->setPath(s.trajectory.points, type.closed, type.min_points);
  else
    path_editor_->setPath({}, false, 0);
  showWaypointBounds();
  scenario_->setPathSummary(pathSummary(s));
}

void MainWindow::showWaypointBounds() {
  QRectF bounds;  // null: no waypoints
  if (!path_editor_->points().empty()) {
    const auto [xmin, xmax] = std::minmax_element(path_editor_->points().begin(), path_editor_->points().end(),
                                                  [](const PathPoint& a, const PathPoint& b) { return a.x < b.x; });
    const auto [ymin, ymax] = std::minmax_element(path_editor_->points().begin(), path_editor_->points().end(),
                                                  [](const PathPoint& a, const PathPoint& b) { return a.y < b.y; });
    bounds = QRectF(QPointF(xmin->x, ymin->y), QPointF(xmax->x, ymax->y));
  }
  trajectory_figure_->setExtraBounds(bounds);
}

bool MainWindow::undo() { return doc_.edits().undo(); }

bool MainWindow::redo() { return doc_.edits().redo(); }

void MainWindow::resetZoom() {
  for (FigureWidget* f : figures_) f->resetZoom();
}

void MainWindow::showModified() { setWindowModified(doc_.modified()); }

void MainWindow::bringDock(QDockWidget* dock) {
  const bool in_front = !dock->isHidden() && !dock->visibleRegion().isEmpty();
  if (in_front) {
    dock->hide();
    return;
  }
  dock->show();
  dock->raise();
  // The focus into it, for the keyboard: its first widget that takes it.
  for (QWidget* w : dock->widget()->findChildren<QWidget*>())
    if ((w->focusPolicy() & Qt::TabFocus) && w->isVisibleTo(dock) && w->isEnabled()) {
      w->setFocus(Qt::ShortcutFocusReason);
      break;
    }
}

void MainWindow::updateTitle() {
  // Which file Ctrl+S writes, always: the session's, or none yet.
  const QString file = doc_.path().isEmpty() ? QString("unsaved session") : QFileInfo(doc_.path()).fileName();
  setWindowTitle("WMR Tuner — " + doc_.edits().title() + " — " + file + "[*]");
}

void MainWindow::markEdited() {
  doc_.markEdited();
  showModified();
}

void MainWindow::markModified() {
  doc_.markModified();
  showModified();
}

void MainWindow::fitDocks(bool always) {
  // The side columns' widths for this window: a share of it, within bounds, so that a laptop's
  // plots keep their room and a large screen's panels are not squeezed.
  const int w = width();
  const int left = std::clamp(w * 22 / 100, 300, 380), right = std::clamp(w * 27 / 100, 340, 460);
  QList<QDockWidget*> docks;
  QList<int> widths;
  for (const auto& [dock, target] : {std::pair{gains_dock_, left}, std::pair{robot_dock_, right}})
    if (dock->isVisible() && !dock->isFloating() && (always || dock->width() < target)) {
      docks << dock;
      widths << target;
    }
  if (!docks.isEmpty()) resizeDocks(docks, widths, Qt::Horizontal);
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  // A window that grows gives its narrowed side columns their width back (after the layout).
  if (event->oldSize().isValid() && event->size().width() > event->oldSize().width())
    QTimer::singleShot(0, this, [this] { fitDocks(false); });
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (doc_.modified() && !settleUnsaved("The session has changes that are not saved. Save them before closing?"))
    return event->ignore();
  runs_->stopTuning();
  robot_->setPlaying(false);
  recovery_timer_->stop();
  recovery_->remove();  // a clean exit: nothing to recover
  QSettings settings;
  // The window's own rectangle, not saveGeometry()'s frame: restoring a frame's geometry under a
  // window manager that adds the frame again moved the window 20 px down at each restart.
  settings.setValue("window/rect", normalGeometry());
  settings.setValue("window/maximized", isMaximized());
  settings.remove("window/geometry");  // an older window's
  settings.setValue("window/state", saveState());
  event->accept();
}

void MainWindow::restoreWindowRect(const QSettings& settings) {
  QRect rect = settings.value("window/rect").toRect();
  if (!rect.isValid()) return;  // the first start: the size set above
  // Within the screen it was on, or the primary one if that is gone (a 1600 × 1000 window saved
  // on a large screen opened off a laptop's 1366 × 768).
  const QScreen* screen = QGuiApplication::screenAt(rect.center());
  if (!screen) screen = QGuiApplication::primaryScreen();
  if (screen) {
    const QRect free = screen->availableGeometry();
    rect.setSize(rect.size().boundedTo(free.size()).expandedTo(minimumSizeHint().boundedTo(free.size())));
    // (A window whose least size is larger than the screen starts at its corner.)
    rect.moveLeft(std::max(free.left(), std::min(rect.left(), free.right() + 1 - rect.width())));
    rect.moveTop(std::max(free.top(), std::min(rect.top(), free.bottom() + 1 - rect.height())));
  }
  setGeometry(rect);
  if (settings.value("window/maximized").toBool()) setWindowState(windowState() | Qt::WindowMaximized);
}

}  // namespace wmr::ui
