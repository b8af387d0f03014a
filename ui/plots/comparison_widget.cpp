#include "plots/comparison_widget.hpp"

#include <cmath>

#include <QPen>
#include <QVBoxLayout>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>

#include "plots/plot_style.hpp"
#include "plots/run_series.hpp"

#include "common/demand.hpp"

namespace wmr::ui {

namespace {

using namespace sample_value;

struct Style {
  QColor colour;
  Qt::PenStyle pen;
};
// Up to five runs that stay apart in colour and in grey print (the pen style differs too).
const Style kStyles[] = {{QColor(31, 78, 156), Qt::SolidLine},
                         {QColor(230, 120, 20), Qt::DashLine},
                         {QColor(0, 140, 70), Qt::DotLine},
                         {QColor(150, 40, 150), Qt::DashDotLine},
                         {QColor(120, 120, 120), Qt::DashDotDotLine}};

}  // namespace

std::string comparisonId(ComparisonKind kind) {
  switch (kind) {
    case ComparisonKind::Trajectory: return "compare-trajectory";
    case ComparisonKind::PositionError: return "compare-position-error";
    case ComparisonKind::OrientationError: return "compare-orientation-error";
  }
  WMR_DEMAND(false);
  return {};
}

ComparisonWidget::ComparisonWidget(ComparisonKind kind, QWidget* parent) : QWidget(parent), kind_(kind) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  plot_ = new QwtPlot(this);
  layout->addWidget(plot_);
  styleFigure(plot_);
  plot_->insertLegend(new QwtLegend(), QwtPlot::BottomLegend);
  switch (kind_) {
    case ComparisonKind::Trajectory:
      plot_->setTitle("Trajectories");
      plot_->setAxisTitle(QwtPlot::xBottom, "x [m]");
      plot_->setAxisTitle(QwtPlot::yLeft, "y [m]");
      break;
    case ComparisonKind::PositionError:
      plot_->setTitle("Position error");
      plot_->setAxisTitle(QwtPlot::xBottom, "t [s]");
      plot_->setAxisTitle(QwtPlot::yLeft, "|p_r − p| [m]");
      break;
    case ComparisonKind::OrientationError:
      plot_->setTitle("Orientation error");
      plot_->setAxisTitle(QwtPlot::xBottom, "t [s]");
      plot_->setAxisTitle(QwtPlot::yLeft, "e3 [rad]");
      break;
  }
}

ComparisonWidget::~ComparisonWidget() = default;

void ComparisonWidget::setRuns(const std::vector<LabelledRun>& runs) {
  runs_ = runs;
  plot_->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
  const auto add = [&](const QString& title, QwtSeriesData<QPointF>* series, const QColor& colour, Qt::PenStyle pen) {
    addCurve(plot_, title, series, colour, pen);
  };
  if (kind_ == ComparisonKind::Trajectory && !runs_.empty())
    add("reference", new RunSeries(runs_.front().log, xRef, yRef), Qt::black, Qt::SolidLine);
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const Style& style = kStyles[i % std::size(kStyles)];
    const auto& log = runs_[i].log;
    switch (kind_) {
      case ComparisonKind::Trajectory: add(runs_[i].label, new RunSeries(log, sample_value::x, sample_value::y), style.colour, style.pen); break;
      case ComparisonKind::PositionError: add(runs_[i].label, new RunSeries(log, time, distance), style.colour, style.pen); break;
      case ComparisonKind::OrientationError: add(runs_[i].label, new RunSeries(log, time, errorTheta), style.colour, style.pen); break;
    }
  }
  plot_->replot();
}

void ComparisonWidget::prepareFor(const QSizeF& logical_size) {
  resize(logical_size.toSize());
  if (kind_ == ComparisonKind::Trajectory && !runs_.empty()) {
    QRectF bounds;
    for (const LabelledRun& r : runs_)
      if (!r.log->samples.empty()) bounds = bounds.isNull() ? pathBounds(*r.log) : bounds.united(pathBounds(*r.log));
    if (!bounds.isNull()) fitEqualScales(*plot_, bounds, logical_size);
  }
  plot_->replot();
}

}  // namespace wmr::ui
