#pragma once
// Editing a user's path on the trajectory plot (docs/model.md §13): the waypoints drawn as
// handles over the canvas; a click on the canvas adds one (where it lengthens the path least), a
// drag moves one, a right click or Delete removes one. The reference samples that ask more of the
// drive than it can give are marked too. The editor only changes its own copy of the points and
// says so (changed()); the window turns that into a run and an undo step.

#include <QObject>
#include <QPointF>
#include <QString>
#include <optional>
#include <vector>

#include "trajectory/trajectory_type.hpp"

class QwtPlot;

namespace wmr::ui {


class PathEditor : public QObject {
  Q_OBJECT

 public:
  /// Handles within this many pixels of the mouse are under it.
  static constexpr double kGrabPixels = 8.0;

  explicit PathEditor(QwtPlot* plot);
  ~PathEditor() override;

  /// The path to edit: waypoints of an open path or a lap, and the fewest it may have. Empty
  /// points: nothing to edit (a paper shape or a recording), the handles are hidden.
  void setPath(std::vector<PathPoint> points, bool closed, std::size_t min_points);
  const std::vector<PathPoint>& points() const { return points_; }
  bool active() const { return !points_.empty(); }
  std::optional<std::size_t> selected() const { return selected_; }
  /// Back to the points before the last edit (an edit the window refused).
  void revert();
  /// Reference points drawn as warnings (where the path asks too much of the drive).
  void setFlagged(std::vector<QPointF> points);
  const std::vector<QPointF>& flagged() const { return flagged_; }
  /// Where a new point at p goes: the index it takes in points() (between the two neighbours
  /// whose detour through p is shortest, or before the first or after the last of an open path).
  std::size_t insertionIndex(const QPointF& p) const;

 Q_SIGNALS:
  /// points() changed: `action` names it for the history ("move waypoint 3"); finished is false
  /// while a drag goes on (each move re-simulates; the history takes the drag once, at its end).
  void changed(const QString& action, bool finished);
  /// An edit that was not made, and why (a path at its fewest waypoints).
  void refused(const QString& message);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  std::optional<std::size_t> handleAt(const QPointF& pixel) const;
  QPointF toPlot(const QPointF& pixel) const;
  QPointF toPixel(const PathPoint& p) const;
  void remove(std::size_t i);

  class Overlay;
  QwtPlot* plot_;
  Overlay* overlay_;
  std::vector<PathPoint> points_, before_;  ///< now, and before the edit under way or last made
  bool closed_ = false;
  std::size_t min_points_ = 0;
  std::optional<std::size_t> selected_, dragging_;
  bool dragged_ = false;          ///< the press on a handle has moved it
  std::optional<QPointF> press_;  ///< a left press away from the handles: a click adds, a drag zooms
  bool swallow_right_release_ = false;
  std::vector<QPointF> flagged_;

  friend class Overlay;
};

}  // namespace wmr::ui
