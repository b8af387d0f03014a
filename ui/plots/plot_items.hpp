#pragma once
// Small Qwt items and tools of the figures: a legend entry with nothing on the canvas, the wheel
// zoom, and the curve that draws a run decimated to the plot's pixels.

#include <functional>

#include <QColor>
#include <QSizeF>
#include <QString>
#include <qwt_graphic.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_item.h>
#include <qwt_plot_magnifier.h>

namespace wmr::ui {

/// LegendEntry's rtti, so that a plot's entries can be detached by it.
constexpr int kLegendEntryRtti = QwtPlotItem::Rtti_PlotUserItem + 1;

/// An entry of the legend alone, drawn as a line of `colour`: it draws nothing on the canvas and
/// takes no part in the autoscale. FigureWidget makes the baseline's one entry of it.
class LegendEntry : public QwtPlotItem {
 public:
  LegendEntry(const QString& title, const QColor& colour);
  int rtti() const override { return kLegendEntryRtti; }
  void draw(QPainter*, const QwtScaleMap&, const QwtScaleMap&, const QRectF&) const override {}
  QwtGraphic legendIcon(int, const QSizeF& size) const override;

 private:
  QColor colour_;
};

/// Wheel zoom that tells when the user changed the view.
class Magnifier final : public QwtPlotMagnifier {
 public:
  Magnifier(QWidget* canvas, std::function<void()> on_change);

 protected:
  void rescale(double factor) override;

 private:
  std::function<void()> on_change_;
};

/// A curve whose run series is decimated to its plot's pixel columns while it is painted
/// (RunSeries::beginView): the cost of a paint follows the plot's width, not the run's length.
class DecimatedCurve final : public QwtPlotCurve {
 public:
  using QwtPlotCurve::QwtPlotCurve;

 protected:
  void drawSeries(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map, const QRectF& canvas_rect, int from,
                  int to) const override;
};

}  // namespace wmr::ui
