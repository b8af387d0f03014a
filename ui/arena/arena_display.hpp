#pragma once
// What the robot view shows, whichever way it is drawn: one run and one of its samples. The two
// renderers (ArenaWidget: a QOpenGLWidget on the window's GL; ImageArena: OSMesa into an image)
// are both an ArenaDisplay, so the robot view holds one and never asks which it has.

#include <cstddef>
#include <memory>

#include "arena/arena_scene.hpp"
#include "model/robot_params.hpp"
#include "sim/run_log.hpp"

class QWidget;

namespace wmr::ui {

class ArenaDisplay {
 public:
  virtual ~ArenaDisplay() = default;

  /// Shows a new run at its last sample.
  void setRun(std::shared_ptr<const RunLog> log, const RobotParams& robot);
  void setSampleIndex(std::size_t k);
  /// The run's extent as shown (ArenaView::fitting; no pixel size).
  const ArenaView& fittedView() const { return fitted_; }
  /// The widget that draws it (the display itself).
  virtual QWidget* widget() = 0;

 protected:
  /// The scene of the sample shown, fitted into width × height pixels.
  ArenaFrame frame(int width_px, int height_px) const;
  /// Asks for a repaint (QWidget::update()).
  virtual void redraw() = 0;

 private:
  std::shared_ptr<const RunLog> log_;
  RobotParams robot_;
  std::size_t k_ = 0;
  ArenaView fitted_;  ///< the run's extent (ArenaView::fitting), taken once per run, not per frame
};

}  // namespace wmr::ui
