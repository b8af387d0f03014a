#include "panels/pso_panel.hpp"

#include <cmath>

#include <QCheckBox>
#include <QAbstractSpinBox>
#include <QBoxLayout>
#include <QResizeEvent>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qwt_text.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include "panels/number_box.hpp"
#include "io/report_io.hpp"
#include "panels/exact_value.hpp"
#include "tuning/optimisers.hpp"
#include "common/value_check.hpp"
#include "plots/plot_style.hpp"
#include "plots/study_plots.hpp"

namespace wmr::ui {

namespace {
QString paramName(std::size_t i) { return QString::fromLatin1(kParameters[i].name.data()); }

QString fitnessLabel(double f) { return QString::fromStdString(fitnessText(f)); }
}  // namespace

PsoPanel::PsoPanel(const std::vector<std::string>& case_names, QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);

  auto* choice = new QGridLayout();
  optimiser_ = new QComboBox(this);
  QStringList optimiser_tips;
  for (const OptimiserType& o : optimisers()) {
    optimiser_->addItem(QString::fromStdString(o.name));
    optimiser_tips << QString::fromStdString(o.name + ": " + o.description);
  }
  optimiser_->setToolTip("The optimiser (docs/tuning.md: Optimisers)\n" + optimiser_tips.join("\n"));
  polish_ = new QComboBox(this);
  QStringList polish_tips;
  for (const PolishMethod& m : polishMethods()) {
    polish_->addItem(QString::fromStdString(m.name));
    polish_tips << QString::fromStdString(m.name + ": " + m.description);
  }
  polish_->setToolTip("A local polish of the optimiser's best point on the last share of the same budget\n" +
                      polish_tips.join("\n"));
  polish_share_ = new NumberBox(this);
  setShownDecimals(polish_share_, 3);
  polish_share_->setRange(0.0, 0.999);
  polish_share_->setSingleStep(0.05);
  polish_share_->setToolTip("The polish's share of the budget (the optimiser has the rest)");
  // The combos need not be as wide as their longest name ("neldermead"): the dock fits a laptop.
  for (QComboBox* box : {optimiser_, polish_}) {
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(6);
  }
  // The optimiser on a row of its own, the polish and its share below: one row was wider than a
  // laptop's dock.
  choice->addWidget(new QLabel("optimiser"), 0, 0);
  choice->addWidget(optimiser_, 0, 1);
  choice->addWidget(new QLabel("polish"), 1, 0);
  choice->addWidget(polish_, 1, 1);
  choice->addWidget(new QLabel("share"), 1, 2);
  choice->addWidget(polish_share_, 1, 3);
  choice->setColumnStretch(1, 1);
  layout->addLayout(choice);
  options_group_ = new QGroupBox(this);
  options_form_ = new QGridLayout(options_group_);  // two options a row
  options_form_->setContentsMargins(6, 2, 6, 2);
  options_form_->setVerticalSpacing(2);
  options_group_->setVisible(false);
  layout->addWidget(options_group_);

