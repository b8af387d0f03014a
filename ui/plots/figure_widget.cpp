#include "plots/figure_widget.hpp"

#include "plots/plot_exporter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <QFontMetricsF>
#include <QLayout>
#include <QPainter>
#include <QVBoxLayout>
#include <QResizeEvent>
#include <qwt_legend.h>
#include <qwt_graphic.h>
#include <qwt_legend_label.h>
#include <qwt_picker_machine.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_textlabel.h>
#include <qwt_plot_zoomer.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_histogram.h>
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
// A commanded value beside the actual one: the same hue, lighter, and dashed.
const QColor kLightBlue(110, 160, 225);
const QColor kLightOrange(245, 175, 105);

using namespace sample_value;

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

const std::vector<FigureSpec>& runFigures() {
  // Immutable after first use; built on demand because QColor/QString need no QApplication.
  static const std::vector<FigureSpec> figures = {
      {"trajectory", "Trajectory", "x [m]", "y [m]", "",
       {{"reference", nullptr, kBlack, Qt::DashLine}, {"robot", nullptr, kBlue, Qt::SolidLine}}, true},
      {"position-error", "Position tracking error", "t [s]", "error [m]", "",
       {{"x_r − x", errorX, kBlue, Qt::SolidLine, false, BandSignal::ErrorX},
        {"y_r − y", errorY, kOrange, Qt::DashLine, false, BandSignal::ErrorY}},
       false},
      {"orientation-error", "Orientation error", "t [s]", "e3 [rad]", "",
       {{"e3 = θ_r − θ", errorTheta, kBlue, Qt::SolidLine, false, BandSignal::E3}}, false},
      {"velocity", "Linear and angular velocity", "t [s]", "v [m/s]", "ω [rad/s]",
       {{"v", sample_value::v, kBlue, Qt::SolidLine, false, BandSignal::V},
        {"v_c (commanded)", vCmd, kLightBlue, Qt::DashLine},
        {"ω", omega, kOrange, Qt::SolidLine, true, BandSignal::Omega},
        {"ω_c (commanded)", omegaCmd, kLightOrange, Qt::DashLine, true}},
       false},
      {"torque", "Wheel torques", "t [s]", "τ [N·m]", "",
       {{"τ_r (right)", tauR, kBlue, Qt::SolidLine, false, BandSignal::TauR},
        {"τ_l (left)", tauL, kOrange, Qt::DashLine, false, BandSignal::TauL}},
       false},
      {"lyapunov", "Lyapunov function V*", "t [s]", "V* [m²]", "", {{"V*", lyapunov, kBlack, Qt::SolidLine}}, false},
  };
  return figures;
}

namespace {
const QColor kCursorColour(200, 30, 30);

/// The cursor's box of values, in the corner of the canvas that hides the least (or beside the
/// cursor's line, where that hides less still). Each paint scores the four corners and the places
/// beside the line: first by the markers under them (a start marker, the robot at t, the
/// cursor's line), then by the 6-pixel cells under them that the plot's visible curves pass
/// through; the lowest wins, ties going to the corner the box is in (it does not jump while the
/// cursor plays), then to the preferred order. The cells are marked again only when a curve's
/// data changes (FigureWidget calls invalidate()), a scale or the canvas does; markers are looked
/// at on every paint, as they move every frame of playback.
class CursorBox final : public QwtPlotTextLabel {
 public:
  /// The corners in the order preferred when they hide as much.
  void setPreference(const std::array<Qt::Alignment, 4>& order) { order_ = order; }
  /// The curves' data changed (a new run, a baseline, a band): the cells are marked again, and the
  /// box chooses afresh, so that the same run with the cursor at the same time puts it in the same
  /// corner whatever ran before (it kept the corner of an earlier run on a tie, issue 27).
  void invalidate() {
    key_.clear();
    last_corner_.reset();
    variant_.reset();
    held_size_ = {};
  }
  /// Texts to draw instead of text(), in the order tried: the first that fits inside the canvas
  /// (else the one that overflows it least).
  void setVariants(std::vector<QwtText> variants) { variants_ = std::move(variants); }
  QRectF lastBox() const { return last_box_; }

