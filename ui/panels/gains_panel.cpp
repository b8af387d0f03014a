#include "panels/gains_panel.hpp"

#include <algorithm>
#include <array>
#include <optional>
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

#include "panels/number_box.hpp"
#include "plots/figure_set.hpp"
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

/// A score of a run that did not diverge, or nothing.
std::optional<double> scoreOf(const CaseRun* r, double TrackingMetrics::*field) {
  if (r == nullptr || r->summary.status != RunStatus::Ok) return std::nullopt;
  return r->summary.metrics.*field;
}

/// Where each score row reads its value, and how it is printed.
struct ScoreField {
  double TrackingMetrics::*field;
  char format;
  int precision;
};
constexpr std::array<ScoreField, 7> kScoreFields = {{{&TrackingMetrics::mse_x, 'e', 3},
                                                     {&TrackingMetrics::mse_y, 'e', 3},
                                                     {&TrackingMetrics::mse_theta, 'e', 3},
                                                     {&TrackingMetrics::itae, 'g', 4},
                                                     {&TrackingMetrics::peak_v, 'g', 4},
                                                     {&TrackingMetrics::peak_omega, 'g', 4},
                                                     {&TrackingMetrics::peak_tau, 'g', 4}}};

QString scoreText(const CaseRun* r, const ScoreField& f) {
  if (r == nullptr) return "–";
  if (r->summary.status != RunStatus::Ok) return "diverged";
  return QString::number(r->summary.metrics.*f.field, f.format, f.precision);
}

/// (this − baseline) / baseline in %, signed, or nothing where either is missing or the base is 0.
std::optional<double> percentChange(std::optional<double> now, std::optional<double> base) {
  if (!now || !base || *base == 0.0 || !std::isfinite(*now) || !std::isfinite(*base)) return std::nullopt;
  return 100.0 * (*now - *base) / std::abs(*base);
}

