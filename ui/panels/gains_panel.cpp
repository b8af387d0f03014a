#include "panels/gains_panel.hpp"

#include <algorithm>
#include <cmath>

#include <QDoubleSpinBox>
#include <QColor>
#include <QFont>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include "tuning/tuning_problem.hpp"

namespace wmr::ui {

SliderScale SliderScale::forRange(double lower, double upper) {
  return {lower, upper, lower > 0.0 && upper / lower >= 100.0};
}

double SliderScale::valueAt(int position) const {
  const double f = std::clamp(position, 0, kSteps) / static_cast<double>(kSteps);
  if (log) return lower * std::pow(upper / lower, f);
  return lower + f * (upper - lower);
}

int SliderScale::positionOf(double value) const {
  double f = 0.0;
  if (log)
    f = value <= lower ? 0.0 : std::log(value / lower) / std::log(upper / lower);
  else
    f = (value - lower) / (upper - lower);
  return static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSteps));
}

namespace {
/// The slider of a parameter: its search range in kParameters, on the table's scale.
SliderScale defaultScale(std::size_t i) {
  const ParameterSpec& p = kParameters[i];
  SliderScale scale = SliderScale::forRange(p.search_lower, p.search_upper);
  scale.log = p.slider == ScaleKind::Log && p.search_lower > 0.0;
  return scale;
}

QString utf8(std::string_view text) { return QString::fromUtf8(text.data(), static_cast<int>(text.size())); }

QString tooltipFor(std::size_t i) {
  const ParameterSpec& p = kParameters[i];
  return utf8(p.label) + " [" + utf8(p.unit) + "]: " + utf8(p.description);
}

QString scoreText(const CaseRun* r, double TrackingMetrics::*field) {
  if (r == nullptr) return "–";
  if (r->summary.status != RunStatus::Ok)
    return "diverged at " + QString::number(r->summary.diverged_at_s.value_or(0.0), 'f', 2) + " s";
  return QString::number(r->summary.metrics.*field, 'e', 3);
}
}  // namespace

