#pragma once
// The Robot view panel: the arena (the same GL 3.3 renderer either in a QOpenGLWidget, or through
// OSMesa into an image — on the offscreen platform, where QOpenGLWidget has no context, and where
// the window system's GL is a software one), play/pause, speed, and a time
// slider whose time is the time cursor of every plot.

#include <memory>

#include <QElapsedTimer>
#include <QString>
#include <QTimer>
#include <QWidget>

#include "arena/arena_display.hpp"
#include "model/robot_params.hpp"
#include "sim/run_log.hpp"

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace wmr::ui {

class OffscreenArena;

/// The arena drawn by OSMesa into an image, for the offscreen platform (tests, benchmarks).
class ImageArena : public QWidget, public ArenaDisplay {
 public:
  explicit ImageArena(QWidget* parent = nullptr);
  ~ImageArena() override;
  QWidget* widget() override { return this; }
  /// The last frame drawn (for tests).
  QImage lastFrame() const { return frame_; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void redraw() override { update(); }

 private:
  void draw();
  std::unique_ptr<OffscreenArena> arena_;
  QImage frame_;
};

/// How the robot view draws: OSMesa into an image, or a QOpenGLWidget. WMR_ROBOT_VIEW=gl or
/// osmesa forces one; by default the window's GL is used unless it is a software renderer.
struct RobotViewBackend {
  bool osmesa = true;
  QString description;  ///< e.g. "OpenGL window (Mesa Intel(R) UHD Graphics 620)"
};
RobotViewBackend chooseRobotViewBackend();

class RobotView : public QWidget {
  Q_OBJECT

 public:
  explicit RobotView(QWidget* parent = nullptr);
  ~RobotView() override;

  /// Shows a new run at the time the user chose, clamped to the run. A run that ended early (it
  /// diverged) shows its last sample and keeps the chosen time for the next run; a whole run
  /// (`whole`) that ends before the chosen time takes its end as the chosen time (a case of
  /// another duration, a click past the last sample): nothing is "kept" beyond a whole run.
  void setRun(std::shared_ptr<const RunLog> log, const RobotParams& robot, bool whole = true);
  /// The user chose t: moves to the sample at or before it (no timeChanged()); past a whole run's
  /// end, its end is the time chosen.
  void setTime(double t_s);
  /// The time of the sample shown.
  double time() const { return t_; }
  /// The time the user chose (slider, plot click, playback): later than time() while the run
  /// shown ends before it.
  double chosenTime() const { return chosen_t_; }
  /// The run shown ends before the chosen time (a diverged run): its last sample is shown.
  bool endsBeforeChosenTime() const;
  QLabel* timeLabel() const { return time_label_; }
  QLabel* keyLabel() const { return key_label_; }
  bool isPlaying() const { return timer_.isActive(); }
  void setPlaying(bool playing);
  QSlider* timeSlider() const { return slider_; }
  /// The arena widget in use: an ArenaWidget or an ImageArena.
  QWidget* arena() const { return display_->widget(); }
  const RobotViewBackend& backend() const { return backend_; }

 Q_SIGNALS:
  void timeChanged(double t_s);

 private:
  void clampChosenTime();  ///< a whole run: the chosen time no later than its end
  void showAt(double t_s);  ///< the sample at or before t_s, without changing the chosen time
  void showSample(std::size_t k);
  void tick();

  std::shared_ptr<const RunLog> log_;
  RobotViewBackend backend_;
  double t_ = 0.0;       ///< the time of the sample shown
  double chosen_t_ = 0.0;  ///< the time the user chose
  bool whole_ = true;      ///< the run shown ran its whole duration (did not diverge)
  double play_t_ = 0.0;  ///< playback's continuous clock
  ArenaDisplay* display_ = nullptr;  ///< owned as a child widget
  QToolButton* play_;
  QComboBox* speed_;
  QSlider* slider_;
  QLabel* time_label_;
  QLabel* key_label_;  ///< the grid's step and the colours' meaning
  QTimer timer_;
  QElapsedTimer clock_;
};

}  // namespace wmr::ui
