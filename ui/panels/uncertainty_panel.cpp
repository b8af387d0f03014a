#include "panels/uncertainty_panel.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <QAbstractItemView>
#include <QComboBox>
#include <QLineEdit>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "panels/number_box.hpp"
#include "common/value_check.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "plots/plot_style.hpp"
#include "plots/study_plots.hpp"

namespace wmr::ui {

namespace {

enum Column { kKey, kKind, kValues, kColumns };
const QStringList kKinds = {"relative", "uniform", "normal"};
/// A distribution's entry in kKinds (the distribution column's combo box).
int kindIndex(Distribution::Kind kind) {
  return kind == Distribution::Kind::Relative ? 0 : kind == Distribution::Kind::Uniform ? 1 : 2;
}

QString numberText(double v) { return QString::fromStdString(formatNumber(v)); }

}  // namespace

UncertaintyPanel::UncertaintyPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("uncertainty-panel");
  auto* layout = new QVBoxLayout(this);
  group_ = new QGroupBox("Sample uncertain robots", this);
  group_->setCheckable(true);
  group_->setChecked(false);
  group_->setToolTip("On: every run is followed by the same gains on robots sampled from these distributions; the "
                     "plots draw the p5–p95 band of those runs behind the curves (docs/model.md §11)");
  auto* inner = new QVBoxLayout(group_);
  auto* form = new QFormLayout();
  samples_ = new IntegerBox(group_);
  samples_->setRange(1, static_cast<int>(kMaxSamples));
  samples_->setValue(64);
  samples_->setToolTip("How many robots are sampled: each setting or gain change re-simulates all of them (64 take "
                       "about as long as 32 single runs on two cores)");
  seed_ = new IntegerBox(group_);
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setValue(1);
  seed_->setToolTip("The same seed draws the same robots (and their noise); another seed, another population");
  sampling_ = new QComboBox(group_);
  sampling_->addItems({"sobol", "lhs", "random"});
  sampling_->setToolTip("sobol: low-discrepancy points (Boost.Random), shifted by the seed; lhs: Latin hypercube; "
                        "random: independent values");
  form->addRow("robots", samples_);
  form->addRow("seed", seed_);
  form->addRow("sampling", sampling_);
  inner->addLayout(form);

