// The window's file actions (main_window.hpp): opening and saving scenarios and sessions, a
// recorded path, the exports, the gain set library, the recent files and their folder, the
// questions before unsaved work is replaced, and the recovery file. What each reads, writes or
// decides is the documents' and core's (CaseDocument, SessionDocument, RecoveryFile, scenario_io,
// recordedCase); here are the dialogs, the messages and the order of the steps.

#include "main_window.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>

#include "arena/offscreen_renderer.hpp"
#include "common/demand.hpp"
#include "dialogs/export_dialog.hpp"
#include "io/atomic_file.hpp"
#include "io/gain_sets.hpp"
#include "io/json_reader.hpp"
#include "io/recorded_csv.hpp"
#include "io/scenario_io.hpp"
#include "panels/gain_sets_panel.hpp"
#include "panels/pso_panel.hpp"
#include "plots/figure_widget.hpp"
#include "scenario/recorded_case.hpp"

namespace wmr::ui {

namespace {

constexpr int kMaxRecent = 8;

std::filesystem::path toPath(const QString& path) { return std::filesystem::path(path.toStdString()); }

}  // namespace

bool MainWindow::guarded(const std::function<void()>& action) {
  try {
    action();
    return true;
  } catch (const std::exception& e) {
    showError(QString::fromStdString(failureText(e)));
    return false;
  }
}

void MainWindow::requireRun() const {
  if (!doc_.result()) throw std::runtime_error("nothing to export yet: no run has finished");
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
  if (!guarded([&] { s = loadScenarioFile(toPath(path), registry_); })) return false;
  return openScenario(s, path);
}

bool MainWindow::openScenario(const Scenario& s, const QString& path) {
  if (!confirmReplace()) return false;
  if (doc_.baseline()) unpinBaseline();
  doc_.forgetPath();  // Ctrl+S must not write this case over the session it replaces
  showScenario(s, "");
  markModified();
  addRecent(path);
  statusBar()->showMessage("opened " + path);
  return true;
}

bool MainWindow::openRecordedPath(const QString& path) {
  RecordedCase recorded;
  if (!guarded([&] {
        const std::string name = QFileInfo(path).fileName().toStdString();
        recorded = recordedCase(doc_.edits().scenario(), readRecordedCsv(toPath(path), name), name, registry_);
      }))
    return false;
  const Scenario& s = recorded.scenario;
  QStringList dropped;
  for (const std::string& key : recorded.dropped) dropped << QString::fromStdString(key);
  if (!confirmReplace()) return false;
  if (doc_.baseline()) unpinBaseline();
  doc_.forgetPath();
  showScenario(s, "");
  // Edited, not only modified: the case exists nowhere but here (no file holds it), so loading
  // another asks first.
  markEdited();
  rememberFolder(QFileInfo(path).absolutePath());
  statusBar()->showMessage("opened the recorded path " + path + " (" + QString::number(s.trajectory.points.size()) +
                           " samples, " + QString::number(s.simulation.duration_s, 'g', 6) + " s)" +
                           (dropped.isEmpty() ? QString()
                                              : " · dropped from the uncertainty (no such number on a recorded path, or a "
                                                "start drawn around the old one): " +
                                                    dropped.join(", ")));
  return true;
}

bool MainWindow::saveScenarioFile(const QString& path) {
  if (!guarded([&] {
        const Scenario& s = doc_.edits().scenario();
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
  if (!guarded([&] { session = loadSessionFile(toPath(path), registry_); })) return false;
  return openSession(session, path);
}

void MainWindow::showSession(const Session& session) {
  gain_sets_->setSets(session.gain_sets);
  pso_->setRequest(session.tuning);
  pso_->setCloudAxes(session.cloud);
  showScenario(session.scenario, doc_.builtin(session.scenario.name) ? session.scenario.name : "");
  doc_.setBaseline(nullptr);
  for (FigureWidget* f : figures_) f->setBaseline(nullptr);
  if (session.baseline) {
    runs_->runBaseline(*session.baseline);
  }
}

void MainWindow::holdsSession(const QString& path) {
  doc_.markSaved(path);
  recovery_->remove();  // nothing unsaved: nothing to recover
  showModified();
  updateTitle();
  addRecent(path);
}

bool MainWindow::openSession(const Session& session, const QString& path) {
  if (!confirmReplace()) return false;
  showSession(session);
  holdsSession(path);
  statusBar()->showMessage("opened the session " + path);
  return true;
}

bool MainWindow::saveSessionFile(const QString& path) {
  const Session session = currentSession();
  if (!guarded([&] {
        session.scenario.validate();
        writeFileAtomic(toPath(path), sessionToJson(session).dump(2) + "\n");
      }))
    return false;
  holdsSession(path);
  statusBar()->showMessage("saved the session to " + path);
  return true;
}

bool MainWindow::exportFigures(const QString& dir, const FigureOptions& options, const QString& which) {
  return guarded([&] {
    requireRun();
    if (options.formats.empty()) throw std::invalid_argument("export: choose at least one format");
    std::vector<FigureFile> files;
    {
      OffscreenArena arena(options.render.size.width(), options.render.size.height());
      files = renderCaseFigures(*doc_.result(), options, arena, logOf(doc_.baseline()));
    }
    if (tuningIsOfThisCase()) {
      std::vector<FigureFile> convergence = renderConvergence(*doc_.tuning(), options);
      files.insert(files.end(), convergence.begin(), convergence.end());
    }
    if (const MonteCarloPtr band = currentBand(); band && doc_.result()->scenario.uncertainty) {
      // The population drawn on screen, as the headless --monte-carlo figures draw it.
      const MonteCarloCase mc =
          monteCarloCaseOf(*doc_.result(), logOf(doc_.result()), *band, doc_.result()->scenario.uncertainty->seed);
      std::vector<FigureFile> more = renderMonteCarloFigures(mc, options);
      files.insert(files.end(), more.begin(), more.end());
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
    rememberFolder(QDir(dir).absolutePath());
  });
}

bool MainWindow::exportReport(const QString& path) {
  return guarded([&] {
    writeFileAtomic(toPath(path), reportForExtension({doc_.reportCase()}, version_, path));
    statusBar()->showMessage("wrote the report to " + path);
    rememberFolder(QFileInfo(path).absolutePath());
  });
}

bool MainWindow::exportTimeSeries(const QString& path) {
  return guarded([&] {
    requireRun();
    writeFileAtomic(toPath(path), runCsv(doc_.result()->log, doc_.result()->scenario.plant.any()));
    statusBar()->showMessage("wrote the time series to " + path);
    rememberFolder(QFileInfo(path).absolutePath());
  });
}

bool MainWindow::exportPsoHistory(const QString& path) {
  return guarded([&] {
    if (!doc_.tuning()) throw std::runtime_error("no PSO history yet: run the PSO first (F5)");
    writeFileAtomic(toPath(path), psoHistoryCsv(*doc_.tuning()));
    statusBar()->showMessage("wrote the PSO history to " + path);
    rememberFolder(QFileInfo(path).absolutePath());
  });
}

bool MainWindow::tuningIsOfThisCase() const {
  // A record of another case (line-2, tuned before corridor was loaded) is that case's.
  const TuningRecordPtr& t = doc_.tuning();
  if (!t || !doc_.result()) return false;
  const std::string& name = doc_.result()->scenario.name;
  return std::find(t->scenarios.begin(), t->scenarios.end(), name) != t->scenarios.end();
}

void MainWindow::exportFiguresDialog() {
  ExportFiguresDialog dialog(tuningIsOfThisCase(), this);
  if (last_export_) dialog.setChoice(last_export_->first, last_export_->second);
  const int answer = dialog_hook_ ? dialog_hook_(dialog) : dialog.exec();
  if (answer != QDialog::Accepted) return;
  last_export_.emplace(dialog.figure(), dialog.options());
  const QString dir = QFileDialog::getExistingDirectory(this, "Export the figures into", lastFolder());
  if (!dir.isEmpty()) exportFigures(dir, dialog.options(), dialog.figure());
}

bool MainWindow::importGainSets(const QString& path) {
  GainLibrary sets;
  if (!guarded([&] { sets = loadGainLibraryFile(toPath(path)); })) return false;
  const std::size_t added = gain_sets_->merge(sets);
  rememberFolder(QFileInfo(path).absolutePath());
  statusBar()->showMessage(QString("imported %1 of the %2 gain sets of %3").arg(added).arg(sets.size()).arg(path));
  return true;
}

bool MainWindow::exportGainSets(const QString& path) {
  return guarded([&] {
    writeFileAtomic(toPath(path), gainLibraryText(gain_sets_->sets()));
    statusBar()->showMessage("wrote the gain sets to " + path);
    rememberFolder(QFileInfo(path).absolutePath());
  });
}

void MainWindow::saveScenarioDialog() {
  const QString path = QFileDialog::getSaveFileName(this, "Save the scenario", startIn(QString::fromStdString(doc_.edits().loaded().name + ".json")),
                                                    "Scenario files (*.json)");
  if (!path.isEmpty()) saveScenarioFile(path);
}

bool MainWindow::confirmOverwrite(const QString& path) {
  const std::optional<QString> question = doc_.overwriteQuestion(path, registry_);
  if (!question) return true;
  const QMessageBox::StandardButton answer =
      ask_handler_ ? ask_handler_(*question)
                   : QMessageBox::question(this, "WMR Tuner", *question, QMessageBox::Save | QMessageBox::Cancel, QMessageBox::Cancel);
  return answer == QMessageBox::Save;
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
  rememberFolder(QFileInfo(absolute).absolutePath());
}

QString MainWindow::lastFolder() const {
  const QString folder = QSettings().value("files/last_folder").toString();
  return !folder.isEmpty() && QFileInfo(folder).isDir() ? folder : QDir::currentPath();
}

QString MainWindow::startIn(const QString& name) const { return QDir(lastFolder()).filePath(name); }

void MainWindow::rememberFolder(const QString& folder) { QSettings().setValue("files/last_folder", folder); }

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
    QString path = doc_.path();
    if (path.isEmpty() && !ask_handler_)
      path = QFileDialog::getSaveFileName(this, "Save the session", startIn("session.json"), "Session files (*.json)");
    else if (!path.isEmpty() && !confirmOverwrite(path))
      return false;  // the file holds another case now, and the user keeps it
    return !path.isEmpty() && saveSessionFile(path);
  }
  return true;  // discard
}

bool MainWindow::confirmReplace() {
  return !doc_.edited() || settleUnsaved("The gains or the scenario have changes that are not saved. Save the session before "
                                   "loading another?");
}

void MainWindow::updateRecovery(bool force) {
  if (!doc_.modified()) {
    if (recovery_->exists()) recovery_->remove();
    return;
  }
  if (!doc_.recoveryDue(force, recovery_->exists())) return;
  // Building the session's text is the GUI thread's share (well under a millisecond); the file is
  // written on the recovery file's own thread.
  recovery_->post(currentSession());
  doc_.markRecovered();
}

void MainWindow::saveRecoveryNow() {
  updateRecovery(true);
  recovery_->flush();
}

bool MainWindow::offerRecovery() {
  if (!recovery_->exists()) return false;
  std::string error;
  const std::optional<Session> session = recovery_->load(registry_, &error);
  if (!session) {
    showError(QString::fromStdString("the recovery file of the last session does not read, and is left as it is: " + error));
    return false;
  }
  const QString question = "WMR Tuner did not close properly last time. Restore the unsaved work it left (" +
                           QString::fromStdString(session->scenario.name) + ")?";
  QMessageBox::StandardButton answer = QMessageBox::Discard;
  if (ask_handler_) {
    answer = ask_handler_(question);
  } else {
    QMessageBox box(QMessageBox::Question, "WMR Tuner", question, QMessageBox::Yes | QMessageBox::Discard, this);
    box.button(QMessageBox::Yes)->setText("Restore");
    box.setDefaultButton(QMessageBox::Yes);
    answer = static_cast<QMessageBox::StandardButton>(box.exec());
  }
  if (answer != QMessageBox::Yes && answer != QMessageBox::Save) {
    recovery_->remove();
    statusBar()->showMessage("discarded the unsaved work of the last session");
    return false;
  }
  showSession(*session);
  markEdited();  // restored work is unsaved work: it stays in the recovery file until saved
  statusBar()->showMessage("restored the unsaved work of the last session; save it with Ctrl+S");
  return true;
}

}  // namespace wmr::ui