 protected:
  void draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map, const QRectF& canvas_rect) const override {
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

 private:
  static constexpr double kCell = 6.0;  ///< [px]

  /// The box in a corner, on whole pixels (a crisp border and text, as Qwt's own label draws).
  static QRectF boxAt(const QRectF& inner, const QSizeF& size, Qt::Alignment corner) {
    const double w = std::ceil(size.width()), h = std::ceil(size.height());
    // Wider or taller than the canvas (no text fitted): from its left and top edge, where the
    // lines begin, so that what is cut is the ends of the lines.
    const double x = (corner & Qt::AlignLeft) || w > inner.width() ? std::ceil(inner.left()) : std::floor(inner.right() - w);
    const double y = (corner & Qt::AlignTop) || h > inner.height() ? std::ceil(inner.top()) : std::floor(inner.bottom() - h);
    return QRectF(x, y, w, h);
  }

  /// (markers under the box, curve cells under it).
  std::pair<int, double> covered(const QRectF& box, const QRectF& canvas) const {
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

  void fillGrid(const QwtScaleMap& x_map, const QwtScaleMap& y_map, const QRectF& canvas) const {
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

  std::array<Qt::Alignment, 4> order_{Qt::AlignRight | Qt::AlignTop, Qt::AlignRight | Qt::AlignBottom,
                                      Qt::AlignLeft | Qt::AlignTop, Qt::AlignLeft | Qt::AlignBottom};
  std::vector<QwtText> variants_;
  mutable std::optional<std::size_t> variant_;  ///< the one drawn, kept while it fits
  mutable QSizeF held_size_, held_canvas_;       ///< its widest so far, on this canvas size
  mutable int held_lines_ = 0;                   ///< with this many lines
  mutable std::optional<Qt::Alignment> last_corner_;
  mutable QRectF last_box_;
  mutable std::vector<double> key_;
  mutable std::vector<double> grid_;  ///< 1 where a curve passes, per cell (row-major)
  mutable int columns_ = 0, rows_ = 0;
  mutable std::vector<QPointF> marker_points_;  ///< this paint's markers [px]
  mutable std::vector<double> marker_lines_;    ///< this paint's vertical lines [px]
};
}  // namespace

FigureWidget::FigureWidget(const FigureSpec& spec, QWidget* parent) : QWidget(parent), spec_(spec) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  plot_ = new QwtPlot(this);
  layout->addWidget(plot_);
  styleFigure(plot_);
  const bool two_axes = !spec_.y2_title.isEmpty();
  plot_->enableAxis(QwtPlot::yRight, two_axes);
  setTexts(plot_, spec_.title, spec_.x_title, spec_.y_title, spec_.y2_title, true);
  if (spec_.trajectory) plot_->canvas()->installEventFilter(this);
}

FigureWidget::~FigureWidget() = default;

void FigureWidget::setRun(std::shared_ptr<const RunLog> log) {
  const bool same_items = log_ && log && !run_curves_.empty() && !plant_changed_;
  plant_changed_ = false;
  log_ = std::move(log);
  if (!same_items) return rebuild();
  // The fast path of a slider move: the same curves get the new run's data; no item or legend
  // entry is made or destroyed.
  const std::shared_ptr<const RunColumns> columns = RunColumns::of(log_);
  for (const RunCurve& c : run_curves_) c.curve->setData(new RunSeries(columns, log_, c.x, c.y));
  if (cursor_.values) static_cast<CursorBox*>(cursor_.values)->invalidate();  // the curves' cells
  if (!log_->samples.empty() && start_markers_[0] && start_markers_[1]) {
    const Sample& first = log_->samples.front();
    start_markers_[0]->setValue(first.x_r, first.y_r);
    start_markers_[1]->setValue(first.x, first.y);
  }
  updateCursor();
  autoscale();
}

void FigureWidget::setBaseline(std::shared_ptr<const RunLog> log) {
  baseline_ = std::move(log);
  rebuild();
}

void FigureWidget::setPlant(const PlantSettings& plant) {
  const std::optional<double> limit =
      plant.actuator ? std::optional<double>(plant.actuator->max_torque_Nm) : std::nullopt;
  const bool measured = plant.sensing && (plant.sensing->noise_x_m > 0.0 || plant.sensing->noise_y_m > 0.0);
  // Other items than the last run's: the next setRun builds them anew.
  if (limit != torque_limit_ || measured != measured_pose_) plant_changed_ = true;
  torque_limit_ = limit;
  measured_pose_ = measured;
}

void FigureWidget::setUncertainty(std::shared_ptr<const MonteCarloResult> result) {
  // The fast path of a slider move with the Uncertainty panel on: a population of the same size
  // gets its data put into the same items; no item or legend entry is made or destroyed.
  const bool same_items = uncertainty_ && result && band_items_.built && result->size() == uncertainty_->size() &&
                          result->kept.size() == uncertainty_->kept.size() && !result->band.empty();
  uncertainty_ = std::move(result);
  if (!same_items) return rebuild();
  if (cursor_.values) static_cast<CursorBox*>(cursor_.values)->invalidate();
  updateUncertaintyData();
  autoscale();
}

namespace {
/// Qwt makes an item's legend entry when it is attached; this takes it out again where `shown` is false.
void showInLegend(QwtPlot* plot, QwtPlotItem* item, bool shown) {
  if (shown) return;
  item->detach();
  item->setItemAttribute(QwtPlotItem::Legend, false);
  item->attach(plot);
}
}  // namespace

void FigureWidget::addUncertaintyItems() {
  band_items_ = {};
  if (!uncertainty_ || uncertainty_->band.empty()) return;
  const MonteCarloResult& mc = *uncertainty_;
  const QString robots = QString::number(mc.size()) + " sampled robots";
  if (spec_.trajectory) {
    // A band has no natural shape in the plane: the kept runs, faint, and the path of the
    // per-time medians of x and y.
    for (std::size_t i = 0; i < mc.kept.size(); ++i) {
      QwtPlotCurve* c = addCurve(plot_, i == 0 ? QString("%1 of %2").arg(mc.kept.size()).arg(robots) : QString("sampled robot"),
                                 new QwtPointSeriesData(), QColor(31, 78, 156, 40), Qt::SolidLine);
      showInLegend(plot_, c, i == 0);
      c->setZ(c->z() - 2);
      band_items_.kept.push_back(c);
    }
    QwtPlotCurve* m = addCurve(plot_, "median of " + robots, new QwtPointSeriesData(), QColor(20, 120, 60), Qt::DotLine);
    m->setPen(QPen(QColor(20, 120, 60), 1.5, Qt::DotLine));
    m->setZ(m->z() - 1);
    band_items_.median_path = m;
  } else {
    bool first = true;
    for (const CurveSpec& c : spec_.curves) {
      if (!c.band) continue;
      const int axis = c.right_axis ? QwtPlot::yRight : QwtPlot::yLeft;
      QColor fill = c.color;
      fill.setAlpha(55);
      auto* area = new QwtPlotIntervalCurve(first ? "p5–p95 of " + robots : c.title + " p5–p95");
      area->setPen(QPen(Qt::NoPen));
      area->setBrush(fill);
      area->setStyle(QwtPlotIntervalCurve::Tube);
      area->setYAxis(axis);
      area->setZ(5);
      area->setItemAttribute(QwtPlotItem::Legend, first);
      area->attach(plot_);
      QColor line = c.color;
      line.setAlpha(170);
      QwtPlotCurve* m = addCurve(plot_, first ? QString("median") : c.title + " median", new QwtPointSeriesData(), line,
                                 Qt::DotLine, axis);
      m->setPen(QPen(line, 1.2, Qt::DotLine));
      m->setZ(6);
      showInLegend(plot_, m, first);
      band_items_.bands.push_back({*c.band, area, m});
      first = false;
    }
  }
  band_items_.built = true;
  updateUncertaintyData();
}

void FigureWidget::updateUncertaintyData() {
  const MonteCarloResult& mc = *uncertainty_;
  const Band& band = mc.band;
  for (std::size_t i = 0; i < band_items_.kept.size() && i < mc.kept.size(); ++i)
    band_items_.kept[i]->setData(  // shares the result's log (aliasing), no copy
        new RunSeries(std::shared_ptr<const RunLog>(uncertainty_, &mc.kept[i]), sample_value::x, sample_value::y));
  if (band_items_.median_path) {
    QVector<QPointF> median;
    median.reserve(static_cast<int>(band.t.size()));
    const auto& mx = band.mid(BandSignal::X);
    const auto& my = band.mid(BandSignal::Y);
    for (std::size_t k = 0; k < band.t.size(); ++k) median.append({mx[k], my[k]});
    band_items_.median_path->setSamples(median);
  }
  for (const BandItems::Signal& b : band_items_.bands) {
    const auto& lo = band.low(b.signal);
    const auto& mid = band.mid(b.signal);
    const auto& hi = band.high(b.signal);
    QVector<QwtIntervalSample> interval;
    QVector<QPointF> median;
    interval.reserve(static_cast<int>(band.t.size()));
    median.reserve(static_cast<int>(band.t.size()));
    for (std::size_t k = 0; k < band.t.size(); ++k) {
      interval.append(QwtIntervalSample(band.t[k], lo[k], hi[k]));
      median.append({band.t[k], mid[k]});
    }
    b.area->setSamples(interval);
    b.median->setSamples(median);
  }
}

namespace {
/// The baseline's one legend entry: every ghost curve hides and shows with it, so that a pinned
/// run adds one entry to a legend instead of one per curve.
const QString kBaselineEntry = "baseline (faded)";
constexpr int kLegendEntryRtti = QwtPlotItem::Rtti_PlotUserItem + 1;

class LegendEntry : public QwtPlotItem {
 public:
  LegendEntry(const QString& title, const QColor& colour) : QwtPlotItem(QwtText(title)), colour_(colour) {
    setItemAttribute(QwtPlotItem::Legend, true);
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setLegendIconSize(QSize(16, 8));
  }
  int rtti() const override { return kLegendEntryRtti; }
  void draw(QPainter*, const QwtScaleMap&, const QwtScaleMap&, const QRectF&) const override {}
  QwtGraphic legendIcon(int, const QSizeF& size) const override {
    QwtGraphic icon;
    icon.setDefaultSize(size);
    QPainter painter(&icon);
    painter.setPen(QPen(colour_, 2.0));
    painter.drawLine(QPointF(0.0, size.height() / 2), QPointF(size.width(), size.height() / 2));
    return icon;
  }

