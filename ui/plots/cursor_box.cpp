#include "plots/cursor_box.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <QFontMetricsF>
#include <QPainter>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>

namespace wmr::ui {

void CursorBox::draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map, const QRectF& canvas_rect) const {
  QwtText label = text();
  if (label.isEmpty()) return;
  const QRectF inner = canvas_rect.adjusted(margin(), margin(), -margin(), -margin());
  QSizeF size = label.textSize(painter->font());
  const auto overflow_of = [&](const QSizeF& s) {
    return std::max(s.width() / std::max(1.0, inner.width()), s.height() / std::max(1.0, inner.height()));
  };
  // The text and its size stay while the cursor plays: the variant chosen is kept while it fits
  // the same canvas with as many lines, and the box never narrows by a digit (it would switch
  // fonts, or step off and back onto the cursor's line, from one frame to the next).
  const int lines = variants_.empty() ? 0 : static_cast<int>(variants_.front().text().count('\n'));
  const bool same_layout = variant_ && *variant_ < variants_.size() && canvas_rect.size() == held_canvas_ && lines == held_lines_;
  const QSizeF now = same_layout ? variants_[*variant_].textSize(painter->font()) : QSizeF();
  if (same_layout && overflow_of(now) <= 1.0) {
    label = variants_[*variant_];
    size = held_size_ = now.expandedTo(held_size_).boundedTo(inner.size());
  } else {
    variant_.reset();
  }
  if (!variant_ && !variants_.empty()) {
    double least_overflow = 0.0;
    for (std::size_t k = 0; k < variants_.size(); ++k) {
      const QSizeF s = variants_[k].textSize(painter->font());
      // Chosen with room for two more digits, kept while the text itself fits: a value that
      // gains a digit while the cursor plays ("1.002" → "0.9927") does not switch the type.
      const double digit = QFontMetricsF(variants_[k].font()).horizontalAdvance('0');
      const double overflow = overflow_of(QSizeF(s.width() + 2.0 * digit, s.height()));
      if (k == 0 || overflow < least_overflow) {
        least_overflow = overflow;
        label = variants_[k];
        size = s;
        variant_ = k;
      }
      if (overflow <= 1.0) break;  // fits: the first that does
    }
    held_size_ = size;
    held_canvas_ = canvas_rect.size();
    held_lines_ = lines;
  }
  fillGrid(x_map, y_map, canvas_rect);
  // The places tried: the corner it is in first, so that it wins a tie; then the preferred
  // order; then, along the top and the bottom edge, just beside each vertical line (the
  // cursor's), taken only when it hides strictly less than every corner: a corner that would
  // cover the cursor's line sent the box to the other side, over the start of the curves.
  std::vector<std::pair<QRectF, Qt::Alignment>> places;
  if (last_corner_) places.emplace_back(boxAt(inner, size, *last_corner_), *last_corner_);
  for (const Qt::Alignment a : order_)
    if (!last_corner_ || a != *last_corner_) places.emplace_back(boxAt(inner, size, a), a);
  const std::size_t corners = places.size();
  for (const double line : marker_lines_)
    for (const Qt::Alignment v : {Qt::AlignTop, Qt::AlignBottom}) {
      const QRectF at_left = boxAt(inner, size, Qt::AlignLeft | v);
      for (const double left : {std::floor(line - 3.0 - at_left.width()), std::ceil(line + 3.0)})
        if (left >= inner.left() && left + at_left.width() <= inner.right())
          places.emplace_back(QRectF(left, at_left.top(), at_left.width(), at_left.height()), Qt::AlignLeft | v);
    }
  std::optional<std::pair<int, double>> best;
  std::size_t chosen = 0;
  for (std::size_t k = 0; k < places.size(); ++k) {
    const auto score = covered(places[k].first, canvas_rect);
    if (!best || score < *best) {
      best = score;
      chosen = k;
    }
  }
  last_corner_ = chosen < corners ? std::optional<Qt::Alignment>(places[chosen].second) : std::nullopt;
  last_box_ = places[chosen].first;
  label.setRenderFlags(static_cast<int>(places[chosen].second));
  label.draw(painter, last_box_);
}

QRectF CursorBox::boxAt(const QRectF& inner, const QSizeF& size, Qt::Alignment corner) {
  const double w = std::ceil(size.width()), h = std::ceil(size.height());
  // Wider or taller than the canvas (no text fitted): from its left and top edge, where the
  // lines begin, so that what is cut is the ends of the lines.
  const double x = (corner & Qt::AlignLeft) || w > inner.width() ? std::ceil(inner.left()) : std::floor(inner.right() - w);
  const double y = (corner & Qt::AlignTop) || h > inner.height() ? std::ceil(inner.top()) : std::floor(inner.bottom() - h);
  return QRectF(x, y, w, h);
}

