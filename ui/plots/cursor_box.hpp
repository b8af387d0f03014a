#pragma once
// The time cursor's box of values on a FigureWidget's canvas.

#include <array>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <qwt_plot_textlabel.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

namespace wmr::ui {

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
  void draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map, const QRectF& canvas_rect) const override;

 private:
  static constexpr double kCell = 6.0;  ///< [px]

  /// The box in a corner, on whole pixels (a crisp border and text, as Qwt's own label draws).
  static QRectF boxAt(const QRectF& inner, const QSizeF& size, Qt::Alignment corner);

  /// (markers under the box, curve cells under it).
  std::pair<int, double> covered(const QRectF& box, const QRectF& canvas) const;

  void fillGrid(const QwtScaleMap& x_map, const QwtScaleMap& y_map, const QRectF& canvas) const;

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

}  // namespace wmr::ui
