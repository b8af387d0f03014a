#include "panels/scenario_panel.hpp"

#include <algorithm>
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

#include "panels/number_box.hpp"
#include "panels/exact_value.hpp"
#include "scenario/registry.hpp"

namespace wmr::ui {

namespace {
QDoubleSpinBox* numberBox(QWidget* parent, double max, int decimals, const QString& suffix, const QString& tip) {
  auto* box = new NumberBox(parent);
  // 0 is allowed so that the scenario's own check can say what is wrong with it.
  box->setRange(0.0, max);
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
  mass_ = numberBox(robot, 1e4, 4, " kg", "m: mass of the robot");
  inertia_ = numberBox(robot, 1e3, 8, " kg·m²", "I_c: moment of inertia about the centre of mass");
  half_track_ = numberBox(robot, 100, 4, " m", "L: half the distance between the wheels");
  wheel_radius_ = numberBox(robot, 100, 4, " m", "r: wheel radius");
  com_offset_ = numberBox(robot, 100, 4, " m", "d: centre of mass ahead of the wheel axis");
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
  initial_x_ = numberBox(reference_group_, 1e4, 4, " m", "the robot's x at t = 0");
  initial_y_ = numberBox(reference_group_, 1e4, 4, " m", "the robot's y at t = 0");
  initial_theta_ = numberBox(reference_group_, 100, 5, " rad", "the robot's heading at t = 0");
  for (QDoubleSpinBox* box : {initial_x_, initial_y_, initial_theta_}) box->setMinimum(-box->maximum());
  addKeyedRow(reference_form, "robot start x", initial_x_, "initial.x_m");
  addKeyedRow(reference_form, "robot start y", initial_y_, "initial.y_m");
  addKeyedRow(reference_form, "robot start θ", initial_theta_, "initial.theta_rad");
  layout->addWidget(reference_group_);

  auto* timing = new QGroupBox("Simulation", this);
  auto* timing_form = new QFormLayout(timing);
  duration_ = numberBox(timing, 1e5, 3, " s", "simulated time");
  period_ = numberBox(timing, 100, 4, " s", "T0: the controller's zero-order-hold period");
  integrator_ = new QComboBox(timing);
  integrator_->addItems({"rk4", "rk45"});
  integrator_->setToolTip("rk4: fixed step; rk45: Dormand-Prince 5(4), adaptive");
  step_ = numberBox(timing, 100, 5, " s", "rk4: the largest step dividing T0 not above this; rk45: the first trial step");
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
  for (QDoubleSpinBox* box : {mass_, inertia_, half_track_, wheel_radius_, com_offset_, duration_, period_, step_,
                              initial_x_, initial_y_, initial_theta_})
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &ScenarioPanel::edited);
}

std::shared_ptr<const ControllerType> ScenarioPanel::controller() const {
  return registry_.controller(controller_->currentText().toStdString());
}

void ScenarioPanel::buildReferenceRows(const TrajectoryType& type) {
  if (type.name == reference_type_) return;
  while (reference_form_->rowCount() > 0) reference_form_->removeRow(0);
  reference_.clear();
  for (const TrajectoryField& field : type.fields) {
    const QString unit = QString::fromStdString(field.unit);
    auto* box = numberBox(reference_group_, 1e4, 4, " " + unit, QString::fromStdString(field.label + " [" + field.unit + "]"));
    box->setMinimum(-1e4);  // centres and starts may be anywhere; the scenario's own rules check the rest
    box->setObjectName(QString::fromStdString("reference-" + field.key));
    reference_.push_back(box);
    reference_form_->addRow(QString::fromStdString(field.label), box);
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &ScenarioPanel::edited);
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
  mass_->setValue(s.robot.mass_kg);
  inertia_->setValue(s.robot.inertia_c_kgm2);
  half_track_->setValue(s.robot.half_track_m);
  wheel_radius_->setValue(s.robot.wheel_radius_m);
  com_offset_->setValue(s.robot.com_offset_m);
  duration_->setValue(s.simulation.duration_s);
  period_->setValue(s.simulation.sample_period_s);
  integrator_->setCurrentText(QString::fromStdString(integratorName(s.simulation.integrator)));
  step_->setValue(s.simulation.step_s);
  reference_group_->setTitle("Reference: " + QString::fromStdString(s.trajectory.typeName()));
  reference_group_->setToolTip(QString::fromStdString(s.trajectory.type->description));
  for (std::size_t i = 0; i < reference_.size(); ++i) reference_[i]->setValue(s.trajectory.values[i]);
  setPoints(s.trajectory.points);
  initial_x_->setValue(s.initial.x_m);
  initial_y_->setValue(s.initial.y_m);
  initial_theta_->setValue(s.initial.theta_rad);
}

Scenario ScenarioPanel::applyTo(Scenario s) const {
  s.controller = controller();
  s.robot.mass_kg = exactOr(mass_, shown_.robot.mass_kg);
  s.robot.inertia_c_kgm2 = exactOr(inertia_, shown_.robot.inertia_c_kgm2);
  s.robot.half_track_m = exactOr(half_track_, shown_.robot.half_track_m);
  s.robot.wheel_radius_m = exactOr(wheel_radius_, shown_.robot.wheel_radius_m);
  s.robot.com_offset_m = exactOr(com_offset_, shown_.robot.com_offset_m);
  s.simulation.duration_s = exactOr(duration_, shown_.simulation.duration_s);
  s.simulation.sample_period_s = exactOr(period_, shown_.simulation.sample_period_s);
  s.simulation.integrator = integrator_->currentIndex() == 0 ? Integrator::Rk4 : Integrator::Rk45;
  s.simulation.step_s = exactOr(step_, shown_.simulation.step_s);
  // The boxes are the shown type's; the type stays the file's.
  if (s.trajectory.typeName() == reference_type_ && shown_.trajectory.typeName() == reference_type_)
    for (std::size_t i = 0; i < reference_.size(); ++i)
      s.trajectory.values[i] = exactOr(reference_[i], shown_.trajectory.values[i]);
  s.initial.x_m = exactOr(initial_x_, shown_.initial.x_m);
  s.initial.y_m = exactOr(initial_y_, shown_.initial.y_m);
  s.initial.theta_rad = exactOr(initial_theta_, shown_.initial.theta_rad);
  return s;
}

void ScenarioPanel::addKeyedRow(QFormLayout* form, const QString& label, QWidget* box, const QString& key) {
  form->addRow(label, box);
  key_labels_.emplace_back(key, label);
}

void ScenarioPanel::showError(const QString& message) {
  std::vector<std::pair<QString, QString>> labels = key_labels_;
  for (std::size_t i = 0; i < reference_.size() && shown_.trajectory.type; ++i)
    labels.emplace_back(QString::fromStdString("trajectory." + shown_.trajectory.type->fields[i].key),
                        QString::fromStdString(shown_.trajectory.type->fields[i].label));
  for (const auto& [key, label] : labels)
    if (message.startsWith(key + ":")) {
      error_->setText(label + message.mid(key.size()) + " (file key " + key + ")");
      return;
    }
  error_->setText(message);
}

void ScenarioPanel::revertCaseChoice() {
  const QSignalBlocker block(case_);
  case_->setCurrentIndex(shown_case_);
}

}  // namespace wmr::ui
