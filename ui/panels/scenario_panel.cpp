#include "panels/scenario_panel.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <memory>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "common/demand.hpp"
#include "panels/number_box.hpp"
#include "scenario/parameter_paths.hpp"
#include "scenario/registry.hpp"

namespace wmr::ui {

namespace {
/// A box of a number; its range is the parameter table's, set with the scenario (setScenario).
QDoubleSpinBox* numberBox(QWidget* parent, int decimals, const QString& suffix, const QString& tip) {
  auto* box = new NumberBox(parent);
  box->setRange(-DBL_MAX, DBL_MAX);
  setShownDecimals(box, decimals);
  box->setSuffix(suffix);
  box->setKeyboardTracking(false);
  box->setToolTip(tip);
  return box;
}
}  // namespace

ScenarioPanel::ScenarioPanel(const std::vector<std::string>& case_names, const Registry& registry, QWidget* parent)
    : QWidget(parent), registry_(registry) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout();
  case_ = new QComboBox(this);
  for (const std::string& name : case_names) case_->addItem(QString::fromStdString(name));
  case_->setToolTip("The paper's six case studies (section 5)");
  open_ = new QPushButton("Open…", this);
  save_ = new QPushButton("Save as…", this);
  top->addWidget(case_, 1);
  top->addWidget(open_);
  top->addWidget(save_);
  layout->addLayout(top);
  description_ = new QLabel(this);
  description_->setWordWrap(true);
  description_->setStyleSheet("color: grey");
  layout->addWidget(description_);

  auto* form = new QFormLayout();
  controller_ = new QComboBox(this);
  QStringList tips;
  for (const auto& type : registry_.controllers()) {
    controller_->addItem(QString::fromStdString(type->name));
    tips << QString::fromStdString(type->name + ": " + type->description);
  }
  controller_->setToolTip(tips.join("\n"));
  form->addRow("Controller", controller_);
  layout->addLayout(form);

  auto* robot = new QGroupBox("Robot (Table 2)", this);
  auto* robot_form = new QFormLayout(robot);
  mass_ = numberBox(robot, 4, " kg", "m: mass of the robot");
  inertia_ = numberBox(robot, 8, " kg·m²", "I_c: moment of inertia about the centre of mass");
  half_track_ = numberBox(robot, 4, " m", "L: half the distance between the wheels");
  wheel_radius_ = numberBox(robot, 4, " m", "r: wheel radius");
  com_offset_ = numberBox(robot, 4, " m", "d: centre of mass ahead of the wheel axis");
  addKeyedRow(robot_form, "mass m", mass_, "robot.mass_kg");
  addKeyedRow(robot_form, "inertia I_c", inertia_, "robot.inertia_c_kgm2");
  addKeyedRow(robot_form, "half track L", half_track_, "robot.half_track_m");
  addKeyedRow(robot_form, "wheel radius r", wheel_radius_, "robot.wheel_radius_m");
  addKeyedRow(robot_form, "CoM offset d", com_offset_, "robot.com_offset_m");
  layout->addWidget(robot);

  reference_group_ = new QGroupBox("Reference", this);
  auto* reference_layout = new QVBoxLayout(reference_group_);
  reference_form_ = new QFormLayout();
  auto* reference_form = new QFormLayout();
  reference_layout->addLayout(reference_form_);
  reference_layout->addLayout(reference_form);
  initial_x_ = numberBox(reference_group_, 4, " m", "the robot's x at t = 0");
  initial_y_ = numberBox(reference_group_, 4, " m", "the robot's y at t = 0");
  initial_theta_ = numberBox(reference_group_, 5, " rad", "the robot's heading at t = 0");
  addKeyedRow(reference_form, "robot start x", initial_x_, "initial.x_m");
  addKeyedRow(reference_form, "robot start y", initial_y_, "initial.y_m");
  addKeyedRow(reference_form, "robot start θ", initial_theta_, "initial.theta_rad");
  layout->addWidget(reference_group_);

  auto* timing = new QGroupBox("Simulation", this);
  auto* timing_form = new QFormLayout(timing);
  duration_ = numberBox(timing, 3, " s", "simulated time");
  period_ = numberBox(timing, 4, " s", "T0: the controller's zero-order-hold period");
  integrator_ = new QComboBox(timing);
  integrator_->addItems({"rk4", "rk45"});
  integrator_->setToolTip("rk4: fixed step; rk45: Dormand-Prince 5(4), adaptive");
  step_ = numberBox(timing, 5, " s", "rk4: the largest step dividing T0 not above this; rk45: the first trial step");
  addKeyedRow(timing_form, "duration", duration_, "simulation.duration_s");
  addKeyedRow(timing_form, "T0", period_, "simulation.sample_period_s");
  timing_form->addRow("integrator", integrator_);
  addKeyedRow(timing_form, "step", step_, "simulation.step_s");
  layout->addWidget(timing);

  error_ = new QLabel(this);
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #b00000; font-weight: bold");
  error_->setObjectName("scenario-error");
  layout->addWidget(error_);
  layout->addStretch(1);

  connect(case_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    if (case_->itemData(index).toString() != "file") Q_EMIT caseChosen(case_->itemText(index));  // the file's own entry: nothing to load
  });
  connect(open_, &QPushButton::clicked, this, &ScenarioPanel::openRequested);
  connect(save_, &QPushButton::clicked, this, &ScenarioPanel::saveRequested);
  connect(controller_, qOverload<int>(&QComboBox::currentIndexChanged), this, &ScenarioPanel::edited);
  connect(integrator_, qOverload<int>(&QComboBox::currentIndexChanged), this, &ScenarioPanel::edited);
}

