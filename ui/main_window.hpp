#pragma once
// The desktop window: layout and actions only. The case being edited is the document's
// (CaseDocument: the panels show it and send it their edits, each an undo step); every simulation
// and tuning is the RunCoordinator's, on its workers; this class wires the panels to them. The
// file actions are public methods (the menus add the dialogs), so that tests drive them without
// dialogs; they are in main_window_files.cpp, the layout and the wiring in main_window.cpp.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QMainWindow>
#include <QMessageBox>

#include "document/recovery_file.hpp"
#include "document/session_document.hpp"
#include "plots/figure_set.hpp"
#include "workers/draw_throttle.hpp"
#include "workers/run_coordinator.hpp"

class QDockWidget;
class QMenu;

class QLabel;
class QSettings;
class QProgressBar;
class QPushButton;
class QTimer;

namespace wmr::ui {

class ExportFiguresDialog;

class FigureWidget;
class GainsPanel;
class PlantPanel;
class UncertaintyPanel;
class PsoPanel;
class RobotView;
class ScenarioPanel;
class ShortcutRouter;
class WheelGuard;
class CasesPanel;
class GainSetsPanel;
class PathEditor;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// builtins: the six paper cases (their order is the menu's); the window opens with
  /// `first_case` loaded and simulated.
  /// registry: the controllers and path types the window offers and reads files with (app/ passes
  /// the built-in one; ui/ never reaches for a global registry).
  MainWindow(std::vector<Scenario> builtins, std::string version, const Registry& registry,
             const std::string& first_case = "circle-1", QWidget* parent = nullptr);
  ~MainWindow() override;

  // The actions. Each shows its own error (message box) and returns false on failure, keeping
  // the state it had.
  bool loadCase(const std::string& name);
  /// A scenario or a session file, told apart by the session's "format" key.
  bool openFile(const QString& path);
  bool openScenarioFile(const QString& path);
  bool saveScenarioFile(const QString& path);
  bool openSessionFile(const QString& path);
  /// What the two above do once the file is read (path: for the recent files and the title).
  bool openScenario(const Scenario& scenario, const QString& path);
  /// A logged run's CSV (core/io/recorded_csv.hpp) as the reference: the scenario on screen with
  /// a `recorded` trajectory of its samples (its smoothing kept if it was one already), the run as
  /// long as the recording, the robot at rest where the reference starts, facing along it; named
  /// after the file, with no paper MSE.
  bool openRecordedPath(const QString& path);
  bool openSession(const Session& session, const QString& path);
  bool saveSessionFile(const QString& path);
  /// which: "all" or one figure id (trajectory … lyapunov, robot, convergence).
  bool exportFigures(const QString& dir, const FigureOptions& options, const QString& which = "all");
  /// By the extension: .json, .md or .csv.
  bool exportReport(const QString& path);
  bool exportTimeSeries(const QString& path);
  bool exportPsoHistory(const QString& path);
  void pinBaseline();
  void unpinBaseline();
  bool startPso();
  void stopPso();
  /// Every plot's time cursor at the robot view's sample, with the time the user chose.
  void moveTimeCursors();
  void applyBest();
  void resetZoom();
  /// Back to the gains of the scenario as loaded.
  void resetGains();
  /// Undoes / redoes the last edit of the gains or the settings (Edit menu); false if none.
  bool undo();
  bool redo();
  /// Named gain sets (the Gains dock): the gains on the sliders stored under the name typed; a
  /// set put on the sliders with its controller; a library file imported or exported.
  void storeGainSet();
  void applyGainSet(int index);
  bool importGainSets(const QString& path);
  bool exportGainSets(const QString& path);
  GainSetsPanel* gainSetsPanel() const { return gain_sets_; }
  /// The case being edited, its edits and their undo history.
  const CaseDocument& caseDocument() const { return doc_.edits(); }