  auto* options = new QGroupBox("Swarm", this);
  auto* grid = new QGridLayout(options);
  preset_ = new QComboBox(options);
  QStringList preset_tips;
  for (const PsoPresetEntry& e : kPsoPresets) {
    const QString name = QString::fromLatin1(e.name.data(), static_cast<int>(e.name.size()));
    preset_->addItem(name);
    preset_tips << name + ": " + QString::fromUtf8(e.description.data(), static_cast<int>(e.description.size()));
  }
  preset_->setToolTip("eq. (40-41) with the coefficients of " + preset_tips.join("; "));
  objective_ = new QComboBox(options);
  QStringList objective_tips;
  for (const ObjectiveType& o : objectives()) {
    objective_->addItem(QString::fromStdString(o.name));
    objective_tips << QString::fromStdString(o.name + ": " + o.description);
  }
  objective_->setToolTip(objective_tips.join("\n"));
  const auto spin = [options](int lo, int hi, const QString& tip) {
    auto* box = new IntegerBox(options);
    box->setRange(lo, hi);
    box->setToolTip(tip);
    return box;
  };
  particles_ = spin(1, 100000, "particles in the swarm");
  iterations_ = spin(1, 100000, "iterations, the first evaluation of the swarm included");
  seed_ = spin(0, 2147483647, "random seed: the same seed gives the same result whatever the thread count");
  threads_ = spin(0, 1024, "worker threads for the simulations (0: all cores)");
  threads_->setSpecialValueText("all cores");
  grid->addWidget(new QLabel("preset"), 0, 0);
  grid->addWidget(preset_, 0, 1);
  grid->addWidget(new QLabel("objective"), 0, 2);
  grid->addWidget(objective_, 0, 3);
  grid->addWidget(new QLabel("particles"), 1, 0);
  grid->addWidget(particles_, 1, 1);
  grid->addWidget(new QLabel("iterations"), 1, 2);
  grid->addWidget(iterations_, 1, 3);
  grid->addWidget(new QLabel("seed"), 2, 0);
  grid->addWidget(seed_, 2, 1);
  grid->addWidget(new QLabel("threads"), 2, 2);
  grid->addWidget(threads_, 2, 3);
  const auto coefficient = [options](double max, const QString& tip) {
    auto* box = new NumberBox(options);
    box->setRange(0.0, max);
    setShownDecimals(box, 4);
    box->setSingleStep(0.05);
    box->setToolTip(tip);
    return box;
  };
  c1_ = coefficient(10.0, "c1: cognitive coefficient, eq. (40)");
  c2_ = coefficient(10.0, "c2: social coefficient, eq. (40)");
  inertia_ = coefficient(5.0, "w at the first iteration (inertia weight)");
  inertia_end_ = coefficient(5.0, "w at the last iteration (linear in between; equal to the first for a constant w)");
  constriction_ = coefficient(5.0, "χ: constriction factor multiplying the whole velocity update");
  stall_ = spin(0, 100000, "stop after N iterations without a relative improvement of 1e-6 (0: off)");
  stall_->setSpecialValueText("off");
  grid->addWidget(new QLabel("c1"), 3, 0);
  grid->addWidget(c1_, 3, 1);
  grid->addWidget(new QLabel("c2"), 3, 2);
  grid->addWidget(c2_, 3, 3);
  grid->addWidget(new QLabel("w first"), 4, 0);
  grid->addWidget(inertia_, 4, 1);
  grid->addWidget(new QLabel("w last"), 4, 2);
  grid->addWidget(inertia_end_, 4, 3);
  grid->addWidget(new QLabel("χ"), 5, 0);
  grid->addWidget(constriction_, 5, 1);
  grid->addWidget(new QLabel("stall stop"), 5, 2);
  grid->addWidget(stall_, 5, 3);
  clamp_ = coefficient(1.0, "velocity clamp: |v| at most this fraction of each range (0: off; docs/model.md §5)");
  grid->addWidget(new QLabel("v clamp"), 7, 0);
  grid->addWidget(clamp_, 7, 1);
  // Any optimiser: what the gains cost in torque, beside how well they track (--effort-weight).
  effort_ = coefficient(1e6, "effort weight W: every evaluation scores objective + W × Σ (τ_r² + τ_l²) T0 [N²·m²·s] "
                             "(docs/model.md §5, --effort-weight); 0: off. Tuned gains can drive the robot at many "
                             "times the reference's speed (the scores table's peaks say how hard): a W of 100 to 1000 "
                             "weighs the effort against circle-1's ITAE of about 1");
  setShownDecimals(effort_, 3);
  effort_->setSingleStep(10.0);
  grid->addWidget(new QLabel("effort W"), 7, 2);
  grid->addWidget(effort_, 7, 3);
  robust_ = new QComboBox(options);
  robust_->addItems({"nominal", "mean", "worst", "cvar"});
  robust_->setToolTip("nominal: the scenario's own robot; mean, worst, cvar: each gain set scored on K robots sampled "
                      "from the Uncertainty panel's settings (the same K for every evaluation): their mean score, "
                      "the worst, or the mean of the worst 1 − α (docs/model.md §11)");
  level_ = coefficient(0.999, "α of cvar: the mean of the worst (1 − α) K scores");
  setShownDecimals(level_, 3);
  samples_ = spin(1, static_cast<int>(kMaxRobustSamples), "K: the sampled robots each evaluation simulates (K times the work)");
  grid->addWidget(new QLabel("robust"), 6, 0);
  grid->addWidget(robust_, 6, 1);
  grid->addWidget(new QLabel("K · α"), 6, 2);
  auto* k_alpha = new QHBoxLayout();
  k_alpha->addWidget(samples_);
  k_alpha->addWidget(level_);
  grid->addLayout(k_alpha, 6, 3);
  // A box's own width follows its largest value's digits (a seed of 2^31 − 1, a weight of 1e6):
  // narrower boxes keep the dock inside a laptop's screen, and a long value scrolls in its box.
  for (QAbstractSpinBox* box : options->findChildren<QAbstractSpinBox*>()) box->setMinimumWidth(box == samples_ || box == level_ ? 50 : 70);
  layout->addWidget(options);