std::shared_ptr<const ControllerType> ScenarioPanel::controller() const {
  return registry_.controller(controller_->currentText().toStdString());
}

void ScenarioPanel::buildReferenceRows(const TrajectoryType& type) {
  if (type.name == reference_type_) return;
  while (reference_form_->rowCount() > 0) reference_form_->removeRow(0);
  reference_.clear();
  keyed_.erase(std::remove_if(keyed_.begin(), keyed_.end(), [](const Keyed& k) { return k.key.startsWith("trajectory."); }),
               keyed_.end());
  for (const TrajectoryField& field : type.fields) {
    const QString unit = QString::fromStdString(field.unit);
    auto* box = numberBox(reference_group_, 4, " " + unit, QString::fromStdString(field.label + " [" + field.unit + "]"));
    box->setObjectName(QString::fromStdString("reference-" + field.key));
    reference_.push_back(box);
    addKeyedRow(reference_form_, QString::fromStdString(field.label), box, QString::fromStdString("trajectory." + field.key));
  }
  points_label_ = path_summary_ = nullptr;
  if (type.points != PathPoints::None) {
    points_label_ = new QLabel(reference_group_);
    points_label_->setObjectName("reference-points");
    points_label_->setWordWrap(true);
    reference_form_->addRow(type.points == PathPoints::Waypoints ? "waypoints" : "samples", points_label_);
    path_summary_ = new QLabel(reference_group_);
    path_summary_->setObjectName("reference-path-summary");
    path_summary_->setWordWrap(true);
    reference_form_->addRow("path", path_summary_);
  }
  reference_type_ = type.name;
}

void ScenarioPanel::setPathSummary(const QString& text) {
  if (!path_summary_) return;
  path_summary_->setText(text);
  // The run ending before the path is worth a colour: the robot never gets there.
  path_summary_->setStyleSheet(text.contains("before the") ? "color: rgb(170, 40, 40);" : "");
}

void ScenarioPanel::setPoints(const std::vector<PathPoint>& points) {
  if (!points_label_) return;
  const QString count = QString::number(points.size());
  points_label_->setText(shown_.trajectory.type->points == PathPoints::Waypoints
                             ? count + " (on the trajectory plot: click to add, drag to move, right-click or Delete to remove)"
                             : count + " recorded (t, x, y)");
}

void ScenarioPanel::setScenario(const Scenario& s, const std::string& case_name) {
  buildReferenceRows(*s.trajectory.type);
  QList<QWidget*> boxes{case_,         controller_, integrator_, mass_,   inertia_, half_track_, wheel_radius_,
                        com_offset_,   duration_,   period_,     step_,   initial_x_, initial_y_, initial_theta_};
  for (QDoubleSpinBox* box : reference_) boxes.append(box);
  std::vector<std::unique_ptr<QSignalBlocker>> blockers;
  for (QWidget* w : boxes) blockers.push_back(std::make_unique<QSignalBlocker>(w));
  const int file_entry = case_->findData("file");
  if (file_entry >= 0) case_->removeItem(file_entry);
  if (case_name.empty()) {
    case_->addItem("file: " + QString::fromStdString(s.name), "file");
    case_->setCurrentIndex(case_->count() - 1);
  } else {
    case_->setCurrentText(QString::fromStdString(case_name));
  }
  shown_ = s;
  shown_case_ = case_->currentIndex();
  description_->setText(QString::fromStdString(s.description));
  controller_->setCurrentText(QString::fromStdString(s.controllerName()));
  integrator_->setCurrentText(QString::fromStdString(integratorName(s.simulation.integrator)));
  reference_group_->setTitle("Reference: " + QString::fromStdString(s.trajectory.typeName()));
  reference_group_->setToolTip(QString::fromStdString(s.trajectory.type->description));
  setPoints(s.trajectory.points);
  // Every number box shows its number, in the range the parameter table gives it.
  const std::vector<ScenarioParameter> table = scenarioParameters(s);
  for (const Keyed& k : keyed_) {
    const ScenarioParameter* parameter = findParameter(table, k.key.toStdString());
    WMR_DEMAND(parameter && parameter->get(s) && "a Scenario box whose number the case lacks");
    setParameterRange(static_cast<NumberBox*>(k.box), parameter->info, k.tip);
    k.box->setValue(*parameter->get(s));
  }
}

Scenario ScenarioPanel::applyChoicesTo(Scenario s) const {
  s.controller = controller();
  s.simulation.integrator = integrator_->currentIndex() == 0 ? Integrator::Rk4 : Integrator::Rk45;
  return s;
}

QDoubleSpinBox* ScenarioPanel::box(const QString& key) const {
  for (const Keyed& k : keyed_)
    if (k.key == key) return k.box;
  return nullptr;
}

void ScenarioPanel::addKeyedRow(QFormLayout* form, const QString& label, QDoubleSpinBox* box, const QString& key) {
  form->addRow(label, box);
  keyed_.push_back({key, label, box, box->toolTip()});
  connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this, key](double value) { Q_EMIT numberEdited(key, value); });
}

void ScenarioPanel::showError(const QString& message) {
  for (const Keyed& k : keyed_)
    if (message.startsWith(k.key + ":")) {
      error_->setText(k.label + message.mid(k.key.size()) + " (file key " + k.key + ")");
      return;
    }
  error_->setText(message);
}

void ScenarioPanel::revertCaseChoice() {
  const QSignalBlocker block(case_);
  case_->setCurrentIndex(shown_case_);
}

}  // namespace wmr::ui
