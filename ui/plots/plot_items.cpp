#include "plots/plot_items.hpp"

#include <utility>

#include <QPainter>
#include <QPen>
#include <QSize>
#include <qwt_text.h>

#include "plots/run_series.hpp"

namespace wmr::ui {

LegendEntry::LegendEntry(const QString& title, const QColor& colour) : QwtPlotItem(QwtText(title)), colour_(colour) {
  setItemAttribute(QwtPlotItem::Legend, true);
  setItemAttribute(QwtPlotItem::AutoScale, false);
  setLegendIconSize(QSize(16, 8));
}

QwtGraphic LegendEntry::legendIcon(int, const QSizeF& size) const {
  QwtGraphic icon;
  icon.setDefaultSize(size);
  QPainter painter(&icon);
  painter.setPen(QPen(colour_, 2.0));
  painter.drawLine(QPointF(0.0, size.height() / 2), QPointF(size.width(), size.height() / 2));
  return icon;
}

Magnifier::Magnifier(QWidget* canvas, std::function<void()> on_change)
    : QwtPlotMagnifier(canvas), on_change_(std::move(on_change)) {
  setMouseButton(Qt::NoButton);  // the right button is the zoomer's "back to the whole run"
  setWheelFactor(1.1);           // wheel forward zooms in
}

void Magnifier::rescale(double factor) {
  QwtPlotMagnifier::rescale(factor);
  on_change_();
}

void DecimatedCurve::drawSeries(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
                                const QRectF& canvas_rect, int from, int to) const {
  const auto* series = dynamic_cast<const RunSeries*>(data());
  if (series == nullptr || from != 0 || to != -1) return QwtPlotCurve::drawSeries(painter, x_map, y_map, canvas_rect, from, to);
  series->beginView(x_map, y_map);
  QwtPlotCurve::drawSeries(painter, x_map, y_map, canvas_rect, 0, -1);
  series->endView();
}

}  // namespace wmr::ui
