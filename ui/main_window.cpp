#include "main_window.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>

#include "arena/offscreen_renderer.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "common/value_check.hpp"
#include "panels/gains_panel.hpp"
#include "panels/pso_panel.hpp"
#include "panels/robot_view.hpp"
#include "panels/scenario_panel.hpp"
#include "plots/figure_widget.hpp"

namespace wmr::ui {

namespace {

constexpr int kDrawIntervalMs = 25;  // the PSO views redraw at most 40 times a second
constexpr int kMaxRecent = 8;

std::vector<std::string> caseNames(const std::vector<Scenario>& builtins) {
  std::vector<std::string> names;
  for (const Scenario& s : builtins) names.push_back(s.name);
  return names;
}

std::shared_ptr<const RunLog> logOf(const CaseRunPtr& result) {
  return result ? std::shared_ptr<const RunLog>(result, &result->log) : nullptr;
}


std::filesystem::path toPath(const QString& path) { return std::filesystem::path(path.toStdString()); }

}  // namespace

MainWindow::MainWindow(std::vector<Scenario> builtins, std::string version, const std::string& first_case, QWidget* parent)
    : QMainWindow(parent), builtins_(std::move(builtins)), version_(std::move(version)) {
  if (builtins_.empty()) throw std::invalid_argument("no built-in scenarios: the six paper cases are needed");
  setObjectName("main-window");
  sim_ = new SimulationWorker(this);
  baseline_sim_ = new SimulationWorker(this);
  tuner_ = new TuningWorker(this);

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
      for (FigureWidget* f : figures_) f->setTimeCursor(robot_->time());
    });
    figures_.push_back(figure);
    grid->addWidget(figure, cell / 2, cell % 2);
    ++cell;
  }
  setCentralWidget(central);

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
      d->setWidget(scroll);
    } else {
      d->setWidget(content);
    }
    addDockWidget(area, d);
    return d;
  };
  scenario_ = new ScenarioPanel(caseNames(builtins_), this);
  gains_ = new GainsPanel(this);
  pso_ = new PsoPanel(caseNames(builtins_), this);
  robot_ = new RobotView(this);
  scenario_dock_ = dock("Scenario", "dock-scenario", scenario_, Qt::LeftDockWidgetArea, true);
  gains_dock_ = dock("Gains", "dock-gains", gains_, Qt::LeftDockWidgetArea, true);
  robot_dock_ = dock("Robot view", "dock-robot", robot_, Qt::RightDockWidgetArea);
  pso_dock_ = dock("PSO", "dock-pso", pso_, Qt::RightDockWidgetArea);
  tabifyDockWidget(scenario_dock_, gains_dock_);
  tabifyDockWidget(robot_dock_, pso_dock_);
  gains_dock_->raise();
  robot_dock_->raise();
  resize(1600, 1000);  // before restoreGeometry; the window manager caps it to the screen

  buildMenus();
  statusBar()->showMessage("ready");

  connect(sim_, &SimulationWorker::finished, this, &MainWindow::onRunFinished);
  connect(sim_, &SimulationWorker::failed, this, [this](const QString& message, quint64) { showError("not simulated: " + message); });
  connect(baseline_sim_, &SimulationWorker::failed, this,
          [this](const QString& message, quint64) { showError("the session's baseline: " + message); });
  connect(baseline_sim_, &SimulationWorker::finished, this, [this](const CaseRunPtr& r, quint64) {
    baseline_ = r;
    for (FigureWidget* f : figures_) f->setBaseline(logOf(baseline_));
    gains_->showScores(result_.get(), baseline_.get());
  });
  connect(scenario_, &ScenarioPanel::edited, this, [this] {
    const std::shared_ptr<const ControllerType> controller = scenario_->controller();
    gains_->setController(*controller);
    pso_->setContext(*controller, case_name_);
    markEdited();
    requestRun();
  });
  connect(scenario_, &ScenarioPanel::caseChosen, this, [this](const QString& name) {
    if (!loadCase(name.toStdString())) scenario_->revertCaseChoice();
  });
  connect(scenario_, &ScenarioPanel::openRequested, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open a scenario", {}, "Scenario files (*.json)");
    if (!path.isEmpty()) openScenarioFile(path);
  });
  connect(scenario_, &ScenarioPanel::saveRequested, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save the scenario", QString::fromStdString(base_.name + ".json"),
                                                      "Scenario files (*.json)");
    if (!path.isEmpty()) saveScenarioFile(path);
  });
  connect(gains_, &GainsPanel::paramsChanged, this, [this] {
    markEdited();
    requestRun();
  });
  connect(gains_, &GainsPanel::resetRequested, this, [this] {
    gains_->setParams(base_.params());
    markEdited();
    requestRun();
  });
  connect(gains_, &GainsPanel::pinRequested, this, &MainWindow::pinBaseline);
  connect(gains_, &GainsPanel::unpinRequested, this, &MainWindow::unpinBaseline);
  connect(pso_, &PsoPanel::startRequested, this, &MainWindow::startPso);
  connect(pso_, &PsoPanel::stopRequested, this, &MainWindow::stopPso);
  connect(pso_, &PsoPanel::applyRequested, this, &MainWindow::applyBest);
  connect(pso_, &PsoPanel::settingsChanged, this, [this] { setModified(true); });
  connect(robot_, &RobotView::timeChanged, this, [this](double t) {
    for (FigureWidget* f : figures_) f->setTimeCursor(t);
  });
  connect(tuner_, &TuningWorker::progress, this, &MainWindow::onTuningProgress);
  connect(tuner_, &TuningWorker::finished, this, &MainWindow::onTuningFinished);
  connect(tuner_, &TuningWorker::failed, this, [this](const QString& message) {
    pso_->showFailure(message);
    showError("PSO: " + message);
  });
  draw_timer_.setSingleShot(true);
  connect(&draw_timer_, &QTimer::timeout, this, &MainWindow::drawTuning);

  const QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  if (!restoreState(settings.value("window/state").toByteArray())) {
    // First start: the plots get the middle; the docks take their widths once the window is laid out.
    QTimer::singleShot(0, this, [this] { resizeDocks({gains_dock_, robot_dock_}, {340, 420}, Qt::Horizontal); });
  }
  if (!loadCase(first_case)) loadCase(builtins_.front().name);
  setModified(false);
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus() {
  const auto action = [this](QMenu* menu, const QString& text, const QKeySequence& keys, auto slot) {
    QAction* a = menu->addAction(text);
    if (!keys.isEmpty()) a->setShortcut(keys);
    connect(a, &QAction::triggered, this, slot);
    return a;
  };
  QMenu* file = menuBar()->addMenu("&File");
  action(file, "&Open scenario or session…", QKeySequence::Open, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open a scenario or a session", {}, "JSON files (*.json)");
    if (!path.isEmpty()) openFile(path);
  });
  recent_menu_ = file->addMenu("Open &recent");
  rebuildRecentMenu();
  action(file, "Save scenario &as…", QKeySequence("Ctrl+Shift+A"), [this] { Q_EMIT scenario_->saveRequested(); });
  file->addSeparator();
  action(file, "&Save session", QKeySequence::Save, [this] {
    QString path = session_path_;
    if (path.isEmpty()) path = QFileDialog::getSaveFileName(this, "Save the session", "session.json", "Session files (*.json)");
    if (!path.isEmpty()) saveSessionFile(path);
  });
  action(file, "Save session as…", QKeySequence::SaveAs, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save the session", session_path_, "Session files (*.json)");
    if (!path.isEmpty()) saveSessionFile(path);
  });
  file->addSeparator();
  action(file, "Export &figures…", QKeySequence("Ctrl+E"), [this] { exportFiguresDialog(); });
  action(file, "Export &report…", QKeySequence("Ctrl+R"), [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export the report", "report.json",
                                                      "JSON (*.json);;Markdown (*.md);;CSV (*.csv)");
    if (!path.isEmpty()) exportReport(path);
  });
  action(file, "Export &time series (CSV)…", QKeySequence("Ctrl+T"), [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export the run's time series",
                                                      QString::fromStdString(base_.name + ".csv"), "CSV (*.csv)");
    if (!path.isEmpty()) exportTimeSeries(path);
  });
  action(file, "Export &PSO history (CSV)…", QKeySequence("Ctrl+H"), [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export the PSO history", "pso.csv", "CSV (*.csv)");
    if (!path.isEmpty()) exportPsoHistory(path);
  });
  file->addSeparator();
  action(file, "&Quit", QKeySequence::Quit, [this] { close(); });

  QMenu* run = menuBar()->addMenu("&Run");
  action(run, "&Pin as baseline", QKeySequence("Ctrl+B"), [this] { pinBaseline(); });
  action(run, "&Unpin baseline", QKeySequence("Ctrl+Shift+B"), [this] { unpinBaseline(); });
  action(run, "&Reset gains", QKeySequence("Ctrl+Shift+R"), [this] { Q_EMIT gains_->resetRequested(); });
  run->addSeparator();
  action(run, "&Start PSO", QKeySequence("F5"), [this] { startPso(); });
  action(run, "S&top PSO", QKeySequence("Shift+F5"), [this] { stopPso(); });
  action(run, "&Apply best gains", QKeySequence("Ctrl+Return"), [this] { applyBest(); });

  QMenu* view = menuBar()->addMenu("&View");
  action(view, "&Reset zoom", QKeySequence("Ctrl+0"), [this] { resetZoom(); });
  action(view, "&Play / pause", QKeySequence("Space"), [this] { robot_->setPlaying(!robot_->isPlaying()); });
  view->addSeparator();
  for (QDockWidget* d : {scenario_dock_, gains_dock_, robot_dock_, pso_dock_}) view->addAction(d->toggleViewAction());

  QMenu* help = menuBar()->addMenu("&Help");
  action(help, "&Mouse and keys", QKeySequence::HelpContents, [this] {
    QMessageBox::information(this, "Mouse and keys",
                             "Plots: wheel zooms; left-drag zooms into a rectangle; right click goes back to the whole "
                             "run; middle-drag or Ctrl+left-drag pans; Shift+click moves the time cursor; a click on a "
                             "legend entry hides or shows its curve; Ctrl+0 resets every plot.\n\n"
                             "Space plays or pauses the robot view; F5 starts the PSO, Shift+F5 stops it; Ctrl+B pins "
                             "the run as a baseline; Ctrl+S saves the session; Ctrl+E exports figures.");
  });
  action(help, "&About WMR Tuner", QKeySequence(), [this] {
    QMessageBox::about(this, "About WMR Tuner",
                       QString("<b>WMR Tuner %1</b><p>Trajectory-tracking control of a differential-drive mobile robot: "
                               "backstepping + PID, gains tuned by Particle Swarm Optimisation.</p>"
                               "<p>Built from the paper <i>Motion Control of Non-Holonomic Wheeled Mobile Robot Based "
                               "on Particle Swarm Optimization Method (PSO)</i>, published online 31 March 2019. "
                               "Equation numbers in the source and the README are the paper's.</p>"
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

Scenario MainWindow::editedScenario() const {
  Scenario s = scenario_->applyTo(base_);
  const ControllerParams p = gains_->params();
  s.gains = p.gains;
  s.fractional.lambda = p.fractional.lambda;
  s.fractional.mu = p.fractional.mu;
  return s;
}

void MainWindow::requestRun() {
  const Scenario s = editedScenario();
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    // Inline, not a dialog: the user is typing; the plots keep the last valid run.
    scenario_->showError(QString::fromStdString(e.what()));
    statusBar()->showMessage(QString("not simulated: ") + e.what());
    return;
  }
  scenario_->showError({});
  sim_->request(s);
}

void MainWindow::onRunFinished(const CaseRunPtr& result, quint64 generation) {
  result_ = result;
  const auto log = logOf(result_);
  for (FigureWidget* f : figures_) f->setRun(log);
  robot_->setRun(log, result_->scenario.robot);
  gains_->showScores(result_.get(), baseline_.get());
  ++runs_shown_;
  const RunSummary& r = result_->summary;
  QString text = QString::fromStdString(result_->scenario.name + " · " + result_->scenario.controllerName()) + " · ";
  if (r.status == RunStatus::Ok)
    text += QString("ok · MSE x %1, y %2, θ %3 · ITAE %4")
                .arg(QString::fromStdString(formatScientific(r.metrics.mse_x)),
                     QString::fromStdString(formatScientific(r.metrics.mse_y)),
                     QString::fromStdString(formatScientific(r.metrics.mse_theta)),
                     QString::fromStdString(formatScientific(r.metrics.itae)));
  else
    text += QString("DIVERGED at t = %1 s: these gains do not track the reference").arg(r.diverged_at_s.value_or(0.0), 0, 'f', 2);
  statusBar()->showMessage(text);
  Q_EMIT runShown(generation);
}

void MainWindow::showScenario(const Scenario& scenario, const std::string& case_name) {
  edited_ = false;
  base_ = scenario;
  case_name_ = case_name;
  scenario_->setScenario(scenario, case_name);
  gains_->setParams(scenario.params());
  gains_->setController(*scenario.controller);
  pso_->setContext(*scenario.controller, case_name);
  updateTitle();
  requestRun();
}

const Scenario* MainWindow::builtin(const std::string& name) const {
  const auto it = std::find_if(builtins_.begin(), builtins_.end(), [&](const Scenario& s) { return s.name == name; });
  return it == builtins_.end() ? nullptr : &*it;
}

bool MainWindow::loadCase(const std::string& name) {
  const Scenario* scenario = builtin(name);
  if (scenario == nullptr) {
    showError(QString::fromStdString("no built-in case named '" + name + "'"));
    return false;
  }
  if (!confirmReplace()) return false;
  showScenario(*scenario, name);
  setModified(true);
  return true;
}

bool MainWindow::guarded(const std::function<void()>& action) {
  try {
    action();
    return true;
  } catch (const std::exception& e) {
    showError(QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::requireRun() const {
  if (!result_) throw std::runtime_error("nothing to export yet: no run has finished");
}

bool MainWindow::openFile(const QString& path) {
  bool session = false;
  if (!guarded([&] {
        const nlohmann::json json = readJsonFile(toPath(path), "session or scenario");
        session = json.is_object() && json.contains("format");
      }))
    return false;
  return session ? openSessionFile(path) : openScenarioFile(path);
}

bool MainWindow::openScenarioFile(const QString& path) {
  Scenario s;
  if (!guarded([&] { s = loadScenarioFile(toPath(path)); })) return false;
  return openScenario(s, path);
}

bool MainWindow::openScenario(const Scenario& s, const QString& path) {
  if (!confirmReplace()) return false;
  showScenario(s, "");
  setModified(true);
  addRecent(path);
  statusBar()->showMessage("opened " + path);
  return true;
}

bool MainWindow::saveScenarioFile(const QString& path) {
  if (!guarded([&] {
        const Scenario s = editedScenario();
        s.validate();
        writeFileAtomic(toPath(path), scenarioToJson(s).dump(2) + "\n");
      }))
    return false;
  addRecent(path);
  statusBar()->showMessage("saved the scenario to " + path);
  return true;
}

bool MainWindow::openSessionFile(const QString& path) {
  Session session;
  if (!guarded([&] { session = loadSessionFile(toPath(path)); })) return false;
  return openSession(session, path);
}

bool MainWindow::openSession(const Session& session, const QString& path) {
  if (!confirmReplace()) return false;
  pso_->setRequest(session.tuning);
  pso_->setCloudAxes(session.cloud);
  showScenario(session.scenario, builtin(session.scenario.name) ? session.scenario.name : "");
  baseline_.reset();
  for (FigureWidget* f : figures_) f->setBaseline(nullptr);
  if (session.baseline) baseline_sim_->request(*session.baseline);
  session_path_ = path;
  addRecent(path);
  setModified(false);
  statusBar()->showMessage("opened the session " + path);
  return true;
}

bool MainWindow::saveSessionFile(const QString& path) {
  Session session;
  session.scenario = editedScenario();
  if (baseline_) session.baseline = baseline_->scenario;
  session.tuning = pso_->request();
  session.cloud = pso_->cloudAxes();
  if (!guarded([&] {
        session.scenario.validate();
        writeFileAtomic(toPath(path), sessionToJson(session).dump(2) + "\n");
      }))
    return false;
  session_path_ = path;
  addRecent(path);
  edited_ = false;
  setModified(false);
  statusBar()->showMessage("saved the session to " + path);
  return true;
}

CaseResult MainWindow::reportCase() const {
  CaseResult c = *result_;
  if (tuning_ && c.scenario.params() == tuning_->best) c.tuning = tuning_;
  return c;
}

bool MainWindow::exportFigures(const QString& dir, const FigureOptions& options, const QString& which) {
  return guarded([&] {
    requireRun();
    if (options.formats.empty()) throw std::invalid_argument("export: choose at least one format");
    std::vector<FigureFile> files;
    {
      OffscreenArena arena(options.render.size.width(), options.render.size.height());
      files = renderCaseFigures(*result_, options, arena, logOf(baseline_));
    }
    if (tuning_) {
      std::vector<FigureFile> convergence = renderConvergence(*tuning_, options);
      files.insert(files.end(), convergence.begin(), convergence.end());
    }
    if (which != "all") {
      const std::string figure = which.toStdString();
      std::erase_if(files, [&](const FigureFile& f) { return f.figure != figure; });
      if (files.empty()) throw std::invalid_argument("export: no figure '" + which.toStdString() + "' (nothing to draw)");
    }
    const std::filesystem::path folder = toPath(dir);
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) throw std::runtime_error(folder.string() + ": not a folder");
    for (const FigureFile& f : files) writeFileAtomic(folder / f.name, f.bytes.toStdString());
    statusBar()->showMessage(QString("wrote %1 figure files to %2").arg(files.size()).arg(dir));
  });
}

bool MainWindow::exportReport(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  return guarded([&] {
    requireRun();
    const std::vector<CaseResult> cases{reportCase()};
    std::string text;
    if (suffix == "json")
      text = reportJson(cases, version_).dump(2) + "\n";
    else if (suffix == "md")
      text = reportMarkdown(cases, version_, {});
    else if (suffix == "csv")
      text = reportCsv(cases, version_);
    else
      throw std::invalid_argument(path.toStdString() + ": unknown report format '." + suffix.toStdString() +
                                  "' (use .json, .md or .csv)");
    writeFileAtomic(toPath(path), text);
    statusBar()->showMessage("wrote the report to " + path);
  });
}

bool MainWindow::exportTimeSeries(const QString& path) {
  return guarded([&] {
    requireRun();
    writeFileAtomic(toPath(path), runCsv(result_->log));
    statusBar()->showMessage("wrote the time series to " + path);
  });
}

bool MainWindow::exportPsoHistory(const QString& path) {
  return guarded([&] {
    if (!tuning_) throw std::runtime_error("no PSO history yet: run the PSO first (F5)");
    writeFileAtomic(toPath(path), psoHistoryCsv(*tuning_));
    statusBar()->showMessage("wrote the PSO history to " + path);
  });
}

void MainWindow::exportFiguresDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle("Export figures");
  auto* form = new QFormLayout(&dialog);
  auto* which = new QComboBox(&dialog);
  which->addItem("all", "all");
  for (const FigureSpec& spec : runFigures()) which->addItem(spec.title, QString::fromStdString(spec.id));
  which->addItem("Robot view", "robot");
  if (tuning_) which->addItem("PSO convergence", "convergence");
  auto* png = new QCheckBox("PNG", &dialog);
  auto* svg = new QCheckBox("SVG", &dialog);
  auto* pdf = new QCheckBox("PDF", &dialog);
  png->setChecked(true);
  auto* formats = new QHBoxLayout();
  for (QCheckBox* c : {png, svg, pdf}) formats->addWidget(c);
  const auto box = [&dialog](int lo, int hi, int value, const QString& suffix) {
    auto* b = new QSpinBox(&dialog);
    b->setRange(lo, hi);
    b->setValue(value);
    b->setSuffix(suffix);
    return b;
  };
  auto* width = box(100, 10000, 1200, " px");
  auto* height = box(100, 10000, 800, " px");
  auto* dpi = box(50, 1200, 150, " dpi");
  form->addRow("figure", which);
  form->addRow("formats", formats);
  form->addRow("width", width);
  form->addRow("height", height);
  form->addRow("resolution", dpi);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;
  const QString dir = QFileDialog::getExistingDirectory(this, "Export the figures into");
  if (dir.isEmpty()) return;
  FigureOptions options;
  options.formats.clear();
  if (png->isChecked()) options.formats.push_back(ImageFormat::Png);
  if (svg->isChecked()) options.formats.push_back(ImageFormat::Svg);
  if (pdf->isChecked()) options.formats.push_back(ImageFormat::Pdf);
  options.render.size = QSize(width->value(), height->value());
  options.render.dpi = dpi->value();
  exportFigures(dir, options, which->currentData().toString());
}

void MainWindow::pinBaseline() {
  if (!result_) return;
  baseline_ = result_;
  for (FigureWidget* f : figures_) f->setBaseline(logOf(baseline_));
  gains_->showScores(result_.get(), baseline_.get());
  setModified(true);
  statusBar()->showMessage("pinned this run as the baseline: it stays drawn faintly in every plot");
}

void MainWindow::unpinBaseline() {
  baseline_.reset();
  for (FigureWidget* f : figures_) f->setBaseline(nullptr);
  gains_->showScores(result_.get(), nullptr);
  setModified(true);
}

bool MainWindow::startPso() {
  if (tuner_->isRunning()) return false;
  TuningJob job;
  job.request = pso_->request();
  try {
    Scenario current = editedScenario();
    current.validate();
    job.scenarios.push_back(current);
    for (const std::string& name : job.request.joint_with) {
      const Scenario* joint = builtin(name);
      if (joint == nullptr || name == current.name) continue;
      Scenario other = *joint;
      other.controller = current.controller;
      other.gains = current.gains;
      other.fractional = current.fractional;
      job.scenarios.push_back(other);
    }
    job.request.tuning.validate();
  } catch (const std::invalid_argument& e) {
    showError(QString("PSO: ") + e.what());
    return false;
  }
  pso_->setRunning(true);
  pso_dock_->raise();
  last_draw_.invalidate();
  tuner_->start(std::move(job));
  statusBar()->showMessage("PSO running… (Shift+F5 stops it with the best so far)");
  return true;
}

void MainWindow::stopPso() {
  if (!tuner_->isRunning()) return;
  tuner_->stop();
  statusBar()->showMessage("stopping the PSO…");
}

void MainWindow::onTuningProgress() {
  if (draw_timer_.isActive()) return;  // a draw is due; it takes the newest snapshot
  const qint64 since = last_draw_.isValid() ? last_draw_.elapsed() : kDrawIntervalMs;
  if (since >= kDrawIntervalMs)
    drawTuning();
  else
    draw_timer_.start(static_cast<int>(kDrawIntervalMs - since));
}

void MainWindow::drawTuning() {
  last_draw_.start();
  pso_->showSnapshot(tuner_->snapshot());
  ++tuning_draws_;
}

void MainWindow::onTuningFinished(const TuningRecordPtr& record) {
  draw_timer_.stop();
  drawTuning();
  tuning_ = record;
  pso_->showFinished(*record);
  statusBar()->showMessage(pso_->statusLabel()->text() + " · Apply (Ctrl+Return) puts the best gains on the sliders");
  Q_EMIT psoFinished();
}

void MainWindow::applyBest() {
  if (!tuning_ || tuning_->result.history.empty()) return;
  ControllerParams best = tuning_->best;
  gains_->setParams(best);
  markEdited();
  requestRun();
}

void MainWindow::resetZoom() {
  for (FigureWidget* f : figures_) f->resetZoom();
}

void MainWindow::setModified(bool modified) {
  modified_ = modified;
  setWindowModified(modified);
}

void MainWindow::updateTitle() {
  const QString what = case_name_.empty() ? "file: " + QString::fromStdString(base_.name) : QString::fromStdString(case_name_);
  setWindowTitle("WMR Tuner — " + what + "[*]");
}

QStringList MainWindow::recentFiles() const { return QSettings().value("recent_files").toStringList(); }

void MainWindow::addRecent(const QString& path) {
  QStringList files = recentFiles();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxRecent) files.removeLast();
  QSettings().setValue("recent_files", files);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  if (!recent_menu_) return;
  recent_menu_->clear();
  const QStringList files = recentFiles();
  for (const QString& f : files) {
    QAction* a = recent_menu_->addAction(f);
    connect(a, &QAction::triggered, this, [this, f] { openFile(f); });
  }
  recent_menu_->setEnabled(!files.isEmpty());
}

bool MainWindow::settleUnsaved(const QString& question) {
  const QMessageBox::StandardButton answer =
      ask_handler_ ? ask_handler_(question)
                   : QMessageBox::question(this, "WMR Tuner", question,
                                           QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    QString path = session_path_;
    if (path.isEmpty() && !ask_handler_)
      path = QFileDialog::getSaveFileName(this, "Save the session", "session.json", "Session files (*.json)");
    return !path.isEmpty() && saveSessionFile(path);
  }
  return true;  // discard
}

bool MainWindow::confirmReplace() {
  return !edited_ || settleUnsaved("The gains or the scenario have changes that are not saved. Save the session before "
                                   "loading another?");
}

void MainWindow::markEdited() {
  edited_ = true;
  setModified(true);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (modified_ && !settleUnsaved("The session has changes that are not saved. Save them before closing?"))
    return event->ignore();
  tuner_->stop();
  robot_->setPlaying(false);
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  event->accept();
}

}  // namespace wmr::ui