  table_ = new QTableWidget(0, kColumns, group_);
  table_->setObjectName("uncertainty-table");
  table_->setHorizontalHeaderLabels({"setting", "distribution", "values"});
  table_->horizontalHeader()->setSectionResizeMode(kKey, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(kKind, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(kValues, QHeaderView::Interactive);
  table_->setColumnWidth(kValues, 90);
  table_->verticalHeader()->setVisible(false);
  table_->setMinimumHeight(150);
  // The table scrolls sideways rather than widening the dock (a long key or a new row would).
  table_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  table_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustIgnored);
  table_->setFont(QFont("DejaVu Sans", 8));
  inner->addWidget(table_);
  auto* hint = new QLabel("values — relative: ± fraction of the nominal value (0.2) · uniform: lower upper "
                          "(0.001 0.003) · normal: σ around the nominal value, optionally lower upper to truncate "
                          "(0.05 or 0.05 -0.1 0.1)", group_);
  hint->setWordWrap(true);
  hint->setStyleSheet("color: #555;");
  inner->addWidget(hint);
  auto* buttons = new QHBoxLayout();
  add_ = new QPushButton("Add", this);
  add_->setToolTip("Another uncertain setting: the plant's mass, or the first number no row has yet, ±20 % to start with");
  remove_ = new QPushButton("Remove", this);
  remove_->setToolTip("Remove the selected setting");
  realistic_ = new QPushButton("Realistic", this);
  realistic_->setToolTip("The study of docs/uncertainty.md: mass and inertia ±20 %, wheel radius ±3 %, the start pose within 1 cm "
                         "and 0.02 rad (share/uncertainty/realistic.json)");
  buttons->addWidget(add_);
  buttons->addWidget(remove_);
  buttons->addWidget(realistic_);
  layout->addWidget(group_);
  layout->addLayout(buttons);  // outside the group: they work (and switch it on) while it is off
  error_ = new QLabel(group_);
  error_->setObjectName("uncertainty-error");
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #a01010;");
  error_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  error_->hide();
  inner->addWidget(error_);
  status_ = new QLabel(group_);
  status_->setObjectName("uncertainty-status");
  status_->setWordWrap(true);
  inner->addWidget(status_);
  distribution_ = new DistributionWidget(this);
  distribution_->setObjectName("uncertainty-distribution");
  distribution_->setMinimumHeight(220);
  useScreenFonts(*distribution_->plot());
  distribution_->hide();
  layout->addWidget(distribution_);
  layout->addStretch(1);

  const auto changed = [this] {
    if (!showing_) Q_EMIT edited();
  };
  connect(group_, &QGroupBox::toggled, this, changed);
  connect(samples_, qOverload<int>(&QSpinBox::valueChanged), this, changed);
  connect(seed_, qOverload<int>(&QSpinBox::valueChanged), this, changed);
  connect(sampling_, qOverload<int>(&QComboBox::currentIndexChanged), this, changed);
  connect(table_, &QTableWidget::itemChanged, this, changed);
  connect(add_, &QPushButton::clicked, this, [this] {
    // The plant's mass first, then the first key no row has yet.
    std::vector<std::string> candidates{"plant.robot.mass_kg"};
    candidates.insert(candidates.end(), keys_.begin(), keys_.end());
    std::string key = candidates.front();
    for (const std::string& k : candidates) {
      bool used = false;
      for (int r = 0; r < table_->rowCount(); ++r)
        used = used || static_cast<QComboBox*>(table_->cellWidget(r, kKey))->currentText().toStdString() == k;
      if (!used) {
        key = k;
        break;
      }
    }
    UncertainParameter p{key, {}};
    p.distribution.fraction = 0.2;
    {
      const QSignalBlocker block(table_);
      addRow(p);
    }
    table_->scrollToBottom();
    table_->setCurrentCell(table_->rowCount() - 1, kValues);
    const QSignalBlocker block(group_);
    group_->setChecked(true);
    if (!showing_) Q_EMIT edited();
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    const int row = table_->currentRow() >= 0 ? table_->currentRow() : table_->rowCount() - 1;
    if (row < 0) return;
    table_->removeRow(row);
    if (!showing_) Q_EMIT edited();
  });
  connect(realistic_, &QPushButton::clicked, this, [this] {
    show(uncertaintyFromJson(parseJsonText(realisticUncertaintyJson())));
    group_->setChecked(true);
    Q_EMIT edited();
  });
}

void UncertaintyPanel::setScenario(const Scenario& scenario) {
  keys_ = uncertainKeys(scenario);
  show(scenario.uncertainty);
}

void UncertaintyPanel::show(const std::optional<UncertaintySettings>& u) {
  showing_ = true;
  const QSignalBlocker block(table_);
  table_->setRowCount(0);
  originals_.clear();
  shown_ = u;
  group_->setChecked(u.has_value());
  if (u) {
    // A value a box cannot hold is shown clamped and handed on exactly while the box is untouched.
    samples_->setValue(static_cast<int>(std::min<std::size_t>(u->samples, static_cast<std::size_t>(samples_->maximum()))));
    seed_->setValue(static_cast<int>(std::min<std::uint64_t>(u->seed, static_cast<std::uint64_t>(seed_->maximum()))));
    sampling_->setCurrentText(QString::fromStdString(std::string(samplingName(u->sampling))));
    for (const UncertainParameter& p : u->parameters) addRow(p);
  }
  showing_ = false;
}

void UncertaintyPanel::addRow(const UncertainParameter& p) {
  const int row = table_->rowCount();
  table_->insertRow(row);
  auto* key = new QComboBox(table_);
  key->setEditable(true);
  for (const std::string& k : keys_) key->addItem(QString::fromStdString(k));
  key->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  key->setMinimumContentsLength(8);
  // The list shows every key whole, however narrow the cell: elided in the middle, the keys of
  // one part ("plan...s_kg", "plan...kgm2") could not be told apart.
  key->view()->setTextElideMode(Qt::ElideNone);
  key->view()->setMinimumWidth(key->view()->sizeHintForColumn(0) + key->view()->verticalScrollBar()->sizeHint().width() + 8);
  key->setCurrentText(QString::fromStdString(p.key));
  // A key too long for its cell shows its start, not its end: "robot.mass_kg" is another setting
  // than "plant.robot.mass_kg" (issue 27); the tooltip has it whole.
  const auto show_start = [key] { key->lineEdit()->setCursorPosition(0); };
  QMetaObject::invokeMethod(key, show_start, Qt::QueuedConnection);
  connect(key, &QComboBox::currentTextChanged, this, [key, show_start] {
    // After the combo has done with the text (it puts the cursor at the end once more).
    if (!key->lineEdit()->hasFocus()) QMetaObject::invokeMethod(key, show_start, Qt::QueuedConnection);
  });
  connect(key->lineEdit(), &QLineEdit::editingFinished, this, show_start);
  const auto tip = [key] {
    key->setToolTip(key->currentText() + "\n\nA number of the scenario; plant.robot.* is the simulated robot alone (the "
                    "controller keeps the nominal model, and a plant without its own robot starts from the nominal "
                    "values), robot.* changes both");
  };
  tip();
  connect(key, &QComboBox::currentTextChanged, this, tip);
  table_->setCellWidget(row, kKey, key);
  auto* kind = new QComboBox(table_);
  kind->addItems(kKinds);
  kind->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  const Distribution& d = p.distribution;
  kind->setCurrentIndex(kindIndex(d.kind));
  table_->setCellWidget(row, kKind, kind);
  QString values;
  switch (d.kind) {
    case Distribution::Kind::Relative: values = numberText(d.fraction); break;
    case Distribution::Kind::Uniform: values = numberText(*d.lower) + " " + numberText(*d.upper); break;
    case Distribution::Kind::Normal:
      values = numberText(d.sigma);
      if (d.lower || d.upper)
        values += " " + (d.lower ? numberText(*d.lower) : QString("-inf")) + " " + (d.upper ? numberText(*d.upper) : QString("inf"));
      break;
  }
  auto* item = new QTableWidgetItem(values);
  // The distribution as read (a normal's mean has no column): handed on exactly while the row
  // still shows it.
  item->setData(Qt::UserRole, values);
  item->setData(Qt::UserRole + 1, static_cast<int>(originals_.size()));
  originals_.push_back(p);
  table_->setItem(row, kValues, item);
  relabel(row);
  const auto changed = [this] {
    if (!showing_) Q_EMIT edited();
  };
  connect(key, &QComboBox::currentTextChanged, this, changed);
  connect(kind, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, kind, changed] {
    for (int r = 0; r < table_->rowCount(); ++r)
      if (table_->cellWidget(r, kKind) == kind) relabel(r);
    changed();
  });
}

