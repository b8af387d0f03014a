#include "plots/path_editor.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <cmath>
#include <limits>

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>
#include <qwt_widget_overlay.h>

namespace wmr::ui {

/// The handles and the warnings, painted over the canvas in its pixels after every replot.
class PathEditor::Overlay final : public QwtWidgetOverlay {
 public:
  Overlay(QWidget* canvas, const PathEditor& editor) : QwtWidgetOverlay(canvas), editor_(editor) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setMaskMode(QwtWidgetOverlay::NoMask);
    setRenderMode(QwtWidgetOverlay::DrawOverlay);
  }

 protected:
  void drawOverlay(QPainter* painter) const override {
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(214, 39, 40, 170));
    for (const QPointF& f : editor_.flagged_) {
      const QPointF p = editor_.toPixel({0.0, f.x(), f.y()});
      painter->drawEllipse(p, 2.5, 2.5);
    }
    for (std::size_t i = 0; i < editor_.points_.size(); ++i) {
      const QPointF p = editor_.toPixel(editor_.points_[i]);
      const bool chosen = editor_.selected_ == i;
      painter->setPen(QPen(QColor(20, 20, 20), 1.5));
      painter->setBrush(chosen ? QColor(255, 200, 0) : QColor(255, 255, 255));
      painter->drawEllipse(p, 5.0, 5.0);
    }
  }

 private:
  const PathEditor& editor_;
};

PathEditor::PathEditor(QwtPlot* plot) : QObject(plot), plot_(plot) {
  QWidget* canvas = plot_->canvas();
  overlay_ = new Overlay(canvas, *this);
  overlay_->hide();
  // After the pickers, so that this filter sees the canvas's events first (Qt calls the filter
  // installed last first): a press on a handle never starts a zoom rectangle.
  canvas->installEventFilter(this);
  canvas->setMouseTracking(true);
  // New scales (a run, a zoom, a resize) move the handles with them. (Not on the canvas's paint:
  // the overlay's own repaint repaints the canvas under it.)
  for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft})
    connect(plot_->axisWidget(axis), &QwtScaleWidget::scaleDivChanged, overlay_, [this] {
      if (overlay_->isVisible()) overlay_->updateOverlay();
    });
}

PathEditor::~PathEditor() = default;

void PathEditor::setPath(std::vector<PathPoint> points, bool closed, std::size_t min_points) {
  points_ = std::move(points);
  closed_ = closed;
  min_points_ = min_points;
  if (selected_ && *selected_ >= points_.size()) selected_.reset();
  dragging_.reset();
  plot_->canvas()->setFocusPolicy(active() ? Qt::ClickFocus : plot_->canvas()->focusPolicy());
  overlay_->setVisible(active() || !flagged_.empty());
  overlay_->updateOverlay();
}

void PathEditor::setFlagged(std::vector<QPointF> points) {
  flagged_ = std::move(points);
  overlay_->setVisible(active() || !flagged_.empty());
  overlay_->updateOverlay();
}

QPointF PathEditor::toPlot(const QPointF& pixel) const {
  return {plot_->canvasMap(QwtPlot::xBottom).invTransform(pixel.x()), plot_->canvasMap(QwtPlot::yLeft).invTransform(pixel.y())};
}

QPointF PathEditor::toPixel(const PathPoint& p) const {
  return {plot_->canvasMap(QwtPlot::xBottom).transform(p.x), plot_->canvasMap(QwtPlot::yLeft).transform(p.y)};
}

std::optional<std::size_t> PathEditor::handleAt(const QPointF& pixel) const {
  std::optional<std::size_t> best;
  double best_d = kGrabPixels;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const QPointF d = toPixel(points_[i]) - pixel;
    const double dist = std::hypot(d.x(), d.y());
    if (dist <= best_d) {
      best_d = dist;
      best = i;
    }
  }
  return best;
}