QString percentText(double change) {
  // "+12.3 %", "−4.0 %", "0.0 %": one decimal, a real minus sign; from 100 % on none ("+161 %"),
  // so that the column is no wider than "−33.6 %" and leaves the scores their room.
  const QString number = QString::number(std::abs(change), 'f', std::abs(change) >= 99.95 ? 0 : 1);
  if (number == "0.0") return "0.0 %";
  return QString(change > 0 ? "+" : "−") + number + " %";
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
    row.spin = new NumberBox(this);
    setShownDecimals(row.spin, 5);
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

  scores_ = new QTableWidget(kScoreRows, kScoreColumns, this);
  scores_->setHorizontalHeaderLabels({"this run", "paper", "baseline", "Δ %", "p95"});
  scores_->setVerticalHeaderLabels({"MSE x", "MSE y", "MSE θ", "ITAE", "peak |v|", "peak |ω|", "peak |τ|", "saturated", "diverged"});
  const QStringList row_tips{"mean of (x_r − x)² over the samples k = 0 … N [m²] (docs/model.md §7)",
                             "mean of (y_r − y)² [m²]",
                             "mean of e3² [rad²]",
                             "Σ t_k (|x_r − x| + |y_r − y| + |e3|) T0, the PSO objective of section 4",
                             "the largest |v| over the samples [m/s]: how fast the gains drive the robot",
                             "the largest |ω| over the samples [rad/s]",
                             "the largest wheel torque |τ_r| or |τ_l| over the samples [N·m]",
                             "the share of samples whose torque the drive's limits clamped (with the Plant panel's actuator "
                             "limits on, docs/model.md §10)",
                             "whether the run diverged, and when"};
  for (int r = 0; r < kScoreRows; ++r) scores_->verticalHeaderItem(r)->setToolTip(row_tips[r]);
  scores_->setToolTip("The run's scores; the paper's MSE; with a baseline pinned, its scores and the change against it "
                      "(green: this run's is lower); with the Uncertainty panel on, the 95th percentile over its robots "
                      "that did not diverge and the share of them that diverged (docs/model.md §11). A diverged run has "
                      "no scores. Hover over a row's name for what it is.");
  scores_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  scores_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  // "−33.6 %" is narrower than "4.023e-03": the Δ column takes what it needs and the scores the
  // rest (four equal columns cut the scores to "4.023e-…" in a laptop's dock; tested).
  scores_->horizontalHeader()->setSectionResizeMode(kDelta, QHeaderView::ResizeToContents);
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

QTableWidgetItem* GainsPanel::setScore(int row, int column, const QString& text) {
  // The cell's item is kept and only its text, colour and tooltip change: a slider move repaints
  // the cells that changed, not the table.
  QTableWidgetItem* item = scores_->item(row, column);
  if (item == nullptr) {
    item = new QTableWidgetItem(text);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    scores_->setItem(row, column, item);
  }
  item->setText(text);
  item->setData(Qt::ForegroundRole, QVariant());
  item->setToolTip(QString());
  return item;
}

void GainsPanel::showScores(const CaseRun* run, const CaseRun* baseline) {
  const auto set = [this](int r, int c, const QString& text) { return setScore(r, c, text); };
  const QColor better(0, 120, 40), worse(170, 30, 30);
  const auto divergedTip = [](const CaseRun* r) {
    return r && r->summary.status != RunStatus::Ok
               ? QString("diverged at t = %1 s: no scores").arg(r->summary.diverged_at_s.value_or(0.0), 0, 'f', 2)
               : QString();
  };
  const auto delta = [&](int r, std::optional<double> now, std::optional<double> base) {
    QTableWidgetItem* item = set(r, kDelta, "–");
    if (const std::optional<double> change = percentChange(now, base)) {
      item->setText(percentText(*change));
      if (item->text() != "0.0 %") item->setForeground(*change < 0 ? better : worse);
    } else if (baseline) {
      item->setToolTip("no change to show: a run diverged, or the baseline's value is 0");
    }
  };
  for (int r = 0; r < static_cast<int>(kScoreFields.size()); ++r) {
    const ScoreField& f = kScoreFields[static_cast<std::size_t>(r)];
    set(r, kThisRun, scoreText(run, f))->setToolTip(divergedTip(run));
    set(r, kBaseline, scoreText(baseline, f))->setToolTip(divergedTip(baseline));
    delta(r, scoreOf(run, f.field), scoreOf(baseline, f.field));
    QString paper = "–";
    if (run && run->scenario.paper_mse && r <= kMseTheta) {
      const double theirs = (*run->scenario.paper_mse)[static_cast<std::size_t>(r)];  // kMseX … kMseTheta: channels 0 … 2
      paper = QString::number(theirs, 'e', 3);
      // Green where this run beats the paper's number, dark red where it does not.
      if (run->summary.status == RunStatus::Ok) {
        const bool at_or_below = run->summary.metrics.*f.field <= theirs;
        scores_->item(r, kThisRun)->setForeground(paperComparisonColour(run->summary.metrics.*f.field, theirs));
        scores_->item(r, kThisRun)->setToolTip(at_or_below ? "at or below the paper's MSE" : "above the paper's MSE");
      }
    }
    set(r, kPaper, paper);
  }
  // The share of samples in saturation, where the plant has drive limits ("–" where it has none).
  const auto saturation = [](const CaseRun* r) -> std::optional<double> {
    if (r == nullptr || !r->scenario.plant.actuator) return std::nullopt;
    return 100.0 * r->summary.saturationFraction();
  };
  const auto saturationText = [&](const CaseRun* r) -> QString {
    const std::optional<double> share = saturation(r);
    if (!share) return "–";
    return QString::number(*share, 'f', 1) + " %" + (r->summary.status == RunStatus::Ok ? "" : " (diverged)");
  };
  set(kSaturated, kThisRun, saturationText(run));
  set(kSaturated, kPaper, "–");
  set(kSaturated, kBaseline, saturationText(baseline));
  const bool both_ok = run && baseline && run->summary.status == RunStatus::Ok && baseline->summary.status == RunStatus::Ok;
  delta(kSaturated, both_ok ? saturation(run) : std::nullopt, both_ok ? saturation(baseline) : std::nullopt);
  const auto divergedText = [](const CaseRun* r) -> QString {
    if (r == nullptr) return "–";
    if (r->summary.status == RunStatus::Ok) return "no";
    return QString("at %1 s").arg(r->summary.diverged_at_s.value_or(0.0), 0, 'f', 2);
  };
  set(kDiverged, kThisRun, divergedText(run));
  set(kDiverged, kPaper, "–");
  set(kDiverged, kBaseline, divergedText(baseline));
  set(kDiverged, kDelta, "–");
  for (const CaseRun* r : {run, baseline})
    if (r && r->summary.status != RunStatus::Ok)
      scores_->item(kDiverged, r == run ? kThisRun : kBaseline)->setForeground(worse);
  unpin_->setEnabled(baseline != nullptr);
  scores_->setColumnHidden(kBaseline, baseline == nullptr);
  scores_->setColumnHidden(kDelta, baseline == nullptr);
  // The paper has MSE for its six cases only: no empty column for a user's path.
  scores_->setColumnHidden(kPaper, !(run && run->scenario.paper_mse));
}

void GainsPanel::showPopulation(const MonteCarloResult* mc, bool pending) {
  const auto set = [this](int r, const QString& text) { setScore(r, kP95, text); };
  const QString none = pending ? "…" : "–";
  const std::optional<ScoreDistribution>* rows[] = {mc ? &mc->mse_x : nullptr, mc ? &mc->mse_y : nullptr,
                                                    mc ? &mc->mse_theta : nullptr, mc ? &mc->itae : nullptr};
  // More than 5 % of the robots lost: the 95th percentile over all of them is a diverged run, so
  // the column says so rather than show the p95 of those that survived.
  const bool lost = mc && mc->divergenceRate() > 0.05;
  for (int r = 0; r <= kItae; ++r) {
    if (!mc) {
      set(r, none);
      continue;
    }
    set(r, lost || !*rows[r] ? QString("diverged") : QString::number((*rows[r])->p95, 'e', 2));
    if (lost) {
      scores_->item(r, kP95)->setForeground(QColor(170, 30, 30));
      scores_->item(r, kP95)->setToolTip(QString("more than 5 % of the robots diverged; the p95 of the %1 that did not is %2")
                                          .arg(mc->size() - mc->diverged)
                                          .arg(*rows[r] ? QString::number((*rows[r])->p95, 'e', 3) : QString("–")));
    }
  }
  set(kSaturated, mc && mc->saturation ? QString::number(100.0 * mc->saturation->p95, 'f', 1) + " %" : none);
  set(kDiverged, mc ? QString::number(100.0 * mc->divergenceRate(), 'f', 1) + " %" : none);
  if (mc) {
    scores_->item(kDiverged, kP95)->setToolTip(QString("%1 of %2 sampled robots diverged").arg(mc->diverged).arg(mc->size()));
    if (mc->diverged > 0) scores_->item(kDiverged, kP95)->setForeground(QColor(170, 30, 30));
  }
  scores_->setHorizontalHeaderItem(kP95, new QTableWidgetItem(mc ? QString("p95 (%1)").arg(mc->size()) : QString("p95")));
  // The peaks are not sampled (docs/model.md §11 reports the scores above and the saturation).
  for (int r = kPeakV; r <= kPeakTau; ++r) set(r, mc ? QString("–") : none);
  scores_->setColumnHidden(kP95, mc == nullptr && !pending);
}

}  // namespace wmr::ui