GainsPanel::GainsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* grid = new QGridLayout();
  layout->addLayout(grid);
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    Row& row = rows_[i];
    const int r = static_cast<int>(i);
    row.scale = defaultScale(i);
    row.label = new QLabel(utf8(kParameters[i].label), this);
    row.label->setToolTip(tooltipFor(i));
    row.slider = new QSlider(Qt::Horizontal, this);
    row.slider->setRange(0, SliderScale::kSteps);
    row.slider->setObjectName(QString("slider-%1").arg(kParameters[i].name.data()));
    row.slider->setToolTip(tooltipFor(i) + (row.scale.log ? " (log scale)" : ""));
    row.spin = new QDoubleSpinBox(this);
    row.spin->setDecimals(5);
    if (kParameters[i].unit != "-") row.spin->setSuffix(" " + utf8(kParameters[i].unit));  // Kp and the orders have none
    row.spin->setKeyboardTracking(false);
    // The parameter's own rule, as far as a box can hold it.
    switch (kParameters[i].rule) {
      case ValueRule::Finite: row.spin->setRange(-1e6, 1e6); break;
      case ValueRule::NonNegative: row.spin->setRange(0.0, 1e6); break;
      case ValueRule::Positive: row.spin->setRange(1e-5, 1e6); break;
      case ValueRule::FractionalOrder: row.spin->setRange(0.01, 1.99); break;
    }
    row.spin->setSingleStep(row.scale.log ? 0.1 : (row.scale.upper - row.scale.lower) / 100.0);
    row.spin->setObjectName(QString("spin-%1").arg(kParameters[i].name.data()));
    row.range = new QLabel(row.scale.log ? "log" : "", this);
    row.range->setToolTip(QString("slider range %1 … %2%3; the box takes any valid value")
                              .arg(row.scale.lower)
                              .arg(row.scale.upper)
                              .arg(row.scale.log ? ", logarithmic" : ""));
    row.range->setStyleSheet("color: grey");
    grid->addWidget(row.label, r, 0);
    grid->addWidget(row.slider, r, 1);
    grid->addWidget(row.spin, r, 2);
    grid->addWidget(row.range, r, 3);
    connect(row.slider, &QSlider::valueChanged, this, [this, i](int position) {
      const QSignalBlocker block(rows_[i].spin);
      values_.set(i, rows_[i].scale.valueAt(position));
      rows_[i].spin->setValue(values_.get(i));
      Q_EMIT paramsChanged();
    });
    connect(row.spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, i](double value) {
      const QSignalBlocker block(rows_[i].slider);
      values_.set(i, value);
      rows_[i].slider->setValue(rows_[i].scale.positionOf(value));
      Q_EMIT paramsChanged();
    });
  }
  grid->setColumnStretch(1, 1);

  auto* buttons = new QHBoxLayout();
  auto* reset = new QPushButton("Reset gains", this);
  reset->setToolTip("Back to the gains of the scenario as loaded");
  pin_ = new QPushButton("Pin as baseline", this);
  pin_->setToolTip("Keep this run drawn as a ghost in every plot for A/B comparison (Ctrl+B)");
  unpin_ = new QPushButton("Unpin", this);
  unpin_->setEnabled(false);
  buttons->addWidget(reset);
  buttons->addWidget(pin_);
  buttons->addWidget(unpin_);
  layout->addLayout(buttons);
  connect(reset, &QPushButton::clicked, this, &GainsPanel::resetRequested);
  connect(pin_, &QPushButton::clicked, this, &GainsPanel::pinRequested);
  connect(unpin_, &QPushButton::clicked, this, &GainsPanel::unpinRequested);

  scores_ = new QTableWidget(6, 4, this);
  scores_->setHorizontalHeaderLabels({"this run", "paper", "baseline", "p95"});
  scores_->setVerticalHeaderLabels({"MSE x", "MSE y", "MSE θ", "ITAE", "saturated", "diverged"});
  scores_->setToolTip("MSE x, y [m²] and θ [rad²]: means over the samples k = 0 … N (docs/model.md §7); ITAE = Σ t_k (|x_r − x| + |y_r − y| + |e3|) T0, the PSO objective of section 4; saturated: the share of samples whose torque the drive's limits clamped (with the Plant panel's actuator limits on, docs/model.md §10); p95 sampled: the 95th percentile over the Uncertainty panel's robots that did not diverge, and the share of them that diverged (docs/model.md §11)");
  scores_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  scores_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  scores_->setFont(QFont("DejaVu Sans", 8));
  scores_->setWordWrap(false);
  scores_->setFixedHeight(scores_->verticalHeader()->length() + scores_->horizontalHeader()->height() + 4);
  layout->addWidget(scores_);
  layout->addStretch(1);
  showScores(nullptr, nullptr);
  showPopulation(nullptr, false);
}

void GainsPanel::setParams(const ControllerParams& params) {
  values_ = params;
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    const QSignalBlocker a(rows_[i].spin), b(rows_[i].slider);
    rows_[i].spin->setValue(params.get(i));
    rows_[i].slider->setValue(rows_[i].scale.positionOf(params.get(i)));
  }
}

ControllerParams GainsPanel::params() const { return values_; }

void GainsPanel::setController(const ControllerType& controller) {
  const ParameterMask& used = controller.reads;
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    Row& row = rows_[i];
    // The seven gains stay in view (greyed out when unused); a group's parameters only for its controllers.
    const bool fractional = i >= Gains::kCount;
    for (QWidget* w : {static_cast<QWidget*>(row.label), static_cast<QWidget*>(row.slider), static_cast<QWidget*>(row.spin),
                       static_cast<QWidget*>(row.range)}) {
      w->setEnabled(used[i]);
      if (fractional) w->setVisible(used[i]);
    }
  }
}