  auto* middle = new QHBoxLayout();
  table_ = new QTableWidget(static_cast<int>(ControllerParams::kCount), 3, this);
  table_->setHorizontalHeaderLabels({"tune", "lower", "upper"});
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setToolTip("The parameters to tune (the others stay at the sliders' values) and their search box");
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    const int r = static_cast<int>(i);
    auto* item = new QTableWidgetItem(paramName(i));
    item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
    item->setCheckState(Qt::Checked);
    table_->setItem(r, 0, item);
    for (auto* boxes : {&lower_, &upper_}) {
      auto* box = new NumberBox(table_);
      box->setRange(0.0, 1e6);
      setShownDecimals(box, 4);
      box->setFrame(false);
      (*boxes)[i] = box;
      table_->setCellWidget(r, boxes == &lower_ ? 1 : 2, box);
      connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &PsoPanel::settingsChanged);
    }
  }
  table_->setMinimumHeight(150);
  middle->addWidget(table_, 3);
  auto* joint_box = new QVBoxLayout();
  joint_box->addWidget(new QLabel("also tune on (joint):"));
  joint_ = new QListWidget(this);
  for (const std::string& name : case_names) {
    auto* item = new QListWidgetItem(QString::fromStdString(name), joint_);
    item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
    item->setCheckState(Qt::Unchecked);
  }
  joint_->setToolTip("Built-in cases scored together with the current scenario (the sum of the scores), with the "
                     "current controller and gains");
  joint_box->addWidget(joint_);
  middle->addLayout(joint_box, 2);
  layout->addLayout(middle);

  auto* run = new QHBoxLayout();
  start_ = new QPushButton("Start PSO", this);
  start_->setToolTip("F5");
  stop_ = new QPushButton("Stop", this);
  stop_->setToolTip("Shift+F5");
  stop_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  run->addWidget(start_);
  run->addWidget(stop_);
  run->addWidget(progress_, 1);
  layout->addLayout(run);
  status_ = new QLabel("idle", this);
  status_->setWordWrap(true);
  layout->addWidget(status_);

  // The convergence plot beside the cloud in a wide dock, above it in a narrow one (resizeEvent):
  // side by side in a laptop's dock each was some 85 px wide and its tick labels ran together.
  auto* plots = new QBoxLayout(QBoxLayout::LeftToRight);
  plots_ = plots;
  convergence_ = new ConvergenceWidget(this);
  convergence_->setMinimumSize(kPlotWidth, 170);
  useScreenFonts(*convergence_->plot());
  plots->addWidget(convergence_, 1);
  auto* cloud_box = new QVBoxLayout();
  auto* axes = new QHBoxLayout();
  cloud_x_ = new QComboBox(this);
  cloud_y_ = new QComboBox(this);
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    cloud_x_->addItem(paramName(i));
    cloud_y_->addItem(paramName(i));
  }
  axes->addWidget(new QLabel("cloud on"));
  axes->addWidget(cloud_x_);
  axes->addWidget(new QLabel("×"));
  axes->addWidget(cloud_y_);
  cloud_box->addLayout(axes);
  cloud_ = new CloudWidget(this);
  cloud_->setMinimumSize(kPlotWidth, 170);
  cloud_box->addWidget(cloud_, 1);
  plots->addLayout(cloud_box, 1);
  layout->addLayout(plots, 1);

  auto* best = new QHBoxLayout();
  best_ = new QLabel("best gains: –", this);
  best_->setWordWrap(true);
  best_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  apply_ = new QPushButton("Apply", this);
  apply_->setToolTip("Move the best gains onto the sliders");
  apply_->setEnabled(false);
  best->addWidget(best_, 1);
  best->addWidget(apply_);
  layout->addLayout(best);

  connect(optimiser_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    // Each optimiser keeps the options edited for it while another is chosen.
    edited_options_[shown_optimiser_] = shownOptions();
    showOptimiserOptions(edited_options_[optimiser_->currentText().toStdString()]);
    Q_EMIT settingsChanged();
  });
  connect(polish_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    enableForOptimiser(running_);
    Q_EMIT settingsChanged();
  });
  connect(polish_share_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &PsoPanel::settingsChanged);
  connect(start_, &QPushButton::clicked, this, &PsoPanel::startRequested);
  connect(stop_, &QPushButton::clicked, this, &PsoPanel::stopRequested);
  connect(apply_, &QPushButton::clicked, this, &PsoPanel::applyRequested);
  connect(objective_, qOverload<int>(&QComboBox::currentIndexChanged), this, &PsoPanel::settingsChanged);
  connect(robust_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    level_->setEnabled(robust_->currentText() == "cvar" && robust_->isEnabled());
    samples_->setEnabled(robust_->currentText() != "nominal" && robust_->isEnabled());
    Q_EMIT settingsChanged();
  });
  connect(level_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &PsoPanel::settingsChanged);
  connect(preset_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int index) {
    // A preset is a set of coefficients: choosing one puts them in the boxes, to edit from there.
    TuningRequest r = request();
    r.usePreset(kPsoPresets[static_cast<std::size_t>(index)].preset);
    setRequest(r);
    Q_EMIT settingsChanged();
  });
  for (QDoubleSpinBox* box : {c1_, c2_, inertia_, inertia_end_, constriction_, clamp_, effort_})
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &PsoPanel::settingsChanged);
  for (QComboBox* box : {cloud_x_, cloud_y_})
    connect(box, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
      redrawCloud();
      Q_EMIT settingsChanged();
    });
  for (QSpinBox* box : {particles_, iterations_, seed_, threads_, stall_, samples_})
    connect(box, qOverload<int>(&QSpinBox::valueChanged), this, &PsoPanel::settingsChanged);
  connect(table_, &QTableWidget::itemChanged, this, &PsoPanel::settingsChanged);
  connect(joint_, &QListWidget::itemChanged, this, &PsoPanel::settingsChanged);
  setRequest(TuningRequest{});
  setCloudAxes(Session{}.cloud);  // k1 × k2 unless a session says otherwise
}