 private:
  QColor colour_;
};

bool isGhost(const QString& title) { return title.endsWith(" (baseline)"); }
}  // namespace

void FigureWidget::rebuild() {
  plot_->detachItems(kLegendEntryRtti, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotIntervalCurve, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotMarker, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotTextLabel, true);
  run_curves_.clear();
  cursor_ = {};
  start_markers_ = {nullptr, nullptr};
  addUncertaintyItems();
  // The baseline first, so that the current run is drawn over its ghost.
  for (const bool ghost : {true, false}) {
    const std::shared_ptr<const RunLog>& log = ghost ? baseline_ : log_;
    if (!log) continue;
    const auto colourOf = [&](const CurveSpec& c) {
      QColor colour = c.color;
      if (ghost) colour.setAlpha(90);
      return colour;
    };
    const auto titleOf = [&](const CurveSpec& c) { return ghost ? c.title + " (baseline)" : c.title; };
    if (spec_.trajectory) {
      const SampleValue xs[2] = {xRef, sample_value::x}, ys[2] = {yRef, sample_value::y};
      for (std::size_t i = 0; i < 2; ++i) {
        QwtPlotCurve* curve = addCurve(plot_, titleOf(spec_.curves[i]), new RunSeries(RunColumns::of(log), log, xs[i], ys[i]),
                                       colourOf(spec_.curves[i]), spec_.curves[i].style);
        if (!ghost) run_curves_.push_back({curve, xs[i], ys[i]});
        showInLegend(plot_, curve, !ghost);
      }
      if (!ghost && !log->samples.empty()) {
        const Sample& first = log->samples.front();
        const auto marker = [&](double mx, double my, QwtSymbol::Style style, const QColor& color, const QString& label) {
          auto* m = new QwtPlotMarker(label);
          m->setSymbol(new QwtSymbol(style, QBrush(color), QPen(Qt::black, 1.0), QSize(10, 10)));
          m->setValue(mx, my);
          m->setItemAttribute(QwtPlotItem::Legend, true);
          m->attach(plot_);
          return m;
        };
        start_markers_[0] = marker(first.x_r, first.y_r, QwtSymbol::Rect, kGrey, "reference start");
        start_markers_[1] = marker(first.x, first.y, QwtSymbol::Ellipse, kBlue, "robot start");
      }
      if (!ghost && measured_pose_) {
        // What the controller saw: the noisy positions, as dots under the true path.
        QwtPlotCurve* measured = addCurve(plot_, "robot (measured)",
                                          new RunSeries(RunColumns::of(log), log, sample_value::xMeasured, sample_value::yMeasured),
                                          QColor(31, 78, 156, 110), Qt::NoPen);
        measured->setStyle(QwtPlotCurve::Dots);
        measured->setPen(QPen(QColor(31, 78, 156, 110), 3.0));
        measured->setZ(measured->z() - 1);
        run_curves_.push_back({measured, sample_value::xMeasured, sample_value::yMeasured});
      }
    } else {
      for (const CurveSpec& c : spec_.curves) {
        QwtPlotCurve* curve = addCurve(plot_, titleOf(c), new RunSeries(RunColumns::of(log), log, time, c.y), colourOf(c), c.style,
                                       c.right_axis ? QwtPlot::yRight : QwtPlot::yLeft);
        if (!ghost) run_curves_.push_back({curve, time, c.y});
        showInLegend(plot_, curve, !ghost);
      }
      if (!ghost && torque_limit_ && spec_.id == "torque" && !log->samples.empty()) {
        // The drives' bounds as curves over the run (so that the axis always shows them) and what
        // the controller asked for where they clamped it.
        const double t0 = log->samples.front().t, t1 = log->samples.back().t;
        // The bounds widen the axis only where the torques come near them (a quarter of τ_max):
        // far below, they would flatten the torques into a line; the legend and the scores still say.
        double peak = 0.0;
        for (const Sample& k : log->samples)
          peak = std::max({peak, std::abs(k.tau_r), std::abs(k.tau_l), std::abs(k.tau_r_cmd), std::abs(k.tau_l_cmd)});
        for (const double sign : {1.0, -1.0}) {
          auto* bound = new QwtPlotCurve(sign > 0 ? "drive limit ±τ_max" : "−τ_max");
          bound->setSamples(QVector<QPointF>{{t0, sign * *torque_limit_}, {t1, sign * *torque_limit_}});
          bound->setPen(QPen(QColor(190, 30, 30), 1.5, Qt::DotLine));
          bound->setItemAttribute(QwtPlotItem::Legend, sign > 0);
          bound->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
          bound->setItemAttribute(QwtPlotItem::AutoScale, peak >= 0.25 * *torque_limit_);
          bound->attach(plot_);
        }
        const SampleValue commanded[2] = {sample_value::tauRCommanded, sample_value::tauLCommanded};
        const char* names[2] = {"τ_r commanded", "τ_l commanded"};
        const QColor colours[2] = {QColor(31, 78, 156, 100), QColor(230, 120, 20, 100)};
        for (int i = 0; i < 2; ++i) {
          QwtPlotCurve* c = addCurve(plot_, names[i], new RunSeries(RunColumns::of(log), log, time, commanded[i]), colours[i], Qt::DotLine);
          c->setPen(QPen(colours[i], 1.0, Qt::DotLine));
          c->setZ(c->z() - 1);
          run_curves_.push_back({c, time, commanded[i]});
        }
      }
    }
  }
  if (baseline_) (new LegendEntry(kBaselineEntry, QColor(90, 90, 90, 110)))->attach(plot_);
  if (compact_)  // a small multiple: one-pixel plain lines, which the raster engine draws without its path
                 // stroker (several times faster than 2-pixel antialiased ones, dashes included)
    for (QwtPlotItem* item : plot_->itemList(QwtPlotItem::Rtti_PlotCurve)) {
      auto* curve = static_cast<QwtPlotCurve*>(item);
      curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
      QPen pen = curve->pen();
      pen.setWidthF(1.0);
      curve->setPen(pen);
    }
  auto* legend = qobject_cast<QwtLegend*>(plot_->legend());
  // A legend entry takes the focus by a click, never by Tab: Tab walked into every entry of every
  // plot (issue 27) on its way from one panel to the next.
  if (legend)
    for (QWidget* w : legend->findChildren<QWidget*>())
      if (w->focusPolicy() & Qt::TabFocus) w->setFocusPolicy(Qt::ClickFocus);
  const bool baseline_hidden = hidden_.count(kBaselineEntry) != 0;
  for (QwtPlotItem* item : plot_->itemList()) {
    const QString title = item->title().text();
    const bool hide = hidden_.count(title) != 0 || (baseline_hidden && isGhost(title));
    item->setVisible(!hide);
    if (legend)
      if (auto* label = qobject_cast<QwtLegendLabel*>(legend->legendWidget(plot_->itemToInfo(item)))) {
        label->setChecked(hide);
        // A hidden curve's entry is greyed out, not only drawn pressed (which reads as "on").
        QPalette palette = label->palette();
        const QColor text = hide ? QColor(150, 150, 150) : legend->palette().color(QPalette::WindowText);
        palette.setColor(QPalette::WindowText, text);
        palette.setColor(QPalette::Text, text);
        label->setPalette(palette);
      }
  }
  createCursor();
  updateCursor();
  autoscale();
}

namespace {
/// The sample at or just after t (the last one past the end).
const Sample* sampleAt(const RunLog* log, double t) {
  if (!log || log->samples.empty()) return nullptr;
  const auto it = std::lower_bound(log->samples.begin(), log->samples.end(), t - 1e-9,
                                   [](const Sample& s, double value) { return s.t < value; });
  return it == log->samples.end() ? &log->samples.back() : &*it;
}

QString valueText(double v) { return QString::number(v, 'g', 4); }

/// A curve's name without its explanation: "v_c (commanded)" → "v_c", "e3 = θ_r − θ" → "e3".
QString shortTitle(const QString& title) {
  QString t = title;
  for (const QString& cut : {QString(" ("), QString(" = ")}) {
    const int at = t.indexOf(cut);
    if (at > 0) t = t.left(at);
  }
  return t;
}

/// Wheel zoom that tells when the user changed the view.
class Magnifier final : public QwtPlotMagnifier {
 public:
  Magnifier(QWidget* canvas, std::function<void()> on_change) : QwtPlotMagnifier(canvas), on_change_(std::move(on_change)) {
    setMouseButton(Qt::NoButton);  // the right button is the zoomer's "back to the whole run"
    setWheelFactor(1.1);           // wheel forward zooms in
  }

