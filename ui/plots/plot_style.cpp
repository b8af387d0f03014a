#include "plots/plot_style.hpp"

#include <algorithm>
#include <cmath>

#include <QFont>
#include <QFrame>
#include <QPainter>
#include <QPalette>
#include <QPen>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_text.h>

#include "plots/plot_exporter.hpp"
#include "plots/plot_items.hpp"
#include "sim/run_log.hpp"

namespace wmr::ui {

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

void useScreenFonts(QwtPlot& plot) {
  const QFont tick("DejaVu Sans", 8), label("DejaVu Sans", 8), heading("DejaVu Sans", 9, QFont::Bold);
  QwtText title = plot.title();
  title.setFont(heading);
  plot.setTitle(title);
  for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft, QwtPlot::yRight}) {
    QwtText t = plot.axisTitle(axis);
    t.setFont(label);
    plot.setAxisTitle(axis, t);
    plot.setAxisFont(axis, tick);
  }
  if (plot.legend()) plot.legend()->setFont(label);
}

namespace {
/// The canvas of every figure, with its plain box frame drawn as four filled strips. The style
/// draws it as one-pixel rectangles, whose upright sides the raster engine blends a pixel span
/// per row: about 0.12 ms per canvas and paint, a tenth of the window's drawing on a slider move.
/// The strips cover the same pixels in the same colour (a window test compares them).
class FramedCanvas final : public QwtPlotCanvas {
 public:
  using QwtPlotCanvas::QwtPlotCanvas;

 protected:
  void drawBorder(QPainter* painter) override {
    const bool plain_box = (frameStyle() & QFrame::Shape_Mask) == QFrame::Box &&
                           (frameStyle() & QFrame::Shadow_Mask) == QFrame::Plain && borderRadius() == 0.0;
    if (!plain_box) return QwtPlotCanvas::drawBorder(painter);
    const QRect r = rect();
    const int w = std::min({lineWidth(), r.width() / 2, r.height() / 2});
    if (w <= 0) return;
    const QColor c = palette().color(QPalette::WindowText);
    painter->fillRect(QRect(r.left(), r.top(), r.width(), w), c);
    painter->fillRect(QRect(r.left(), r.bottom() - w + 1, r.width(), w), c);
    painter->fillRect(QRect(r.left(), r.top() + w, w, r.height() - 2 * w), c);
    painter->fillRect(QRect(r.right() - w + 1, r.top() + w, w, r.height() - 2 * w), c);
  }
};
}  // namespace

void styleFigure(QwtPlot* plot) {
  plot->setCanvas(new FramedCanvas(plot));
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

namespace {
/// Sets the ranges to cover `data` with a margin and one metre as long on both axes, for the
/// canvas maps `geometry` gives for the ranges set: tick labels' widths depend on the ranges, so
/// it settles in two rounds.
template <class Geometry>
void fitEqualScalesWith(QwtPlot& plot, QRectF data, Geometry geometry) {
  const double margin = 0.05 * std::max({data.width(), data.height(), 0.1});
  const double x0 = data.left() - margin, x1 = data.right() + margin;
  const double y0 = data.top() - margin, y1 = data.bottom() + margin;
  plot.setAxisScale(QwtPlot::xBottom, x0, x1);
  plot.setAxisScale(QwtPlot::yLeft, y0, y1);
  for (int round = 0; round < 2; ++round) {
    plot.updateAxes();
    const CanvasGeometry g = geometry();
    const double px_w = std::max(1.0, std::abs(g.x.p2() - g.x.p1()));
    const double px_h = std::max(1.0, std::abs(g.y.p2() - g.y.p1()));
    const double metres_per_px = std::max((x1 - x0) / px_w, (y1 - y0) / px_h);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    plot.setAxisScale(QwtPlot::xBottom, cx - 0.5 * metres_per_px * px_w, cx + 0.5 * metres_per_px * px_w);
    plot.setAxisScale(QwtPlot::yLeft, cy - 0.5 * metres_per_px * px_h, cy + 0.5 * metres_per_px * px_h);
  }
}
}  // namespace

void fitEqualScales(QwtPlot& plot, QRectF data, const QSizeF& logical_size) {
  // Where the renderer puts the canvas in a rectangle of this size (a file's layout).
  fitEqualScalesWith(plot, data, [&] { return canvasGeometryFor(plot, logical_size); });
}

void fitEqualScalesOnScreen(QwtPlot& plot, QRectF data) {
  // The plot's own layout: the maps its canvas paints with. (The renderer's probe draws the whole
  // plot into a scratch image twice; on every run, in the window, that was a millisecond.)
  fitEqualScalesWith(plot, data, [&] {
    plot.updateLayout();
    return CanvasGeometry{plot.canvasMap(QwtPlot::xBottom), plot.canvasMap(QwtPlot::yLeft)};
  });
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

QwtPlotCurve* addCurve(QwtPlot* plot, const QString& title, QwtSeriesData<QPointF>* data, const QColor& color,
                       Qt::PenStyle style, int y_axis) {
  auto* curve = new DecimatedCurve(title);
  curve->setPen(QPen(color, 2.0, style));
  curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  // Several samples per pixel are common (6 000 samples on a 300 px plot): drawn once each.
  curve->setPaintAttribute(QwtPlotCurve::FilterPoints, true);
  curve->setData(data);
  curve->setYAxis(y_axis);
  curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
  curve->setLegendIconSize(QSize(20, 8));  // wide enough to show a dash
  curve->attach(plot);
  return curve;
}

}  // namespace wmr::ui