TuningRequest PsoPanel::request() const {
  TuningRequest r;
  r.optimiser = optimisers()[static_cast<std::size_t>(optimiser_->currentIndex())].name;
  r.optimiser_options = shownOptions();
  r.polish.method = polishMethods()[static_cast<std::size_t>(polish_->currentIndex())].name;
  r.polish.share = exactOr(polish_share_, given_share_);  // as the request set it until edited
  r.polish.initial_step = polish_step_;
  r.preset = kPsoPresets[static_cast<std::size_t>(preset_->currentIndex())].preset;
  r.pso = kept_;  // the options without a box here (velocity clamp, boundary, topology) stay as set
  r.tuning.objective = objectives()[static_cast<std::size_t>(objective_->currentIndex())].name;
  r.tuning.effort_weight = exactOr(effort_, given_effort_);
  r.pso.particles = static_cast<std::size_t>(particles_->value());
  r.pso.iterations = static_cast<std::size_t>(iterations_->value());
  r.seed = static_cast<std::uint64_t>(seed_->value());
  r.pso.threads = static_cast<std::size_t>(threads_->value());
  r.pso.c1 = c1_->value();
  r.pso.c2 = c2_->value();
  r.pso.inertia = inertia_->value();
  r.pso.inertia_end = inertia_end_->value();
  r.pso.constriction = constriction_->value();
  r.pso.velocity_clamp = exactOr(clamp_, kept_.velocity_clamp);
  r.pso.stall_iterations = static_cast<std::size_t>(stall_->value());
  const QString robust = robust_->currentText();
  r.tuning.robust.mode = robust == "mean"    ? RobustMode::Mean
                         : robust == "worst" ? RobustMode::Worst
                         : robust == "cvar"  ? RobustMode::Cvar
                                             : RobustMode::Nominal;
  r.tuning.robust.level = level_->value();
  r.tuning.robust.samples = static_cast<std::size_t>(samples_->value());
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    r.tuning.mask[i] = table_->item(static_cast<int>(i), 0)->checkState() == Qt::Checked;
    r.tuning.bounds.lower[i] = lower_[i]->value();
    r.tuning.bounds.upper[i] = upper_[i]->value();
  }
  for (int i = 0; i < joint_->count(); ++i)
    if (joint_->item(i)->checkState() == Qt::Checked && !joint_->item(i)->isHidden())
      r.joint_with.push_back(joint_->item(i)->text().toStdString());
  return r;
}

