#pragma once
// The Scenario panel: the built-in cases, open/save a scenario file, the controller, the robot's
// parameters, the reference's numbers and the robot's start, and the timing. Each number box is a
// number of the parameter table (scenario/parameter_paths.hpp), by its key: it takes that number's
// range, and an edit sends the key and the value as typed (numberEdited); the run judges the case
// and the panel shows the first error inline, told by the box's label.

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <QString>
#include <QWidget>

#include "scenario/scenario.hpp"

class QComboBox;
class QGroupBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QPushButton;

namespace wmr::ui {

class ScenarioPanel : public QWidget {
  Q_OBJECT

 public:
  /// registry: the controllers the panel offers (the window's, never a global one).
  ScenarioPanel(const std::vector<std::string>& case_names, const Registry& registry, QWidget* parent = nullptr);

  /// Shows the scenario (no edited()). `case_name` selects the built-in entry; empty: a file's.
  void setScenario(const Scenario& scenario, const std::string& case_name);
  /// The scenario with the panel's controller and integrator (its numbers are sent one by one).
  Scenario applyChoicesTo(Scenario scenario) const;
  /// The first problem of the scenario being edited, or empty when it is valid.
  /// Shows a scenario error under the panel; one that starts with a file key this panel has a box
  /// for is told by the box's label ("mass m: … (file key robot.mass_kg)").
  void showError(const QString& message);
  /// Back to the case entry last set (after a choice that was not carried out).
  void revertCaseChoice();
  /// How many points a user path has (the points are the document's, edited on the trajectory plot).
  void setPoints(const std::vector<PathPoint>& points);
  /// A line under the points' count: the path's length and time, and whether the run is shorter.
  void setPathSummary(const QString& text);

  QComboBox* caseBox() const { return case_; }
  QComboBox* controllerBox() const { return controller_; }
  /// The controller chosen in the list (a registry entry).
  std::shared_ptr<const ControllerType> controller() const;
  QDoubleSpinBox* massBox() const { return mass_; }
  QDoubleSpinBox* durationBox() const { return duration_; }
  QDoubleSpinBox* samplePeriodBox() const { return period_; }
  QDoubleSpinBox* stepBox() const { return step_; }
  /// The i-th number of the reference, in its type's field order (circle: centre x, centre y,
  /// radius, period).
  QDoubleSpinBox* referenceBox(std::size_t i) const { return reference_.at(i); }
  std::size_t referenceCount() const { return reference_.size(); }
  QDoubleSpinBox* initialThetaBox() const { return initial_theta_; }
  QLabel* errorLabel() const { return error_; }
  /// The box of the number at a key path ("robot.mass_kg", "trajectory.radius_m"); nullptr if none.
  QDoubleSpinBox* box(const QString& key) const;

 Q_SIGNALS:
  /// The controller or the integrator chosen.
  void edited();
  /// A number box's value, as typed, by its key path.
  void numberEdited(QString key, double value);
  void caseChosen(QString name);
  void openRequested();
  void saveRequested();

 private:
  const Registry& registry_;
  /// A form row whose box sets the number at `key`: errors on that key are told by `label`.
  void addKeyedRow(QFormLayout* form, const QString& label, QDoubleSpinBox* box, const QString& key);

  struct Keyed {
    QString key, label;
    QDoubleSpinBox* box;
    QString tip;  ///< the box's own tooltip, before the key and range are added
  };
  std::vector<Keyed> keyed_;  ///< the fixed rows', then the reference type's
  QComboBox* case_;
  QPushButton* open_;
  QPushButton* save_;
  QComboBox* controller_;
  QDoubleSpinBox *mass_, *inertia_, *half_track_, *wheel_radius_, *com_offset_;
  QDoubleSpinBox *duration_, *period_, *step_;
  /// Rows for the reference type's fields (its field table), rebuilt when the type changes.
  void buildReferenceRows(const TrajectoryType& type);

  QGroupBox* reference_group_;
  QFormLayout* reference_form_;
  std::string reference_type_;                ///< the type the rows were built for
  std::vector<QDoubleSpinBox*> reference_;    ///< one per field of the reference's type
  QLabel* points_label_ = nullptr;            ///< a user path's: how many points, how to edit them
  QLabel* path_summary_ = nullptr;            ///< a user path's length and time
  QDoubleSpinBox *initial_x_, *initial_y_, *initial_theta_;
  QComboBox* integrator_;
  QLabel* description_;
  QLabel* error_;
  Scenario shown_;  ///< as last set: its reference type, for the points' label
  int shown_case_ = 0;
};

}  // namespace wmr::ui