  // State, for tests and benchmarks.
  CaseRunPtr currentResult() const { return doc_.result(); }
  CaseRunPtr baselineResult() const { return doc_.baseline(); }
  TuningRecordPtr tuningRecord() const { return doc_.tuning(); }
  const SessionDocument& document() const { return doc_; }
  /// The case as edited (not validated): the document's.
  const Scenario& editedScenario() const { return doc_.edits().scenario(); }
  bool isModified() const { return doc_.modified(); }
  std::size_t runsShown() const { return runs_shown_; }
  /// Populations drawn as bands (the Uncertainty panel on).
  std::size_t bandsShown() const { return bands_shown_; }
  /// The population drawn as bands, when it is the current run's (else null).
  MonteCarloPtr currentBand() const { return band_generation_ == run_generation_ ? band_ : nullptr; }
  std::size_t tuningDraws() const { return tuning_draws_; }
  GainsPanel* gainsPanel() const { return gains_; }
  ScenarioPanel* scenarioPanel() const { return scenario_; }
  PlantPanel* plantPanel() const { return plant_; }
  UncertaintyPanel* uncertaintyPanel() const { return uncertainty_; }
  PsoPanel* psoPanel() const { return pso_; }
  RobotView* robotView() const { return robot_; }
  CasesPanel* casesPanel() const { return cases_; }
  /// The status bar's lasting word on the run on screen: its status, the drives' saturation and
  /// the peaks, each in the colour of its weight (runRemarks).
  QLabel* verdictLabel() const { return verdict_; }
  /// Shown while a run has lasted more than half a second: its progress, and a way to stop it.
  QProgressBar* runProgress() const { return run_progress_; }
  QPushButton* stopRunButton() const { return stop_run_; }
  const std::vector<FigureWidget*>& figures() const { return figures_; }
  PathEditor* pathEditor() const { return path_editor_; }
  const RunCoordinator& runs() const { return *runs_; }
  SimulationWorker* simulationWorker() const { return runs_->caseWorker(); }
  TuningWorker* tuningWorker() const { return runs_->tuner(); }
  QStringList recentFiles() const;

  /// After a crash or a kill: if the last run left a recovery file, asks Restore / Discard and does
  /// it (restored work stays unsaved). Returns true when work was restored.
  bool offerRecovery();
  /// Writes the recovery file now if anything is unsaved (the timer does it every few seconds),
  /// and waits until it is on disk (tests).
  void saveRecoveryNow();
  const RecoveryFile& recoveryFile() const { return *recovery_; }

  /// Replaces the message boxes (tests): errors, and the "save the session?" question on close.
  /// Tests: what runs the export dialog instead of exec() (set its choices, read them, answer).
  void setExportDialogHook(std::function<int(ExportFiguresDialog&)> hook) { dialog_hook_ = std::move(hook); }
  void setDialogHandlers(std::function<void(const QString&)> error,
                         std::function<QMessageBox::StandardButton(const QString&)> ask);