std::pair<int, double> CursorBox::covered(const QRectF& box, const QRectF& canvas) const {
  int markers = 0;
  for (const QPointF& p : marker_points_) markers += box.adjusted(-kCell, -kCell, kCell, kCell).contains(p);
  for (const double x : marker_lines_) markers += x >= box.left() - 2.0 && x <= box.right() + 2.0;
  if (columns_ <= 0 || rows_ <= 0) return {markers, 0.0};
  const auto cell = [&](double v, double origin, int count) {
    return static_cast<int>(std::clamp(std::floor((v - origin) / kCell), 0.0, static_cast<double>(count - 1)));
  };
  const int c0 = cell(box.left(), canvas.left(), columns_), c1 = cell(box.right(), canvas.left(), columns_);
  const int r0 = cell(box.top(), canvas.top(), rows_), r1 = cell(box.bottom(), canvas.top(), rows_);
  double cells = 0.0;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) cells += grid_[static_cast<std::size_t>(r * columns_ + c)];
  return {markers, cells};
}

void CursorBox::fillGrid(const QwtScaleMap& x_map, const QwtScaleMap& y_map, const QRectF& canvas) const {
  const QwtPlot* plot = this->plot();
  if (plot == nullptr) return;
  // The maps of every axis, on this paint's pixels (the renderer's, when a file is drawn).
  const auto map_of = [&](int axis) {
    if (axis == xAxis()) return x_map;
    if (axis == yAxis()) return y_map;
    QwtScaleMap m = plot->canvasMap(axis);
    const QwtScaleMap& like = axis == QwtPlot::yLeft || axis == QwtPlot::yRight ? y_map : x_map;
    m.setPaintInterval(like.p1(), like.p2());
    return m;
  };
  std::vector<double> key{canvas.left(), canvas.top(), canvas.width(), canvas.height()};
  for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft, QwtPlot::yRight}) {
    const QwtScaleMap m = map_of(axis);
    key.insert(key.end(), {m.s1(), m.s2(), m.p1(), m.p2()});
  }
  std::vector<const QwtPlotCurve*> curves;
  marker_points_.clear();
  marker_lines_.clear();
  for (const QwtPlotItem* item : plot->itemList()) {
    if (!item->isVisible() || item == this) continue;
    if (item->rtti() == QwtPlotItem::Rtti_PlotCurve) {
      curves.push_back(static_cast<const QwtPlotCurve*>(item));
      // Which curves are shown (an address converts to a double exactly); their data: invalidate().
      key.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(item)));
    } else if (item->rtti() == QwtPlotItem::Rtti_PlotMarker) {
      const auto* marker = static_cast<const QwtPlotMarker*>(item);
      const double px = map_of(item->xAxis()).transform(marker->xValue());
      if (marker->lineStyle() == QwtPlotMarker::VLine)
        marker_lines_.push_back(px);
      else
        marker_points_.emplace_back(px, map_of(item->yAxis()).transform(marker->yValue()));
    }
  }
  if (key == key_) return;
  key_ = std::move(key);
  columns_ = std::max(1, static_cast<int>(std::ceil(canvas.width() / kCell)));
  rows_ = std::max(1, static_cast<int>(std::ceil(canvas.height() / kCell)));
  grid_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), 0.0);
  const auto mark = [&](double px, double py) {
    const double c = std::floor((px - canvas.left()) / kCell), r = std::floor((py - canvas.top()) / kCell);
    if (!(c >= 0 && r >= 0 && c < columns_ && r < rows_)) return;  // outside, or not a number
    grid_[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(c)] = 1.0;
  };
  // About two samples per pixel column of each curve, and between two a step per cell, so that a
  // steep or sparse line marks every cell it crosses: the cost follows the canvas, not the run.
  const std::size_t per_curve = 2 * static_cast<std::size_t>(std::max(100.0, canvas.width()));
  for (const QwtPlotCurve* curve : curves) {
    const QwtScaleMap xm = map_of(curve->xAxis()), ym = map_of(curve->yAxis());
    const std::size_t n = curve->dataSize();
    const std::size_t stride = std::max<std::size_t>(1, n / per_curve);
    bool has_last = false;
    double lx = 0, ly = 0;
    for (std::size_t i = 0; i < n; i += stride) {
      const QPointF p = curve->sample(static_cast<int>(i));
      const double px = xm.transform(p.x()), py = ym.transform(p.y());
      if (!std::isfinite(px) || !std::isfinite(py)) {
        has_last = false;
        continue;
      }
      if (has_last) {
        const double cells = std::min(200.0, std::max(std::abs(px - lx), std::abs(py - ly)) / kCell);
        const int steps = static_cast<int>(cells);
        for (int k = 1; k < steps; ++k) {
          const double f = static_cast<double>(k) / steps;
          mark(lx + f * (px - lx), ly + f * (py - ly));
        }
      }
      mark(px, py);
      lx = px;
      ly = py;
      has_last = true;
    }
  }
}

}  // namespace wmr::ui