void UncertaintyPanel::relabel(int row) {
  const QString kind = static_cast<QComboBox*>(table_->cellWidget(row, kKind))->currentText();
  const QString tip = kind == "relative" ? "± fraction of the nominal value: 0.2 is ±20 %"
                      : kind == "uniform" ? "lower upper, e.g. 0.001 0.003"
                                          : "σ (the mean is the nominal value), optionally followed by lower upper to "
                                            "truncate (-inf or inf for none): 0.05, or 0.05 -0.1 0.1";
  const QSignalBlocker block(table_);
  if (QTableWidgetItem* item = table_->item(row, kValues)) item->setToolTip(tip);
}

void UncertaintyPanel::setRow(int row, const QString& key, const QString& kind, const QString& values) {
  {
    const QSignalBlocker block(table_);
    showing_ = true;
    if (row >= table_->rowCount()) addRow({key.toStdString(), {}});
    static_cast<QComboBox*>(table_->cellWidget(row, kKey))->setCurrentText(key);
    static_cast<QComboBox*>(table_->cellWidget(row, kKind))->setCurrentText(kind);
    table_->item(row, kValues)->setText(values);
    showing_ = false;
  }
  Q_EMIT edited();
}

std::optional<UncertaintySettings> UncertaintyPanel::uncertainty() const {
  if (!group_->isChecked() || table_->rowCount() == 0) return std::nullopt;
  UncertaintySettings u;
  u.samples = static_cast<std::size_t>(samples_->value());
  u.seed = static_cast<std::uint64_t>(seed_->value());
  if (shown_) {
    if (static_cast<std::size_t>(samples_->value()) == std::min<std::size_t>(shown_->samples, static_cast<std::size_t>(samples_->maximum())))
      u.samples = shown_->samples;
    if (static_cast<std::uint64_t>(seed_->value()) == std::min<std::uint64_t>(shown_->seed, static_cast<std::uint64_t>(seed_->maximum())))
      u.seed = shown_->seed;
  }
  u.sampling = parseSamplingMethod(sampling_->currentText().toStdString(), "sampling");
  for (int r = 0; r < table_->rowCount(); ++r) {
    UncertainParameter p;
    p.key = static_cast<QComboBox*>(table_->cellWidget(r, kKey))->currentText().trimmed().toStdString();
    const QString kind = static_cast<QComboBox*>(table_->cellWidget(r, kKind))->currentText();
    const QTableWidgetItem* item = table_->item(r, kValues);
    const QString text = item ? item->text().trimmed() : QString();
    if (item && item->data(Qt::UserRole).toString() == text) {
      const UncertainParameter& original = originals_[static_cast<std::size_t>(item->data(Qt::UserRole + 1).toInt())];
      if (original.key == p.key && kKinds[kindIndex(original.distribution.kind)] == kind) {
        p.distribution = original.distribution;
        u.parameters.push_back(std::move(p));
        continue;
      }
    }
    const std::string where = "uncertainty row " + std::to_string(r + 1) + " (" + p.key + ")";
    std::vector<double> numbers;
    for (const QString& part : text.split(QRegularExpression("[\\s,;]+"), Qt::SkipEmptyParts)) {
      bool ok = false;
      double v = part.toDouble(&ok);
      if (part == "inf" || part == "+inf") v = HUGE_VAL, ok = true;
      if (part == "-inf") v = -HUGE_VAL, ok = true;
      if (!ok || std::isnan(v)) throwInvalid(where, "numbers", "'" + part.toStdString() + "'");
      numbers.push_back(v);
    }
    const auto finite = [&](double v) {
      if (!std::isfinite(v)) throwInvalid(where, "a finite number", "'" + text.toStdString() + "'");
      return v;
    };
    Distribution& d = p.distribution;
    if (kind == "relative") {
      if (numbers.size() != 1) throwInvalid(where, "one number, the ± fraction (0.2)", "'" + text.toStdString() + "'");
      d.kind = Distribution::Kind::Relative;
      d.fraction = finite(numbers[0]);
    } else if (kind == "uniform") {
      if (numbers.size() != 2) throwInvalid(where, "two numbers, lower upper", "'" + text.toStdString() + "'");
      d.kind = Distribution::Kind::Uniform;
      d.lower = finite(numbers[0]);
      d.upper = finite(numbers[1]);
    } else {
      if (numbers.size() != 1 && numbers.size() != 3)
        throwInvalid(where, "σ, or σ lower upper", "'" + text.toStdString() + "'");
      d.kind = Distribution::Kind::Normal;
      d.sigma = finite(numbers[0]);
      if (numbers.size() == 3) {
        if (std::isfinite(numbers[1])) d.lower = numbers[1];
        if (std::isfinite(numbers[2])) d.upper = numbers[2];
      }
    }
    u.parameters.push_back(std::move(p));
  }
  return u;
}

void UncertaintyPanel::showError(const QString& message) {
  // A key path is one long word: let it break after its dots, so that the label never widens
  // the dock.
  QString breakable = message;
  breakable.replace('.', QString(".") + QChar(0x200B));
  error_->setText(breakable);
  error_->setVisible(!message.isEmpty());
}

void UncertaintyPanel::showStatus(const QString& message) { status_->setText(message); }

void UncertaintyPanel::showDistribution(const MonteCarloResult* result) {
  distribution_->setVisible(result != nullptr);
  if (result) distribution_->setResult(*result);
}

}  // namespace wmr::ui