std::array<std::size_t, 2> PsoPanel::cloudAxes() const {
  return {static_cast<std::size_t>(cloud_x_->currentIndex()), static_cast<std::size_t>(cloud_y_->currentIndex())};
}

void PsoPanel::setCloudAxes(const std::array<std::size_t, 2>& axes) {
  {
    const QSignalBlocker bx(cloud_x_), by(cloud_y_);
    cloud_x_->setCurrentIndex(static_cast<int>(axes[0]));
    cloud_y_->setCurrentIndex(static_cast<int>(axes[1]));
  }
  redrawCloud();
}

void PsoPanel::setRequest(const TuningRequest& r) {
  kept_ = r.pso;
  const PsoOptions& options = r.pso;
  const TuningOptions& s = r.tuning;
  const QSignalBlocker b0(this);
  std::vector<std::unique_ptr<QSignalBlocker>> blockers;
  for (QObject* o : std::initializer_list<QObject*>{preset_, objective_, particles_, iterations_, seed_, threads_, table_,
                                                     joint_, cloud_x_, cloud_y_, c1_, c2_, inertia_, inertia_end_,
                                                     constriction_, clamp_, stall_, robust_, level_, samples_, optimiser_,
                                                     polish_, polish_share_, effort_})
    blockers.push_back(std::make_unique<QSignalBlocker>(o));
  effort_->setValue(s.effort_weight);
  given_effort_ = s.effort_weight;
  optimiser_->setCurrentText(QString::fromStdString(r.optimiser));
  polish_->setCurrentText(QString::fromStdString(r.polish.method));
  polish_share_->setValue(r.polish.share);
  given_share_ = r.polish.share;
  polish_step_ = r.polish.initial_step;
  edited_options_.clear();
  showOptimiserOptions(r.optimiser_options);
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    blockers.push_back(std::make_unique<QSignalBlocker>(lower_[i]));
    blockers.push_back(std::make_unique<QSignalBlocker>(upper_[i]));
  }
  preset_->setCurrentText(QString::fromStdString(presetName(r.preset)));
  objective_->setCurrentText(QString::fromStdString(s.objective));
  particles_->setValue(static_cast<int>(options.particles));
  iterations_->setValue(static_cast<int>(options.iterations));
  seed_->setValue(static_cast<int>(r.seed));
  threads_->setValue(static_cast<int>(options.threads));
  c1_->setValue(options.c1);
  c2_->setValue(options.c2);
  inertia_->setValue(options.inertia);
  inertia_end_->setValue(options.inertia_end);
  constriction_->setValue(options.constriction);
  clamp_->setValue(options.velocity_clamp);
  stall_->setValue(static_cast<int>(options.stall_iterations));
  const RobustOptions& ro = s.robust;
  robust_->setCurrentIndex(ro.mode == RobustMode::Mean ? 1 : ro.mode == RobustMode::Worst ? 2 : ro.mode == RobustMode::Cvar ? 3 : 0);
  level_->setValue(ro.level);
  samples_->setValue(static_cast<int>(ro.samples));
  level_->setEnabled(ro.mode == RobustMode::Cvar && robust_->isEnabled());
  samples_->setEnabled(ro.on() && robust_->isEnabled());
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    table_->item(static_cast<int>(i), 0)->setCheckState(s.mask[i] ? Qt::Checked : Qt::Unchecked);
    lower_[i]->setValue(s.bounds.lower[i]);
    upper_[i]->setValue(s.bounds.upper[i]);
  }
  for (int i = 0; i < joint_->count(); ++i) {
    const std::string name = joint_->item(i)->text().toStdString();
    const bool on = std::find(r.joint_with.begin(), r.joint_with.end(), name) != r.joint_with.end();
    joint_->item(i)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
}