 protected:
  void rescale(double factor) override {
    QwtPlotMagnifier::rescale(factor);
    on_change_();
  }

 private:
  std::function<void()> on_change_;
};
}  // namespace

void FigureWidget::setTimeCursor(std::optional<double> t_s, std::optional<double> chosen_s) {
  cursor_t_ = t_s;
  chosen_t_ = t_s && chosen_s && *chosen_s > *t_s + 1e-9 ? chosen_s : std::nullopt;
  updateCursor();  // moves the cursor's items: playback replots each plot once per frame, nothing is rebuilt
  plot_->replot();
}

QString FigureWidget::cursorText() const { return cursorText(true); }

QString FigureWidget::cursorText(bool side_by_side) const {
  if (!cursor_t_) return {};
  QStringList lines{chosen_t_ ? QString("t = %1 s, end (%2 s kept)").arg(*cursor_t_, 0, 'f', 2).arg(*chosen_t_, 0, 'f', 2)
                              : QString("t = %1 s").arg(*cursor_t_, 0, 'f', 2)};
  const Sample* s = sampleAt(log_.get(), *cursor_t_);
  const Sample* b = hidden_.count(kBaselineEntry) == 0 ? sampleAt(baseline_.get(), *cursor_t_) : nullptr;
  if (s == nullptr && b == nullptr) return lines.join('\n');
  // The reference is the same for both runs unless the case's was changed since the pin: named once.
  const bool same_reference = s != nullptr && b != nullptr && b->x_r == s->x_r && b->y_r == s->y_r;
  if (b != nullptr && s != nullptr && !side_by_side) {
    // Stacked: the run's lines, then the baseline's, each named so (for a plot too narrow for
    // the two values side by side).
    QStringList run = cursorLinesOf(*s, false, QString()), base = cursorLinesOf(*b, true, " (baseline)");
    if (spec_.trajectory && same_reference) base.removeLast();  // its "ref." line
    return (lines + run + base).join('\n');
  }
  // With a baseline in view each line holds both values, "run | baseline", so that the box is as
  // tall as without one.
  if (b != nullptr) lines.front() += s != nullptr ? " (run | baseline)" : " (baseline)";
  // A run's curve hidden by its legend entry shows "–" where its value was; the baseline's stays.
  const auto both = [&](const auto& text_of, bool run_shown) {
    const QString run = s != nullptr && run_shown ? text_of(*s) : QString("–");
    if (s == nullptr) return text_of(*b);
    return b != nullptr ? run + " | " + text_of(*b) : run;
  };
  if (spec_.trajectory) {
    lines << "robot " + both([](const Sample& x) { return valueText(x.x) + ", " + valueText(x.y); }, true);
    const auto reference = [](const Sample& x) { return valueText(x.x_r) + ", " + valueText(x.y_r); };
    lines << "ref. " + (same_reference ? reference(*s) : both(reference, true));
  } else {
    for (const CurveSpec& c : spec_.curves) {
      const bool run_shown = hidden_.count(c.title) == 0;
      if (run_shown || b != nullptr)
        lines << shortTitle(c.title) + " = " + both([&](const Sample& x) { return valueText(c.y(x)); }, run_shown);
    }
  }
  return lines.join('\n');
}

QStringList FigureWidget::cursorLinesOf(const Sample& x, bool baseline, const QString& suffix) const {
  QStringList lines;
  if (spec_.trajectory) {
    lines << "robot" + suffix + " " + valueText(x.x) + ", " + valueText(x.y);
    lines << "ref." + suffix + " " + valueText(x.x_r) + ", " + valueText(x.y_r);
  } else {
    for (const CurveSpec& c : spec_.curves)
      if (baseline || hidden_.count(c.title) == 0) lines << shortTitle(c.title) + suffix + " = " + valueText(c.y(x));
  }
  return lines;
}

QRectF FigureWidget::cursorBox() const {
  return cursor_.values && cursor_.values->isVisible() ? static_cast<const CursorBox*>(cursor_.values)->lastBox() : QRectF();
}

void FigureWidget::createCursor() {
  // These markers have no legend entry: the legend stays the run's curves. They are made once per
  // set of curves and only moved (updateCursor) while the time changes.
  const auto attach = [this](QwtPlotItem* item, double z) {
    item->setZ(z);
    item->setVisible(false);
    item->attach(plot_);
  };
  if (spec_.trajectory) {
    for (const bool robot : {true, false}) {
      auto* m = new QwtPlotMarker(robot ? "robot at t" : "reference at t");
      m->setSymbol(new QwtSymbol(robot ? QwtSymbol::Ellipse : QwtSymbol::Rect, QBrush(robot ? kCursorColour : Qt::white),
                                 QPen(kCursorColour, 2.0), QSize(11, 11)));
      attach(m, 1000);
      (robot ? cursor_.robot : cursor_.reference) = m;
    }
  } else {
    cursor_.line = new QwtPlotMarker("time cursor");
    cursor_.line->setLineStyle(QwtPlotMarker::VLine);
    cursor_.line->setLinePen(QPen(kCursorColour, 1.0, Qt::SolidLine));
    attach(cursor_.line, 1000);
  }
  cursor_.values = new CursorBox();
  cursor_.values->setMargin(4);
  attach(cursor_.values, 1001);
}

void FigureWidget::updateCursor() {
  const Sample* s = cursor_t_ ? sampleAt(log_.get(), *cursor_t_) : nullptr;
  const bool shown = cursor_t_.has_value() && (!spec_.trajectory || s != nullptr);
  for (QwtPlotItem* item : {static_cast<QwtPlotItem*>(cursor_.robot), static_cast<QwtPlotItem*>(cursor_.reference),
                            static_cast<QwtPlotItem*>(cursor_.line), static_cast<QwtPlotItem*>(cursor_.values)})
    if (item) item->setVisible(shown);
  if (!shown || !cursor_.values) return;
  // The box's texts, in the order tried: the values side by side at 9 and 8 pt, the same with
  // "run | baseline" on a line of its own, stacked at 8 pt, the second at 7 pt (CursorBox draws
  // the first that fits the canvas, else the one that overflows it least).
  const auto styled = [](const QString& text, int points) {
    QwtText label(text);
    label.setColor(kCursorColour);
    label.setBackgroundBrush(QColor(255, 255, 255, 220));
    label.setFont(QFont("DejaVu Sans", points));
    label.setBorderRadius(3.0);
    label.setBorderPen(QPen(kCursorColour, 0.5));
    return label;
  };
  const QString side_by_side = cursorText(true), stacked = cursorText(false);
  std::vector<QwtText> variants{styled(side_by_side, 9), styled(side_by_side, 8)};
  if (stacked != side_by_side) {
    // The header is the widest line side by side: on a line of its own it may let that fit.
    QString split = side_by_side;
    split.replace(" (run | baseline)\n", "\nrun | baseline\n");
    variants.push_back(styled(split, 8));
    variants.push_back(styled(stacked, 8));
    variants.push_back(styled(split, 7));  // the last resort of a very small plot
  }
  const QwtText label = variants.front();
  // The box goes in the corner that hides the least (CursorBox); when several hide nothing, the
  // top corner away from the cursor (the trajectory: the corner opposite the robot).
  const QwtInterval shown_x = plot_->axisInterval(QwtPlot::xBottom);
  const auto far_side = [&](double x) { return x > shown_x.minValue() + 0.5 * shown_x.width() ? Qt::AlignLeft : Qt::AlignRight; };
  const auto other = [](Qt::Alignment a, Qt::Alignment one, Qt::Alignment two) { return a == one ? two : one; };
  Qt::Alignment h = Qt::AlignRight, v = Qt::AlignTop;
  if (spec_.trajectory) {
    cursor_.robot->setValue(s->x, s->y);
    cursor_.reference->setValue(s->x_r, s->y_r);
    const QwtInterval shown_y = plot_->axisInterval(QwtPlot::yLeft);
    h = far_side(s->x);
    v = s->y > shown_y.minValue() + 0.5 * shown_y.width() ? Qt::AlignBottom : Qt::AlignTop;
  } else {
    cursor_.line->setXValue(*cursor_t_);
    h = far_side(*cursor_t_);
  }
  const Qt::Alignment h2 = other(h, Qt::AlignLeft, Qt::AlignRight), v2 = other(v, Qt::AlignTop, Qt::AlignBottom);
  static_cast<CursorBox*>(cursor_.values)->setPreference({h | v, h | v2, h2 | v, h2 | v2});
  static_cast<CursorBox*>(cursor_.values)->setVariants(std::move(variants));
  cursor_.values->setText(label);
}

void FigureWidget::enableInteraction(std::function<void(double)> on_time_picked) {
  if (interactive_) return;
  interactive_ = true;
  QWidget* canvas = plot_->canvas();
  new Magnifier(canvas, [this] { user_view_ = true; });
  for (const auto& [button, modifiers] : {std::pair{Qt::MiddleButton, Qt::KeyboardModifiers(Qt::NoModifier)},
                                          std::pair{Qt::LeftButton, Qt::KeyboardModifiers(Qt::ControlModifier)}}) {
    auto* panner = new QwtPlotPanner(canvas);
    panner->setMouseButton(button, modifiers);
    connect(panner, &QwtPanner::panned, this, [this](int, int) { user_view_ = true; });
  }
  zoomer_ = new QwtPlotZoomer(QwtPlot::xBottom, QwtPlot::yLeft, canvas);
  zoomer_->setRubberBandPen(QPen(QColor(31, 78, 156), 1.0, Qt::DashLine));
  zoomer_->setTrackerMode(QwtPicker::AlwaysOff);
  if (!spec_.y2_title.isEmpty()) {
    // A second zoomer on the same mouse strokes zooms the right axis along (no band of its own).
    right_zoomer_ = new QwtPlotZoomer(QwtPlot::xBottom, QwtPlot::yRight, canvas);
    right_zoomer_->setRubberBand(QwtPicker::NoRubberBand);
    right_zoomer_->setTrackerMode(QwtPicker::AlwaysOff);
  }
  // A right click goes to the zoom base, which is the automatic view: the whole run.
  connect(zoomer_, &QwtPlotZoomer::zoomed, this, [this](const QRectF&) {
    if (zoomer_->zoomRectIndex() == 0)
      resetZoom();
    else
      user_view_ = true;
  });
  if (on_time_picked && !spec_.trajectory) {
    auto* picker = new QwtPlotPicker(QwtPlot::xBottom, QwtPlot::yLeft, QwtPicker::NoRubberBand, QwtPicker::AlwaysOff, canvas);
    picker->setStateMachine(new QwtPickerClickPointMachine());
    picker->setMousePattern(QwtEventPattern::MouseSelect1, Qt::LeftButton, Qt::ShiftModifier);
    connect(picker, qOverload<const QPointF&>(&QwtPlotPicker::selected), this,
            [on_time_picked](const QPointF& p) { on_time_picked(p.x()); });
  }
  auto* legend = new QwtLegend();
  legend->setDefaultItemMode(QwtLegendData::Checkable);
  legend->setMaxColumns(4);
  legend->setToolTip("Click an entry to hide or show its curve");
  // Tight rows: in a laptop's narrow plot three rows of entries fit without a scroll bar.
  if (QLayout* rows = legend->contentsWidget()->layout()) {
    rows->setSpacing(0);
    rows->setContentsMargins(0, 0, 0, 0);
  }
  plot_->insertLegend(legend, QwtPlot::BottomLegend);
  useScreenFonts(*plot_);
  connect(legend, &QwtLegend::checked, this, [this](const QVariant& info, bool on, int) {
    if (QwtPlotItem* item = plot_->infoToItem(info)) setCurveHidden(item->title().text(), on);
  });
  rebuild();
}

void FigureWidget::setCurveHidden(const QString& title, bool hidden) {
  if (hidden)
    hidden_.insert(title);
  else
    hidden_.erase(title);
  rebuild();
}

QRectF FigureWidget::dataBounds() const {
  QRectF bounds;
  for (const std::shared_ptr<const RunLog>* log : {&log_, &baseline_})
    if (*log && !(*log)->samples.empty()) {
      // The run's columns have the ranges already (made for its curves).
      const std::shared_ptr<const RunColumns> c = RunColumns::of(*log);
      const auto [x0, x1] = c->range(sample_value::x);
      const auto [y0, y1] = c->range(sample_value::y);
      const auto [xr0, xr1] = c->range(sample_value::xRef);
      const auto [yr0, yr1] = c->range(sample_value::yRef);
      const QRectF path(QPointF(std::min(x0, xr0), std::min(y0, yr0)), QPointF(std::max(x1, xr1), std::max(y1, yr1)));
      bounds = bounds.isNull() ? path : bounds.united(path);
    }
  if (uncertainty_)
    for (const RunLog& log : uncertainty_->kept)
      if (!log.samples.empty()) bounds = bounds.isNull() ? pathBounds(log) : bounds.united(pathBounds(log));
  // A user's waypoints are in view with their handles, also those the run does not reach.
  if (!extra_bounds_.isNull() && !bounds.isNull()) {
    const double margin = 0.04 * std::max(extra_bounds_.width(), extra_bounds_.height());
    bounds = bounds.united(extra_bounds_.adjusted(-margin, -margin, margin, margin));
  }
  return bounds;
}

void FigureWidget::resetZoom() {
  user_view_ = false;
  fitted_.reset();  // fitted again, whatever the last fit was
  autoscale();
}

void FigureWidget::autoscale() {
  if (view_held_) return;
  if (!user_view_) {
    if (spec_.trajectory && (interactive_ || compact_) && (log_ || baseline_)) {
      // The paths' bounds, widened to a step of about a fiftieth of their extent: a slider step
      // that moves the path by less keeps the axes exactly (their tick labels, measured and laid
      // out again on every change of a scale, and the fit's two layout rounds are skipped).
      const QRectF paths = dataBounds();
      if (!paths.isNull()) {
        const double q = std::pow(10.0, std::floor(std::log10(std::max({paths.width(), paths.height(), 0.1}) / 50.0)));
        const QRectF bounds(QPointF(std::floor(paths.left() / q) * q, std::floor(paths.top() / q) * q),
                            QPointF(std::ceil(paths.right() / q) * q, std::ceil(paths.bottom() / q) * q));
        const auto now = [&] {
          return FitKey{bounds, plot_->size(), plot_->canvas()->size(), plot_->axisInterval(QwtPlot::xBottom),
                        plot_->axisInterval(QwtPlot::yLeft)};
        };
        if (fitted_ != now()) {
          fitEqualScalesOnScreen(*plot_, bounds);
          fitted_ = now();  // what the fit left: another change of the axes (a zoom) makes the next call fit again
        }
      }
    } else {
      for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft, QwtPlot::yRight}) plot_->setAxisAutoScale(axis, true);
    }
  }
  plot_->replot();
  if (!user_view_)
    for (QwtPlotZoomer* z : {zoomer_, right_zoomer_})
      if (z) z->setZoomBase(false);
}

void FigureWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (spec_.trajectory && (interactive_ || compact_) && !user_view_) autoscale();
}

bool FigureWidget::eventFilter(QObject* watched, QEvent* event) {
  // The legend is laid out after the curves are attached (a pinned baseline adds an entry, and a
  // row): the canvas changes size with no resize of the plot, and the fit must follow it.
  // Only a change of its height: the width follows the y axis's tick labels, which the fit's own
  // two rounds settle (fitting on each would chase them back and forth).
  if (event->type() == QEvent::Resize && plot_ && watched == plot_->canvas() && spec_.trajectory &&
      (interactive_ || compact_) && !user_view_ && fitted_) {
    const auto* resize = static_cast<QResizeEvent*>(event);
    if (resize->size().height() != fitted_->canvas.height())
      QMetaObject::invokeMethod(this, [this] { autoscale(); }, Qt::QueuedConnection);
  }
  return QWidget::eventFilter(watched, event);
}

void FigureWidget::setTextVisible(bool visible) {
  fitted_.reset();  // another layout: the trajectory's equal scales are fitted again
  setTexts(plot_, spec_.title, spec_.x_title, spec_.y_title, spec_.y2_title, visible);
}

void FigureWidget::setCompact() {
  compact_ = true;
  setTextVisible(false);  // forgets the trajectory's fit too
  for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft, QwtPlot::yRight}) plot_->enableAxis(axis, false);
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