std::size_t PathEditor::insertionIndex(const QPointF& p) const {
  const auto dist = [](const PathPoint& a, const QPointF& b) { return std::hypot(a.x - b.x(), a.y - b.y()); };
  const auto between = [](const PathPoint& a, const PathPoint& b) { return std::hypot(a.x - b.x, a.y - b.y); };
  const std::size_t n = points_.size();
  std::size_t best = n;
  double best_cost = std::numeric_limits<double>::infinity();
  if (!closed_) {
    best = 0;
    best_cost = dist(points_.front(), p);  // before the first
    if (dist(points_.back(), p) < best_cost) {
      best_cost = dist(points_.back(), p);
      best = n;  // after the last
    }
  }
  const std::size_t segments = closed_ ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const PathPoint& a = points_[i];
    const PathPoint& b = points_[(i + 1) % n];
    const double cost = dist(a, p) + dist(b, p) - between(a, b);
    if (cost < best_cost) {
      best_cost = cost;
      best = i + 1;
    }
  }
  return best;
}

void PathEditor::revert() {
  points_ = before_;
  selected_.reset();
  dragging_.reset();
  overlay_->updateOverlay();
}

void PathEditor::remove(std::size_t i) {
  if (points_.size() <= min_points_) {
    Q_EMIT refused(QString("not removed: this path needs at least %1 waypoints").arg(min_points_));
    return;
  }
  before_ = points_;
  points_.erase(points_.begin() + static_cast<std::ptrdiff_t>(i));
  selected_.reset();
  overlay_->updateOverlay();
  Q_EMIT changed(QString("remove waypoint %1").arg(i + 1), true);
}

bool PathEditor::eventFilter(QObject* watched, QEvent* event) {
  if (watched != plot_->canvas()) return QObject::eventFilter(watched, event);
  if (!active()) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (e->modifiers() != Qt::NoModifier) return false;  // Shift, Ctrl: the plot's own
      const std::optional<std::size_t> hit = handleAt(e->localPos());
      if (e->button() == Qt::RightButton && hit) {
        swallow_right_release_ = true;
        remove(*hit);
        return true;
      }
      if (e->button() != Qt::LeftButton) return false;
      if (hit) {
        dragging_ = selected_ = hit;  // a press without a move selects it (for Delete)
        dragged_ = false;
        before_ = points_;
        overlay_->updateOverlay();
        return true;
      }
      press_ = e->localPos();
      return false;
    }
    case QEvent::MouseMove: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (dragging_) {
        const QPointF p = toPlot(e->localPos());
        points_[*dragging_].x = p.x();
        points_[*dragging_].y = p.y();
        dragged_ = true;
        overlay_->updateOverlay();
        Q_EMIT changed(QString("move waypoint %1").arg(*dragging_ + 1), false);
        return true;
      }
      if (press_ && (e->localPos() - *press_).manhattanLength() > 4.0) press_.reset();  // a zoom, not a click
      plot_->canvas()->setCursor(handleAt(e->localPos()) ? Qt::SizeAllCursor : Qt::CrossCursor);
      return false;
    }
    case QEvent::MouseButtonRelease: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() == Qt::RightButton && swallow_right_release_) {
        swallow_right_release_ = false;
        return true;
      }
      if (e->button() != Qt::LeftButton) return false;
      if (dragging_) {
        const std::size_t i = *dragging_;
        dragging_.reset();
        if (dragged_) Q_EMIT changed(QString("move waypoint %1").arg(i + 1), true);
        return true;
      }
      if (press_) {
        press_.reset();
        const QPointF p = toPlot(e->localPos());
        const std::size_t at = insertionIndex(p);
        before_ = points_;
        points_.insert(points_.begin() + static_cast<std::ptrdiff_t>(at), PathPoint{0.0, p.x(), p.y()});
        selected_ = at;
        overlay_->updateOverlay();
        Q_EMIT changed(QString("add waypoint %1").arg(at + 1), true);
      }
      return false;
    }
    case QEvent::KeyPress: {
      auto* e = static_cast<QKeyEvent*>(event);
      if ((e->key() == Qt::Key_Delete || e->key() == Qt::Key_Backspace) && selected_) {
        remove(*selected_);
        return true;
      }
      return false;
    }
    default:
      return false;
  }
}

}  // namespace wmr::ui
