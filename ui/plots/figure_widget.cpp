#include "plots/figure_widget.hpp"

#include "plots/plot_exporter.hpp"

#include <algorithm>
#include <cmath>

#include <QVBoxLayout>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_layout.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

namespace wmr::ui {

namespace {

// Colours that stay apart in grey print: a dark blue and a light orange, with black for the
// reference; second curves are dashed as well as differently coloured.
const QColor kBlue(31, 78, 156);
const QColor kOrange(230, 120, 20);
const QColor kBlack(0, 0, 0);
const QColor kGrey(120, 120, 120);

using namespace sample_value;

QwtPlotCurve* addCurve(QwtPlot* plot, const QString& title, QwtSeriesData<QPointF>* data, const QColor& color,
                       Qt::PenStyle style, int y_axis = QwtPlot::yLeft) {
  auto* curve = new QwtPlotCurve(title);
  curve->setPen(QPen(color, 2.0, style));
  curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  curve->setData(data);
  curve->setYAxis(y_axis);
  curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
  curve->attach(plot);
  return curve;
}

void setTexts(QwtPlot* plot, const QString& title, const QString& x_title, const QString& y_title,
              const QString& y2_title, bool visible) {
  plot->setTitle(visible ? title : QString());
  plot->setAxisTitle(QwtPlot::xBottom, visible ? x_title : QString());
  plot->setAxisTitle(QwtPlot::yLeft, visible ? y_title : QString());
  plot->setAxisTitle(QwtPlot::yRight, visible ? y2_title : QString());
  if (visible && plot->legend() == nullptr) {
    plot->insertLegend(new QwtLegend(), QwtPlot::BottomLegend);
  } else if (!visible && plot->legend() != nullptr) {
    plot->insertLegend(nullptr);
  }
}

}  // namespace

void styleFigure(QwtPlot* plot) {
  QFont font("DejaVu Sans", 10);
  plot->setFont(font);
  plot->setCanvasBackground(Qt::white);
  plot->setAutoFillBackground(true);
  QPalette palette = plot->palette();
  palette.setColor(QPalette::Window, Qt::white);
  plot->setPalette(palette);
  for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft, QwtPlot::yRight}) plot->setAxisFont(axis, font);
  if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas())) canvas->setFrameStyle(static_cast<int>(QFrame::Box) | static_cast<int>(QFrame::Plain));
  auto* grid = new QwtPlotGrid();
  grid->setMajorPen(QPen(QColor(210, 210, 210), 0.0, Qt::DotLine));
  grid->attach(plot);
}

const std::vector<FigureSpec>& runFigures() {
  // Immutable after first use; built on demand because QColor/QString need no QApplication.
  static const std::vector<FigureSpec> figures = {
      {"trajectory", "Trajectory", "x [m]", "y [m]", "",
       {{"reference", nullptr, kBlack, Qt::DashLine}, {"robot", nullptr, kBlue, Qt::SolidLine}}, true},
      {"position-error", "Position tracking error", "t [s]", "error [m]", "",
       {{"x_r − x", errorX, kBlue, Qt::SolidLine}, {"y_r − y", errorY, kOrange, Qt::DashLine}}, false},
      {"orientation-error", "Orientation error", "t [s]", "e3 [rad]", "",
       {{"e3 = θ_r − θ", errorTheta, kBlue, Qt::SolidLine}}, false},
      {"velocity", "Linear and angular velocity", "t [s]", "v [m/s]", "ω [rad/s]",
       {{"v", sample_value::v, kBlue, Qt::SolidLine},
        {"v_c (commanded)", vCmd, kBlue, Qt::DashLine},
        {"ω", omega, kOrange, Qt::SolidLine, true},
        {"ω_c (commanded)", omegaCmd, kOrange, Qt::DashLine, true}},
       false},
      {"torque", "Wheel torques", "t [s]", "τ [N·m]", "",
       {{"τ_r (right)", tauR, kBlue, Qt::SolidLine}, {"τ_l (left)", tauL, kOrange, Qt::DashLine}}, false},
      {"lyapunov", "Lyapunov function V*", "t [s]", "V* [m²]", "", {{"V*", lyapunov, kBlack, Qt::SolidLine}}, false},
  };
  return figures;
}

FigureWidget::FigureWidget(const FigureSpec& spec, QWidget* parent) : QWidget(parent), spec_(spec) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  plot_ = new QwtPlot(this);
  layout->addWidget(plot_);
  styleFigure(plot_);
  const bool two_axes = !spec_.y2_title.isEmpty();
  plot_->enableAxis(QwtPlot::yRight, two_axes);
  setTexts(plot_, spec_.title, spec_.x_title, spec_.y_title, spec_.y2_title, true);
}

FigureWidget::~FigureWidget() = default;