 Q_SIGNALS:
  /// A run is on screen (every plot replotted).
  void runShown(quint64 generation);
  /// The latest run's population has been drawn.
  void bandShown(quint64 generation);
  void psoFinished();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void buildMenus();
  void requestRun();
  /// The side columns (the Gains and the Robot view docks' areas) at their share of the window's
  /// width; only those narrower than it unless `always`.
  void fitDocks(bool always);
  /// The trajectory plot's waypoint handles for this scenario (none for the paper's shapes).
  void showPath(const Scenario& scenario);
  void showWaypointBounds();  ///< the trajectory plot covers every waypoint
  /// Puts the document's case on the panels (an undo or redo): no edit is sent back.
  void showEdited();
  /// The session as it would be saved now (the document's, with the gain sets).
  Session currentSession() const;
  void onRunFinished(const CaseRunPtr& result, quint64 generation);
  void onBandFinished(const MonteCarloPtr& result, quint64 generation);
  void drawTuning();
  void onTuningFinished(const TuningRecordPtr& record);
  void showScenario(const Scenario& scenario, const std::string& case_name);
  /// The window title's "*" from the document.
  void showModified();
  /// The user changed the gains or the scenario: what loading another would lose.
  void markEdited();
  /// Something a session holds changed (PSO settings, baseline).
  void markModified();
  /// The timer's tick: posts the session to the recovery file when it is unsaved and changed
  /// (or always, with `force`), removes the file when nothing is unsaved.
  void updateRecovery(bool force);
  /// The session file `path` holds what is on screen now (opened or saved): nothing is unsaved.
  void holdsSession(const QString& path);
  /// What openSession shows of a session (scenario, gains, PSO settings, baseline).
  void showSession(const Session& session);
  /// Asks Save / Discard / Cancel; true when it may go on (saved, or discarded).
  bool settleUnsaved(const QString& question);
  /// Before a case, scenario or session replaces the one on screen: asks if it has unsaved edits.
  bool confirmReplace();
  void showError(const QString& message);
  /// Runs the action; an exception becomes one message and false, and the state stays.
  bool guarded(const std::function<void()>& action);
  void requireRun() const;  ///< throws "nothing to export yet" before the first run
  void addRecent(const QString& path);  ///< and remembers its folder
  /// The folder the file dialogs start in: the last one a file was opened, saved or exported in
  /// (kept in the settings), else the working folder.
  QString lastFolder() const;
  QString startIn(const QString& name) const;  ///< `name` in lastFolder()
  void rememberFolder(const QString& folder);
  void rebuildRecentMenu();
  void updateTitle();
  /// The tuning record is of the case on screen (or a joint tuning that holds it).
  bool tuningIsOfThisCase() const;
  /// A dock shown and in front of its tabs with the focus in it, or hidden when it was in front.
  void bringDock(QDockWidget* dock);
  /// The window's rectangle of the last session, inside the screen it opens on.
  void restoreWindowRect(const QSettings& settings);
  /// Ctrl+S to the session's file: true when the file holds this case still (or nothing), or the
  /// user says to replace what it holds now.
  bool confirmOverwrite(const QString& path);
  void exportFiguresDialog();
  void saveScenarioDialog();

  const Registry& registry_;
  SessionDocument doc_;
  std::string version_;
  std::size_t runs_shown_ = 0, tuning_draws_ = 0, bands_shown_ = 0;
  MonteCarloPtr band_;                      ///< the population drawn, if any
  bool uncertainty_pending_ = false;  ///< the Uncertainty panel holds what the case refused (said under it)
  /// Puts the Uncertainty panel's uncertainty on the case, or says under it why not; true if taken.
  bool takeUncertainty();
  quint64 band_generation_ = 0, run_generation_ = 0;  ///< whose runs: the band is the run's when equal

  ScenarioPanel* scenario_;
  QLabel* verdict_ = nullptr;
  std::optional<std::pair<QString, FigureOptions>> last_export_;  ///< the export dialog's last choices
  std::function<int(ExportFiguresDialog&)> dialog_hook_;
  QProgressBar* run_progress_ = nullptr;
  QPushButton* stop_run_ = nullptr;
  QTimer* progress_timer_ = nullptr;
  void showRunProgress();
  PlantPanel* plant_;
  UncertaintyPanel* uncertainty_;
  GainsPanel* gains_;
  PsoPanel* pso_;
  RobotView* robot_;
  std::vector<FigureWidget*> figures_;
  PathEditor* path_editor_ = nullptr;  ///< on the trajectory plot
  FigureWidget* trajectory_figure_ = nullptr;
  QDockWidget *scenario_dock_, *gains_dock_, *plant_dock_, *uncertainty_dock_, *pso_dock_, *robot_dock_;
  QMenu* recent_menu_ = nullptr;
  ShortcutRouter* shortcuts_ = nullptr;
  WheelGuard* wheel_guard_ = nullptr;  ///< the scrolling docks' boxes take the wheel only with the focus
  CasesPanel* cases_ = nullptr;           ///< every built-in case with the current gains
  GainSetsPanel* gain_sets_ = nullptr;    ///< the named gain sets, under the gains
  QDockWidget* cases_dock_ = nullptr;
  QDockWidget* history_dock_ = nullptr;   ///< the history's list  ///< the menu commands' keys against a focused box's
  RunCoordinator* runs_;  ///< the workers: the case on screen, the baseline, the All cases view, the tuning
  DrawThrottle* tuning_throttle_ = nullptr;
  std::unique_ptr<RecoveryFile> recovery_;
  QTimer* recovery_timer_ = nullptr;
  std::function<void(const QString&)> error_handler_;
  std::function<QMessageBox::StandardButton(const QString&)> ask_handler_;
};

}  // namespace wmr::ui