void PsoPanel::setContext(const ControllerType& controller, const std::string& current_case) {
  current_case_ = current_case;
  used_ = controller.reads;
  const ParameterMask& used = used_;
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    const int r = static_cast<int>(i);
    table_->setRowHidden(r, i >= Gains::kCount && !used[i]);
    QTableWidgetItem* item = table_->item(r, 0);
    const QSignalBlocker block(table_);
    item->setFlags(used[i] ? (Qt::ItemIsUserCheckable | Qt::ItemIsEnabled) : Qt::ItemIsUserCheckable);
    lower_[i]->setEnabled(used[i]);
    upper_[i]->setEnabled(used[i]);
  }
  for (int i = 0; i < joint_->count(); ++i) joint_->item(i)->setHidden(joint_->item(i)->text().toStdString() == current_case);
}

OptionValues PsoPanel::shownOptions() const {
  // Only what differs from the defaults, as the files keep it; a value the box shows rounded
  // stays as it was given until the box is edited.
  OptionValues out;
  const OptimiserType& type = optimiserNamed(shown_optimiser_, "optimiser");
  for (std::size_t k = 0; k < option_boxes_.size() && k < type.options.size(); ++k) {
    const OptionSpec& spec = type.options[k];
    const double value = exactOr(option_boxes_[k], optionValue(type.options, shown_values_, spec.name));
    if (value != spec.default_value) out[spec.name] = value;
  }
  return out;
}

void PsoPanel::showOptimiserOptions(const OptionValues& values) {
  for (QDoubleSpinBox* box : option_boxes_) delete box;
  option_boxes_.clear();
  for (QLabel* label : option_labels_) delete label;
  option_labels_.clear();
  const OptimiserType& type = optimisers()[static_cast<std::size_t>(optimiser_->currentIndex())];
  shown_optimiser_ = type.name;
  shown_values_ = values;
  for (const OptionSpec& spec : type.options) {
    auto* box = new NumberBox(options_group_);
    // A small value (sigma0 from 1e-6) is shown in scientific notation; a count takes whole numbers.
    box->setShownDecimals(spec.integer ? 0 : 4);
    box->setWholeNumbers(spec.integer);
    box->setRange(spec.lower, spec.upper);
    box->setSingleStep(spec.integer ? 1.0 : 0.05);
    box->setValue(optionValue(type.options, values, spec.name));
    box->setToolTip(QString::fromStdString(spec.description));
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &PsoPanel::settingsChanged);
    const int k = static_cast<int>(option_boxes_.size());
    auto* label = new QLabel(QString::fromStdString(spec.name), options_group_);
    label->setToolTip(box->toolTip());
    // Two a row: three of CMA-ES's or DE's made the panel wider than the dock at 1366 × 768, which
    // cut the rows below it off (issue 27).
    options_form_->addWidget(label, k / 2, (k % 2) * 2);
    options_form_->addWidget(box, k / 2, (k % 2) * 2 + 1);
    option_labels_.push_back(label);
    option_boxes_.push_back(box);
  }
  options_group_->setTitle(QString::fromStdString(type.name + " options"));
  options_group_->setVisible(!type.options.empty());
  enableForOptimiser(running_);
}

void PsoPanel::enableForOptimiser(bool running) {
  // The swarm's boxes are pso's options; another optimiser has its own group above them.
  const OptimiserType& type = optimiserNamed(optimiser_->currentText().toStdString(), "optimiser");
  const bool pso = type.uses_pso_options;
  for (QWidget* w : std::initializer_list<QWidget*>{preset_, particles_, iterations_, c1_, c2_, inertia_, inertia_end_,
                                                     constriction_, clamp_, stall_})
    w->setEnabled(!running && pso);
  for (QDoubleSpinBox* box : option_boxes_) box->setEnabled(!running);
  optimiser_->setEnabled(!running);
  polish_->setEnabled(!running);
  polish_share_->setEnabled(!running && polish_->currentText() != "none");
  start_->setText("Start " + QString::fromStdString(type.shownTitle()));
}

void PsoPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // Side by side when each gets kSideBySideWidth. Their least width stays below what the other
  // rows need, so that the choice never widens the panel (a panel in a scroll area would then be
  // cut instead of resized).
  const bool side_by_side = width() >= 2 * kSideBySideWidth + 40;
  plots_->setDirection(side_by_side ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom);
}