void FigureWidget::setRun(std::shared_ptr<const RunLog> log) {
  log_ = std::move(log);
  plot_->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotMarker, true);
  if (spec_.trajectory) {
    addCurve(plot_, spec_.curves[0].title, new RunSeries(log_, xRef, yRef), spec_.curves[0].color, spec_.curves[0].style);
    addCurve(plot_, spec_.curves[1].title, new RunSeries(log_, sample_value::x, sample_value::y), spec_.curves[1].color, spec_.curves[1].style);
    if (!log_->samples.empty()) {
      const Sample& first = log_->samples.front();
      const auto marker = [&](double mx, double my, QwtSymbol::Style style, const QColor& color, const QString& label) {
        auto* m = new QwtPlotMarker(label);
        m->setSymbol(new QwtSymbol(style, QBrush(color), QPen(Qt::black, 1.0), QSize(10, 10)));
        m->setValue(mx, my);
        m->setItemAttribute(QwtPlotItem::Legend, true);
        m->attach(plot_);
      };
      marker(first.x_r, first.y_r, QwtSymbol::Rect, kGrey, "reference start");
      marker(first.x, first.y, QwtSymbol::Ellipse, kBlue, "robot start");
    }
  } else {
    for (const CurveSpec& c : spec_.curves)
      addCurve(plot_, c.title, new RunSeries(log_, time, c.y), c.color, c.style, c.right_axis ? QwtPlot::yRight : QwtPlot::yLeft);
  }
  plot_->replot();
}

void FigureWidget::setTextVisible(bool visible) {
  setTexts(plot_, spec_.title, spec_.x_title, spec_.y_title, spec_.y2_title, visible);
}

void fitEqualScales(QwtPlot& plot, QRectF data, const QSizeF& logical_size) {
  const double margin = 0.05 * std::max({data.width(), data.height(), 0.1});
  const double x0 = data.left() - margin, x1 = data.right() + margin;
  const double y0 = data.top() - margin, y1 = data.bottom() + margin;
  plot.setAxisScale(QwtPlot::xBottom, x0, x1);
  plot.setAxisScale(QwtPlot::yLeft, y0, y1);
  // Ask the renderer where the data lands for this size, then widen the tighter axis so that a
  // metre is as long on both; tick labels' widths depend on the ranges, so it settles in two rounds.
  for (int round = 0; round < 2; ++round) {
    plot.updateAxes();
    const CanvasGeometry g = canvasGeometryFor(plot, logical_size);
    const double px_w = std::max(1.0, std::abs(g.x.p2() - g.x.p1()));
    const double px_h = std::max(1.0, std::abs(g.y.p2() - g.y.p1()));
    const double metres_per_px = std::max((x1 - x0) / px_w, (y1 - y0) / px_h);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    plot.setAxisScale(QwtPlot::xBottom, cx - 0.5 * metres_per_px * px_w, cx + 0.5 * metres_per_px * px_w);
    plot.setAxisScale(QwtPlot::yLeft, cy - 0.5 * metres_per_px * px_h, cy + 0.5 * metres_per_px * px_h);
  }
}

QRectF pathBounds(const RunLog& log) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Sample& s : log.samples) {
    x0 = std::min({x0, s.x, s.x_r});
    x1 = std::max({x1, s.x, s.x_r});
    y0 = std::min({y0, s.y, s.y_r});
    y1 = std::max({y1, s.y, s.y_r});
  }
  return QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

void FigureWidget::prepareFor(const QSizeF& logical_size) {
  resize(logical_size.toSize());
  if (spec_.trajectory && log_ && !log_->samples.empty()) fitEqualScales(*plot_, pathBounds(*log_), logical_size);
  plot_->replot();
}

ConvergenceWidget::ConvergenceWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  plot_ = new QwtPlot(this);
  layout->addWidget(plot_);
  styleFigure(plot_);
  plot_->setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine());
  setTexts(plot_, "PSO convergence", "iteration", "fitness", "", true);
}

ConvergenceWidget::~ConvergenceWidget() = default;

void ConvergenceWidget::setHistory(const std::vector<PsoIteration>& history, double infeasible_from,
                                   const QString& objective) {
  plot_->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
  QVector<QPointF> best, mean;
  for (const PsoIteration& it : history) {
    const double i = static_cast<double>(it.iteration);
    if (it.global_best_fitness < infeasible_from && it.global_best_fitness > 0) best.append({i, it.global_best_fitness});
    if (it.mean_fitness && *it.mean_fitness > 0) mean.append({i, *it.mean_fitness});
  }
  addCurve(plot_, "best", new QwtPointSeriesData(best), kBlue, Qt::SolidLine);
  addCurve(plot_, "mean of the swarm", new QwtPointSeriesData(mean), kOrange, Qt::DashLine);
  y_title_ = "fitness (" + objective + ")";
  plot_->setAxisTitle(QwtPlot::yLeft, y_title_);
  plot_->replot();
}

void ConvergenceWidget::setTextVisible(bool visible) {
  setTexts(plot_, "PSO convergence", "iteration", y_title_, "", visible);
}

}  // namespace wmr::ui
