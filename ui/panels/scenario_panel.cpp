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

#include "control/controller.hpp"

namespace wmr::ui {

namespace {
QDoubleSpinBox* numberBox(QWidget* parent, double max, int decimals, const QString& suffix, const QString& tip) {
  auto* box = new QDoubleSpinBox(parent);
  // 0 is allowed so that the scenario's own check can say what is wrong with it.
  box->setRange(0.0, max);
  box->setDecimals(decimals);
  box->setSuffix(suffix);
  box->setKeyboardTracking(false);
  box->setToolTip(tip);
  return box;
}
/// The reference's editable numbers, per type: label, suffix, a getter and a setter on the spec.
struct ReferenceField {
  const char* label;
  const char* suffix;
  double (*get)(const TrajectorySpec&);
  void (*set)(TrajectorySpec&, double);
};

#define WMR_FIELD(Type, member, label, suffix)                                                  \
  ReferenceField {                                                                              \
    label, suffix, [](const TrajectorySpec& t) { return std::get<Type>(t).member; },            \
        [](TrajectorySpec& t, double v) { std::get<Type>(t).member = v; }                       \
  }

std::vector<ReferenceField> referenceFields(const TrajectorySpec& spec) {
  if (std::holds_alternative<CircleParams>(spec))
    return {WMR_FIELD(CircleParams, center_x_m, "centre x", " m"), WMR_FIELD(CircleParams, center_y_m, "centre y", " m"),
            WMR_FIELD(CircleParams, radius_m, "radius", " m"), WMR_FIELD(CircleParams, period_s, "period", " s")};
  if (std::holds_alternative<LemniscateParams>(spec))
    return {WMR_FIELD(LemniscateParams, center_x_m, "centre x", " m"), WMR_FIELD(LemniscateParams, center_y_m, "centre y", " m"),
            WMR_FIELD(LemniscateParams, size_x_m, "size a", " m"), WMR_FIELD(LemniscateParams, size_y_m, "size b", " m"),
            WMR_FIELD(LemniscateParams, period_s, "period", " s")};
  return {WMR_FIELD(LineParams, start_x_m, "start x", " m"), WMR_FIELD(LineParams, start_y_m, "start y", " m"),
          WMR_FIELD(LineParams, heading_rad, "heading", " rad"), WMR_FIELD(LineParams, speed_mps, "speed", " m/s")};
}
#undef WMR_FIELD

QString referenceTitle(const TrajectorySpec& spec) {
  if (std::holds_alternative<CircleParams>(spec)) return "Reference: circle, eq. (15-16)";
  if (std::holds_alternative<LemniscateParams>(spec)) return "Reference: infinity (lemniscate), eq. (17-18)";
  return "Reference: straight line, eq. (19-20)";
}

}  // namespace

ScenarioPanel::ScenarioPanel(const std::vector<std::string>& case_names, QWidget* parent) : QWidget(parent) {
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
  for (const std::string_view name : kControllerNames) controller_->addItem(QString::fromLatin1(name.data(), static_cast<int>(name.size())));
  controller_->setToolTip("paper-pid: backstepping + PID on the velocity error (the paper's); fopid: its fractional form "
                          "(Table 3); velocity-pid, computed-torque, kinematic: baselines");
  form->addRow("Controller", controller_);
  layout->addLayout(form);

  auto* robot = new QGroupBox("Robot (Table 2)", this);
  auto* robot_form = new QFormLayout(robot);
  mass_ = numberBox(robot, 1e4, 4, " kg", "m: mass of the robot");
  inertia_ = numberBox(robot, 1e3, 8, " kg·m²", "I_c: moment of inertia about the centre of mass");
  half_track_ = numberBox(robot, 100, 4, " m", "L: half the distance between the wheels");
  wheel_radius_ = numberBox(robot, 100, 4, " m", "r: wheel radius");
  com_offset_ = numberBox(robot, 100, 4, " m", "d: centre of mass ahead of the wheel axis");
  robot_form->addRow("mass m", mass_);
  robot_form->addRow("inertia I_c", inertia_);
  robot_form->addRow("half track L", half_track_);
  robot_form->addRow("wheel radius r", wheel_radius_);
  robot_form->addRow("CoM offset d", com_offset_);
  layout->addWidget(robot);

  reference_group_ = new QGroupBox("Reference", this);
  auto* reference_form = new QFormLayout(reference_group_);
  for (std::size_t i = 0; i < reference_.size(); ++i) {
    auto* box = numberBox(reference_group_, 1e4, 4, "", "");
    box->setMinimum(-1e4);  // centres and starts may be anywhere; the scenario checks the rest
    reference_[i] = box;
    reference_labels_[i] = new QLabel(reference_group_);
    reference_form->addRow(reference_labels_[i], box);
  }
  initial_x_ = numberBox(reference_group_, 1e4, 4, " m", "the robot's x at t = 0");
  initial_y_ = numberBox(reference_group_, 1e4, 4, " m", "the robot's y at t = 0");
  initial_theta_ = numberBox(reference_group_, 100, 5, " rad", "the robot's heading at t = 0");
  for (QDoubleSpinBox* box : {initial_x_, initial_y_, initial_theta_}) box->setMinimum(-box->maximum());
  reference_form->addRow("robot start x", initial_x_);
  reference_form->addRow("robot start y", initial_y_);
  reference_form->addRow("robot start θ", initial_theta_);
  layout->addWidget(reference_group_);

  auto* timing = new QGroupBox("Simulation", this);
  auto* timing_form = new QFormLayout(timing);
  duration_ = numberBox(timing, 1e5, 3, " s", "simulated time");
  period_ = numberBox(timing, 100, 4, " s", "T0: the controller's zero-order-hold period");
  integrator_ = new QComboBox(timing);
  integrator_->addItems({"rk4", "rk45"});
  integrator_->setToolTip("rk4: fixed step; rk45: Dormand-Prince 5(4), adaptive");
  step_ = numberBox(timing, 100, 5, " s", "rk4: the largest step dividing T0 not above this; rk45: the first trial step");
  timing_form->addRow("duration", duration_);
  timing_form->addRow("T0", period_);
  timing_form->addRow("integrator", integrator_);
  timing_form->addRow("step", step_);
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
                              initial_x_, initial_y_, initial_theta_, reference_[0], reference_[1], reference_[2],
                              reference_[3], reference_[4]})
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &ScenarioPanel::edited);
}