void FigureWidget::prepareFor(const QSizeF& logical_size) {
  fitted_.reset();  // a file's layout: the window's fit is made again next time
  resize(logical_size.toSize());
  if (spec_.trajectory) {
    const QRectF bounds = dataBounds();
    if (!bounds.isNull()) fitEqualScales(*plot_, bounds, logical_size);
  }
  plot_->replot();
}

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
  const bool pso = name == "pso";
  title_ = pso ? QString("PSO convergence") : QString::fromStdString(name) + " convergence";
  mean_label_ = pso ? "mean of the swarm" : "mean of the population";
  QwtText title = plot_->title();  // keeps its font
  if (title.isEmpty()) return;       // texts hidden (setTextVisible(false)) stay hidden
  title.setText(title_);
  plot_->setTitle(title);
}

void ConvergenceWidget::setTextVisible(bool visible) {
  setTexts(plot_, title_, "iteration", y_title_, "", visible);
}

namespace {
/// A curve whose run series is decimated to its plot's pixel columns while it is painted
/// (RunSeries::beginView): the cost of a paint follows the plot's width, not the run's length.
class DecimatedCurve final : public QwtPlotCurve {
 public:
  using QwtPlotCurve::QwtPlotCurve;

 protected:
  void drawSeries(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map, const QRectF& canvas_rect, int from,
                  int to) const override {
    const auto* series = dynamic_cast<const RunSeries*>(data());
    if (series == nullptr || from != 0 || to != -1) return QwtPlotCurve::drawSeries(painter, x_map, y_map, canvas_rect, from, to);
    series->beginView(x_map, y_map);
    QwtPlotCurve::drawSeries(painter, x_map, y_map, canvas_rect, 0, -1);
    series->endView();
  }
};
}  // namespace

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
