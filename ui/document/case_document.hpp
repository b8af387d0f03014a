#pragma once
// The case being edited: the one Scenario the window's panels show and change (robot, reference,
// start, timing, controller and gains, plant, uncertainty, a user path's points), what it was
// when loaded (what Reset gains returns to), and its undo history. The panels send typed edits
// here; the window runs what this holds, saves it and writes it to the recovery file. Nothing
// here knows a widget, so a test drives it without a window (tests/ui/document).
//
// Every edit is one undo step (EditHistory: a slider drag or a run of arrow-key steps on the same
// setting merges into one). Values are taken as typed, valid or not: Scenario::validate() judges
// the case before a run (RunCoordinator), so that a box being typed in never loses what it shows.
// What is refused on the way in, with std::invalid_argument and nothing changed: an uncertainty
// that is not valid or names a number the case lacks, a number by key (setParameter) the case
// lacks or outside its range, a path no spline follows (its points go back to the last step's). An edit elsewhere
// can still leave the uncertainty naming a number the case no longer has (friction switched off
// under a friction draw): the case is kept as edited, and the run refuses it, naming the key. An
// edit sent while an undo or redo puts its state on the panels is that state's echo, and ignored.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <QObject>
#include <QString>

#include "document/edit_history.hpp"
#include "scenario/scenario.hpp"

class QUndoStack;

namespace wmr {
struct ScenarioParameter;
}

namespace wmr::ui {

class CaseDocument : public QObject {
  Q_OBJECT

 public:
  explicit CaseDocument(QObject* parent = nullptr);
  ~CaseDocument() override;

  /// A case replaces the one being edited: what is edited and what Reset gains returns to, and a
  /// new history with no entries. case_name: the built-in case, or empty for a file's.
  void load(const Scenario& scenario, std::string case_name);
  /// The case as edited: the one scenario a run, a session file and the recovery file take.
  const Scenario& scenario() const { return edited_; }
  /// As loaded.
  const Scenario& loaded() const { return loaded_; }
  const std::string& caseName() const { return case_name_; }
  /// "circle-1" or "file: NAME", for the title.
  QString title() const;

  // The edits. `action` names an edit of several settings at once ("Reset gains"); without one
  // the history's entry is told by the keys that changed ("k1 0.3 → 0.6"). Each says changed().

  /// The gains (and λ, μ): the case's own settings (a FOPID's memory) stay.
  void setTunable(const ControllerParams& params, const std::string& action = {});
  /// Another controller with these gains, in one step (a gain set applied).
  void setControllerAndGains(std::shared_ptr<const ControllerType> controller, const ControllerParams& params,
                             const std::string& action = {});
  void setPlant(const PlantSettings& plant, const std::string& action = {});
  /// Throws std::invalid_argument (and changes nothing) for an uncertainty that is not valid or
  /// names a number this case lacks.
  void setUncertainty(std::optional<UncertaintySettings> uncertainty, const std::string& action = {});
  /// One number by its key path (scenario/parameter_paths.hpp), as typed. Throws
  /// std::invalid_argument naming the key for a key the case lacks or a value outside the
  /// number's range, and changes nothing.
  void setParameter(std::string_view key, double value, const std::string& action = {});
  /// A box's number by its key path, as typed: taken whatever its value, for the run to judge
  /// (Scenario::validate() names the key), so that the box keeps what it shows. False, and nothing
  /// changed, where the case lacks the key (a part that is off, a field of another reference type).
  bool setNumber(std::string_view key, double value, const std::string& action = {});
  /// A user path's points. While a drag goes on (`finished` false) the case takes each move and
  /// the history waits; once finished the edit is one step, if a spline can follow the points: if
  /// not, the points go back to where they were before the drag and std::invalid_argument says
  /// why. Returns the reference made from the points once finished (fitted once, for the caller's
  /// summary and the run), else null.
  std::shared_ptr<const Trajectory> setPoints(std::vector<PathPoint> points, const std::string& action, bool finished);
  /// Any other change of the case (a panel's form): `change` edits it in place.
  void edit(const std::function<void(Scenario&)>& change, const std::string& action = {});

  /// The undo history, for the Edit menu and the History dock.
  QUndoStack* undoStack() const;
  /// Undoes / redoes one step; false if there is none. The state undone to says restored().
  bool undo();
  bool redo();

 Q_SIGNALS:
  /// An edit changed the case (the panel that sent it shows it already).
  void changed();
  /// An undo or redo put another state on the case: the panels show it.
  void restored();

 private:
  /// After an edit of edited_: records it (a typed edit says what it changed) and says changed().
  void finishEdit(const std::string& action, const EditHistory::Change& change = {});
  /// Sets a parameter the case has; its history entry is told and merged by its key.
  void setPresent(const ScenarioParameter& parameter, double value, const std::string& action);

  Scenario loaded_, edited_;
  std::string case_name_;
  EditHistory* history_;
};

}  // namespace wmr::ui