void GainsPanel::showScores(const CaseRun* run, const CaseRun* baseline) {
  double TrackingMetrics::*const fields[4] = {&TrackingMetrics::mse_x, &TrackingMetrics::mse_y, &TrackingMetrics::mse_theta,
                                              &TrackingMetrics::itae};
  const auto set = [this](int r, int c, const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    scores_->setItem(r, c, item);
  };
  for (int r = 0; r < 4; ++r) {
    set(r, 0, scoreText(run, fields[r]));
    set(r, 2, scoreText(baseline, fields[r]));
    QString paper = "–";
    if (run && run->scenario.paper_mse && r < 3) {
      const ChannelValues& m = *run->scenario.paper_mse;
      const double theirs = r == 0 ? m.x : r == 1 ? m.y : m.theta;
      paper = QString::number(theirs, 'e', 3);
      // Green where this run beats the paper's number, dark red where it does not.
      if (run->summary.status == RunStatus::Ok) {
        const bool better = run->summary.metrics.*fields[r] <= theirs;
        scores_->item(r, 0)->setForeground(better ? QColor(0, 120, 40) : QColor(170, 30, 30));
        scores_->item(r, 0)->setToolTip(better ? "at or below the paper's MSE" : "above the paper's MSE");
      }
    }
    set(r, 1, paper);
  }
  // The share of samples in saturation, where the plant has drive limits ("–" where it has none).
  const auto saturation = [](const CaseRun* r) -> QString {
    if (r == nullptr || !r->scenario.plant.actuator) return "–";
    return QString::number(100.0 * r->summary.saturationFraction(), 'f', 1) + " %" +
           (r->summary.status == RunStatus::Ok ? "" : " (diverged)");
  };
  set(4, 0, saturation(run));
  set(4, 1, "–");
  set(4, 2, saturation(baseline));
  unpin_->setEnabled(baseline != nullptr);
  for (int c = 0; c < 3; ++c) set(5, c, c == 0 && run ? (run->summary.status == RunStatus::Ok ? "no" : "yes") : "–");
}

void GainsPanel::showPopulation(const MonteCarloResult* mc, bool pending) {
  const auto set = [this](int r, const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    scores_->setItem(r, 3, item);
  };
  const QString none = pending ? "…" : "–";
  const std::optional<ScoreDistribution>* rows[] = {mc ? &mc->mse_x : nullptr, mc ? &mc->mse_y : nullptr,
                                                    mc ? &mc->mse_theta : nullptr, mc ? &mc->itae : nullptr};
  // More than 5 % of the robots lost: the 95th percentile over all of them is a diverged run, so
  // the column says so rather than show the p95 of those that survived.
  const bool lost = mc && mc->divergenceRate() > 0.05;
  for (int r = 0; r < 4; ++r) {
    if (!mc) {
      set(r, none);
      continue;
    }
    set(r, lost || !*rows[r] ? QString("diverged") : QString::number((*rows[r])->p95, 'e', 2));
    if (lost) {
      scores_->item(r, 3)->setForeground(QColor(170, 30, 30));
      scores_->item(r, 3)->setToolTip(QString("more than 5 % of the robots diverged; the p95 of the %1 that did not is %2")
                                          .arg(mc->size() - mc->diverged)
                                          .arg(*rows[r] ? QString::number((*rows[r])->p95, 'e', 3) : QString("–")));
    }
  }
  set(4, mc && mc->saturation ? QString::number(100.0 * mc->saturation->p95, 'f', 1) + " %" : none);
  set(5, mc ? QString::number(100.0 * mc->divergenceRate(), 'f', 1) + " %" : none);
  if (mc) {
    scores_->item(5, 3)->setToolTip(QString("%1 of %2 sampled robots diverged").arg(mc->diverged).arg(mc->size()));
    if (mc->diverged > 0) scores_->item(5, 3)->setForeground(QColor(170, 30, 30));
  }
  scores_->setHorizontalHeaderItem(3, new QTableWidgetItem(mc ? QString("p95 (%1)").arg(mc->size()) : QString("p95")));
}

}  // namespace wmr::ui
