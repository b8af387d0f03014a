#include "plots/study_plots.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <QBrush>
#include <QColor>
#include <QPen>
#include <QVBoxLayout>
#include <qwt_interval.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_histogram.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_textlabel.h>
#include <qwt_scale_engine.h>
#include <qwt_series_data.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include "plots/plot_style.hpp"
#include "tuning/optimisers.hpp"

namespace wmr::ui {

namespace {
/// A styled plot filling `owner`, with a logarithmic scale on `log_axis`.
QwtPlot* addLogPlot(QWidget* owner, int log_axis) {
  auto* layout = new QVBoxLayout(owner);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* plot = new QwtPlot(owner);
  layout->addWidget(plot);
  styleFigure(plot);
  plot->setAxisScaleEngine(log_axis, new QwtLogScaleEngine());
  return plot;
}
}  // namespace

DistributionWidget::DistributionWidget(QWidget* parent) : QWidget(parent), plot_(addLogPlot(this, QwtPlot::xBottom)) {
  title_ = "MSE over the sampled robots";
  setTexts(plot_, title_, "MSE [m² for x and y, rad² for θ]", "robots", "", true);
}

DistributionWidget::~DistributionWidget() = default;

void DistributionWidget::setResult(const MonteCarloResult& result) {
  plot_->detachItems(QwtPlotItem::Rtti_PlotHistogram, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotMarker, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotTextLabel, true);
  const std::size_t ok = result.size() - result.diverged;
  title_ = QString("MSE over %1 sampled robots").arg(result.size());
  if (result.diverged > 0) title_ += QString(" (%1 diverged, not shown)").arg(result.diverged);
  plot_->setTitle(plot_->legend() ? title_ : QString());
  double lo = 0.0, hi = 0.0;
  for (const RunSummary& r : result.runs) {
    if (r.status != RunStatus::Ok) continue;
    for (const double v : {r.metrics.mse_x, r.metrics.mse_y, r.metrics.mse_theta})
      if (v > 0.0) {
        lo = lo == 0.0 ? v : std::min(lo, v);
        hi = std::max(hi, v);
      }
  }
  if (ok == 0 || lo <= 0.0) {
    auto* label = new QwtPlotTextLabel();
    label->setText(QwtText(ok == 0 ? "every run diverged" : "every MSE is 0"));
    label->attach(plot_);
    plot_->replot();
    return;
  }
  // 40 bins, equal in log MSE, from just below the least value to just above the largest.
  const double a = std::log10(lo) - 0.05, b = std::log10(hi) + 0.05;
  constexpr int kBins = 40;
  const std::pair<QString, std::pair<QColor, double TrackingMetrics::*>> channels[] = {
      {"MSE x", {kBlue, &TrackingMetrics::mse_x}},
      {"MSE y", {kOrange, &TrackingMetrics::mse_y}},
      {"MSE θ", {QColor(20, 120, 60), &TrackingMetrics::mse_theta}}};
  const std::optional<ScoreDistribution>* p95s[] = {&result.mse_x, &result.mse_y, &result.mse_theta};
  for (std::size_t c = 0; c < 3; ++c) {
    const auto& [name, style] = channels[c];
    std::vector<double> counts(kBins, 0.0);
    for (const RunSummary& r : result.runs) {
      if (r.status != RunStatus::Ok) continue;
      const double v = r.metrics.*(style.second);
      if (!(v > 0.0)) continue;
      const int bin = std::clamp(static_cast<int>((std::log10(v) - a) / (b - a) * kBins), 0, kBins - 1);
      counts[static_cast<std::size_t>(bin)] += 1.0;
    }
    QVector<QwtIntervalSample> bins;
    for (int k = 0; k < kBins; ++k)
      bins.append(QwtIntervalSample(counts[static_cast<std::size_t>(k)], std::pow(10.0, a + (b - a) * k / kBins),
                                    std::pow(10.0, a + (b - a) * (k + 1) / kBins)));
    QColor fill = style.first;
    fill.setAlpha(110);
    auto* h = new QwtPlotHistogram(name);
    h->setSamples(bins);
    h->setBrush(fill);
    h->setPen(QPen(style.first, 1.0));
    h->setStyle(QwtPlotHistogram::Columns);
    h->attach(plot_);
    if (*p95s[c]) {
      auto* m = new QwtPlotMarker(name + " p95");
      m->setLineStyle(QwtPlotMarker::VLine);
      m->setLinePen(QPen(style.first, 1.5, Qt::DashLine));
      m->setXValue((*p95s[c])->p95);
      m->setItemAttribute(QwtPlotItem::Legend, c == 0);
      if (c == 0) m->setTitle("p95 of each");
      m->attach(plot_);
    }
  }
  plot_->setAxisAutoScale(QwtPlot::xBottom, true);
  plot_->setAxisAutoScale(QwtPlot::yLeft, true);
  plot_->replot();
}

void DistributionWidget::setTextVisible(bool visible) {
  setTexts(plot_, title_, "MSE [m² for x and y, rad² for θ]", "robots", "", visible);
}

ConvergenceWidget::ConvergenceWidget(QWidget* parent) : QWidget(parent), plot_(addLogPlot(this, QwtPlot::yLeft)) {
  setTexts(plot_, "PSO convergence", "iteration", "fitness", "", true);
  // Idle: plain axes until the first run (setHistory); the autoscaler's empty log range is 1e-100 … 1.
  plot_->setAxisScale(QwtPlot::xBottom, 0.0, 10.0);
  plot_->setAxisScale(QwtPlot::yLeft, 0.1, 10.0);
}

ConvergenceWidget::~ConvergenceWidget() = default;

void ConvergenceWidget::setHistory(const std::vector<OptimiserIteration>& history, double infeasible_from,
                                   const QString& objective) {
  plot_->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
  QVector<QPointF> best, mean;
  for (const OptimiserIteration& it : history) {
    const double i = static_cast<double>(it.iteration);
    if (it.global_best_fitness < infeasible_from && it.global_best_fitness > 0) best.append({i, it.global_best_fitness});
    if (it.mean_fitness && *it.mean_fitness > 0) mean.append({i, *it.mean_fitness});
  }
  addCurve(plot_, "best", new QwtPointSeriesData(best), kBlue, Qt::SolidLine);
  addCurve(plot_, mean_label_, new QwtPointSeriesData(mean), kOrange, Qt::DashLine);
  // With nothing to draw yet, plain axes (iterations 0-10, fitness 0.1-10) rather than the
  // autoscaler's empty log range of 1e-100 … 1 (issue 15); they autoscale with the first points.
  const bool empty = best.isEmpty() && mean.isEmpty();
  if (empty) {
    plot_->setAxisScale(QwtPlot::xBottom, 0.0, 10.0);
    plot_->setAxisScale(QwtPlot::yLeft, 0.1, 10.0);
  } else {
    plot_->setAxisAutoScale(QwtPlot::xBottom, true);
    plot_->setAxisAutoScale(QwtPlot::yLeft, true);
  }
  y_title_ = "fitness (" + objective + ")";
  QwtText title = plot_->axisTitle(QwtPlot::yLeft);  // keeps its font
  title.setText(y_title_);
  plot_->setAxisTitle(QwtPlot::yLeft, title);
  plot_->replot();
}

void ConvergenceWidget::setOptimiser(const std::string& name) {
  // An optimiser this program no longer has (an old session's) is titled by its name.
  const std::vector<OptimiserType>& all = optimisers();
  const auto it = std::find_if(all.begin(), all.end(), [&](const OptimiserType& t) { return t.name == name; });
  title_ = QString::fromStdString(it != all.end() ? it->shownTitle() : name) + " convergence";
  mean_label_ = QString::fromStdString("mean of the " + (it != all.end() ? it->members_word : std::string("population")));
  QwtText title = plot_->title();  // keeps its font
  if (title.isEmpty()) return;       // texts hidden (setTextVisible(false)) stay hidden
  title.setText(title_);
  plot_->setTitle(title);
}

void ConvergenceWidget::setTextVisible(bool visible) {
  setTexts(plot_, title_, "iteration", y_title_, "", visible);
}

CloudWidget::CloudWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  plot_ = new QwtPlot(this);
  layout->addWidget(plot_);
  styleFigure(plot_);
  useScreenFonts(*plot_);
  members_ = new QwtPlotCurve("members");
  members_->setStyle(QwtPlotCurve::NoCurve);
  members_->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(QColor(31, 78, 156, 140)), QPen(Qt::NoPen), QSize(6, 6)));
  members_->attach(plot_);
  best_ = new QwtPlotMarker("best so far");
  best_->setSymbol(new QwtSymbol(QwtSymbol::Star1, QBrush(QColor(200, 30, 30)), QPen(QColor(200, 30, 30), 2.0), QSize(14, 14)));
  best_->setVisible(false);
  best_->attach(plot_);
}

CloudWidget::~CloudWidget() = default;

void CloudWidget::setAxes(const QString& x_title, double x_lower, double x_upper, const QString& y_title, double y_lower,
                          double y_upper) {
  for (const auto& [axis, title] : {std::pair{QwtPlot::xBottom, x_title}, std::pair{QwtPlot::yLeft, y_title}}) {
    QwtText text = plot_->axisTitle(axis);  // keeps its font
    text.setText(title);
    plot_->setAxisTitle(axis, text);
  }
  plot_->setAxisScale(QwtPlot::xBottom, x_lower, x_upper);
  plot_->setAxisScale(QwtPlot::yLeft, y_lower, y_upper);
}

void CloudWidget::setCloud(const QVector<QPointF>& members, std::optional<QPointF> best) {
  members_->setSamples(members);
  best_->setVisible(best.has_value());
  if (best) best_->setValue(*best);
  plot_->replot();
}

std::size_t CloudWidget::points() const { return members_->dataSize(); }

}  // namespace wmr::ui