void PsoPanel::setRunning(bool running) {
  running_ = running;
  start_->setEnabled(!running);
  stop_->setEnabled(running);
  for (QWidget* w : std::initializer_list<QWidget*>{objective_, seed_, threads_, table_, joint_, robust_, effort_})
    w->setEnabled(!running);
  enableForOptimiser(running);
  level_->setEnabled(!running && robust_->currentText() == "cvar");
  samples_->setEnabled(!running && robust_->currentText() != "nominal");
  if (running) {
    apply_->setEnabled(false);
    // pso plans its iterations; another optimiser's count comes with the first generation.
    const bool pso = optimiserNamed(optimiser_->currentText().toStdString(), "optimiser").uses_pso_options;
    progress_->setRange(0, pso ? iterations_->value() : 1);
    progress_->setValue(0);
    status_->setText("starting…");
    convergence_->setOptimiser(optimiser_->currentText().toStdString());
    convergence_->setHistory({}, kDivergedScore, objective_->currentText());
    last_ = TuningSnapshot{};
    redrawCloud();
  }
}

void PsoPanel::showSnapshot(const TuningSnapshot& s) {
  last_ = s;
  progress_->setRange(0, static_cast<int>(s.total_iterations));
  progress_->setValue(static_cast<int>(s.iteration));
  status_->setText(QString("%1: iteration %2/%3 · %4 evaluations · best %5 · ETA %6 s")
                       .arg(QString::fromStdString(s.label))
                       .arg(s.iteration)
                       .arg(s.total_iterations)
                       .arg(s.evaluations)
                       .arg(fitnessLabel(s.best_fitness))
                       .arg(s.eta_s, 0, 'f', 1));
  showBest(s.best);
  convergence_->setHistory(s.history, kDivergedScore, objective_->currentText());
  redrawCloud();
}

void PsoPanel::showFinished(const TuningRecord& record) {
  const OptimiserResult& r = record.result;
  status_->setText(QString("%1 %2 after %3 iterations, %4 evaluations in %5 s · best %6%7")
                       .arg(QString::fromStdString(record.label))
                       .arg(QString::fromStdString(statusName(r.status)))
                       .arg(r.history.size())
                       .arg(r.evaluations)
                       .arg(r.elapsed_s, 0, 'f', 2)
                       .arg(fitnessLabel(r.best_fitness))
                       .arg(r.failed_evaluations ? QString(" · %1 evaluations failed").arg(r.failed_evaluations) : QString()));
  showBest(record.best);
  apply_->setEnabled(!r.history.empty());
  setRunning(false);
  progress_->setRange(0, static_cast<int>(record.planned_iterations));
  progress_->setValue(static_cast<int>(r.history.size()));
}

void PsoPanel::showFailure(const QString& message) {
  setRunning(false);
  status_->setText("not started: " + message);
}

void PsoPanel::showBest(const ControllerParams& best) {
  // Five significant digits to read; the exact values (what Apply uses) in the tooltip.
  QStringList shown;
  const ParameterMask& used = used_;
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i)
    if (used[i]) shown << paramName(i) + " = " + QString::number(best.get(i), 'g', 5);
  best_->setText("best: " + shown.join(", "));
  best_->setToolTip(QString::fromStdString(parametersText(best, used)));
}

QString PsoPanel::statusText() const { return status_->text(); }

std::size_t PsoPanel::cloudPoints() const { return cloud_->points(); }
QwtPlot* PsoPanel::cloudPlot() const { return cloud_->plot(); }

void PsoPanel::redrawCloud() {
  const std::size_t xi = static_cast<std::size_t>(cloud_x_->currentIndex());
  const std::size_t yi = static_cast<std::size_t>(cloud_y_->currentIndex());
  // The search box of the two parameters, so that the swarm is seen contracting inside it.
  const GainBounds& b = request().tuning.bounds;
  cloud_->setAxes(paramName(xi), b.lower[xi], b.upper[xi], paramName(yi), b.lower[yi], b.upper[yi]);
  // Coordinates of the chosen parameters in the tuned point; a parameter not tuned sits at its value.
  const auto coordinate = [&](const Point& p, std::size_t param) {
    for (std::size_t d = 0; d < last_.tuned.size(); ++d)
      if (last_.tuned[d] == param && d < p.size()) return p[d];
    return last_.best.get(param);
  };
  QVector<QPointF> points;
  for (const Point& p : last_.positions) points.append({coordinate(p, xi), coordinate(p, yi)});
  std::optional<QPointF> best;
  if (!last_.global_best.empty()) best = QPointF(coordinate(last_.global_best, xi), coordinate(last_.global_best, yi));
  cloud_->setCloud(points, best);
}

}  // namespace wmr::ui