void ScenarioPanel::setScenario(const Scenario& s, const std::string& case_name) {
  const QList<QWidget*> boxes{case_,       controller_,  integrator_,   mass_,         inertia_,      half_track_,
                              wheel_radius_, com_offset_, duration_,   period_,       step_,         initial_x_,
                              initial_y_,    initial_theta_, reference_[0], reference_[1], reference_[2], reference_[3],
                              reference_[4]};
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
  controller_->setCurrentText(QString::fromStdString(s.controller));
  mass_->setValue(s.robot.mass_kg);
  inertia_->setValue(s.robot.inertia_c_kgm2);
  half_track_->setValue(s.robot.half_track_m);
  wheel_radius_->setValue(s.robot.wheel_radius_m);
  com_offset_->setValue(s.robot.com_offset_m);
  duration_->setValue(s.simulation.duration_s);
  period_->setValue(s.simulation.sample_period_s);
  integrator_->setCurrentText(QString::fromStdString(integratorName(s.simulation.integrator)));
  step_->setValue(s.simulation.step_s);
  reference_group_->setTitle(referenceTitle(s.trajectory));
  const std::vector<ReferenceField> fields = referenceFields(s.trajectory);
  for (std::size_t i = 0; i < reference_.size(); ++i) {
    const bool used = i < fields.size();
    reference_[i]->setVisible(used);
    reference_labels_[i]->setVisible(used);
    if (!used) continue;
    reference_labels_[i]->setText(fields[i].label);
    reference_[i]->setSuffix(fields[i].suffix);
    reference_[i]->setValue(fields[i].get(s.trajectory));
  }
  initial_x_->setValue(s.initial.x_m);
  initial_y_->setValue(s.initial.y_m);
  initial_theta_->setValue(s.initial.theta_rad);
}

namespace {
/// A box shows its value rounded to its decimals: while the user has not changed it, keep the
/// exact value it was given (the paper's 20π s must stay 20π s).
double exactOr(const QDoubleSpinBox* box, double exact) {
  const double scale = std::pow(10.0, box->decimals());
  const double shown = std::round(exact * scale) / scale;
  return std::abs(box->value() - shown) <= 1e-12 * std::max(1.0, std::abs(shown)) ? exact : box->value();
}
}  // namespace

Scenario ScenarioPanel::applyTo(Scenario s) const {
  s.controller = controller_->currentText().toStdString();
  s.robot.mass_kg = exactOr(mass_, shown_.robot.mass_kg);
  s.robot.inertia_c_kgm2 = exactOr(inertia_, shown_.robot.inertia_c_kgm2);
  s.robot.half_track_m = exactOr(half_track_, shown_.robot.half_track_m);
  s.robot.wheel_radius_m = exactOr(wheel_radius_, shown_.robot.wheel_radius_m);
  s.robot.com_offset_m = exactOr(com_offset_, shown_.robot.com_offset_m);
  s.simulation.duration_s = exactOr(duration_, shown_.simulation.duration_s);
  s.simulation.sample_period_s = exactOr(period_, shown_.simulation.sample_period_s);
  s.simulation.integrator = integrator_->currentIndex() == 0 ? Integrator::Rk4 : Integrator::Rk45;
  s.simulation.step_s = exactOr(step_, shown_.simulation.step_s);
  const std::vector<ReferenceField> fields = referenceFields(s.trajectory);
  for (std::size_t i = 0; i < fields.size() && i < reference_.size(); ++i)
    fields[i].set(s.trajectory, exactOr(reference_[i], fields[i].get(shown_.trajectory)));
  s.initial.x_m = exactOr(initial_x_, shown_.initial.x_m);
  s.initial.y_m = exactOr(initial_y_, shown_.initial.y_m);
  s.initial.theta_rad = exactOr(initial_theta_, shown_.initial.theta_rad);
  return s;
}

void ScenarioPanel::showError(const QString& message) { error_->setText(message); }

void ScenarioPanel::revertCaseChoice() {
  const QSignalBlocker block(case_);
  case_->setCurrentIndex(shown_case_);
}

}  // namespace wmr::ui
