#include "panels/robot_view.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include <QComboBox>
#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

#include "common/demand.hpp"
#include "arena/arena_scene.hpp"
#include "arena/arena_widget.hpp"
#include "arena/offscreen_renderer.hpp"

namespace wmr::ui {

ImageArena::ImageArena(QWidget* parent) : QWidget(parent) { setMinimumSize(160, 120); }
ImageArena::~ImageArena() = default;

void ImageArena::draw() {
  const QSize size = this->size().expandedTo(QSize(16, 16));
  if (!arena_)
    arena_ = std::make_unique<OffscreenArena>(size.width(), size.height());
  else
    arena_->resize(size.width(), size.height());  // same context (a drag of the dock stays smooth); same size: nothing
  const ArenaFrame scene = frame(size.width(), size.height());
  frame_ = arena_->render(scene.triangles, scene.view);
}

void ImageArena::paintEvent(QPaintEvent*) {
  QString failure;
  try {
    draw();
  } catch (const std::exception& e) {
    // An exception must not leave a paint event (Qt does not allow it): say why in the view.
    failure = QString::fromStdString(failureText(e));
  }
  QPainter painter(this);
  if (failure.isEmpty()) {
    painter.drawImage(QPoint(0, 0), frame_);
    return;
  }
  painter.fillRect(rect(), palette().window());
  painter.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, failure);
}

RobotViewBackend chooseRobotViewBackend() {
  const QString forced = qEnvironmentVariable("WMR_ROBOT_VIEW");
  if (QGuiApplication::platformName() == "offscreen") return {true, "OSMesa (the offscreen platform has no GL context)"};
  if (forced == "osmesa") return {true, "OSMesa (WMR_ROBOT_VIEW=osmesa)"};
  if (forced == "gl") return {false, "OpenGL window (WMR_ROBOT_VIEW=gl)"};
  // Ask the window system's GL what it is. A software renderer makes every frame of a window that
  // holds a QOpenGLWidget go through GL composition (about 15 ms per frame measured on llvmpipe
  // under Xvfb), so there the view is drawn by OSMesa into an image instead.
  QOpenGLContext context;
  context.setFormat(QSurfaceFormat::defaultFormat());
  QOffscreenSurface surface;
  surface.setFormat(context.format());
  surface.create();
  if (!context.create() || !surface.isValid() || !context.makeCurrent(&surface))
    return {true, "OSMesa (no OpenGL context from the window system)"};
  const auto* name = reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER));
  const QString renderer = name ? QString::fromLatin1(name) : QString("unknown");
  context.doneCurrent();
  for (const char* software : {"llvmpipe", "softpipe", "swrast", "Software"})
    if (renderer.contains(software, Qt::CaseInsensitive)) return {true, "OSMesa (the window system's GL is software: " + renderer + ")"};
  return {false, "OpenGL window (" + renderer + ")"};
}

RobotView::RobotView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  backend_ = chooseRobotViewBackend();
  if (backend_.osmesa) {
    display_ = new ImageArena(this);
  } else {
    auto* gl = new ArenaWidget(this);
    gl->setMinimumSize(160, 120);
    display_ = gl;
  }
  // A click on the arena takes the focus from the control that had it (a case list, say), so
  // that Space then plays the view instead of opening that list again.
  display_->widget()->setFocusPolicy(Qt::ClickFocus);
  layout->addWidget(display_->widget(), 1);
  // The scale and what the colours are: the arena itself has no text.
  key_label_ = new QLabel(this);
  key_label_->setWordWrap(true);
  key_label_->setStyleSheet("color: #555");
  key_label_->setToolTip("The arena's grid lines, the reference path and the robot's path so far; the grey robot is "
                         "the reference pose at t, the orange one the robot");
  layout->addWidget(key_label_);
  auto* controls = new QHBoxLayout();
  play_ = new QToolButton(this);
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip("Play / pause (Space)");
  speed_ = new QComboBox(this);
  for (const double s : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0}) speed_->addItem(QString("%1×").arg(s), s);
  speed_->setCurrentIndex(2);
  speed_->setToolTip("Playback speed against the simulated time");
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setToolTip("Time: moves the robot and the time cursor of every plot");
  time_label_ = new QLabel("t = 0.00 s", this);
  time_label_->setMinimumWidth(90);
  controls->addWidget(play_);
  controls->addWidget(speed_);
  controls->addWidget(slider_, 1);
  controls->addWidget(time_label_);
  layout->addLayout(controls);

  connect(play_, &QToolButton::clicked, this, [this] { setPlaying(!isPlaying()); });
  connect(slider_, &QSlider::valueChanged, this, [this](int k) {
    chosen_t_ = log_ && static_cast<std::size_t>(k) < log_->samples.size() ? log_->samples[static_cast<std::size_t>(k)].t : chosen_t_;
    showSample(static_cast<std::size_t>(k));
    Q_EMIT timeChanged(t_);
  });
  timer_.setInterval(16);
  connect(&timer_, &QTimer::timeout, this, &RobotView::tick);
}

RobotView::~RobotView() = default;

void RobotView::setRun(std::shared_ptr<const RunLog> log, const RobotParams& robot, bool whole) {
  log_ = std::move(log);
  whole_ = whole;
  clampChosenTime();
  display_->setRun(log_, robot);
  const int last = log_ && !log_->samples.empty() ? static_cast<int>(log_->samples.size()) - 1 : 0;
  if (log_ && !log_->samples.empty()) {
    const ArenaView& v = display_->fittedView();
    key_label_->setText(QString("grid %1 m (darker: x = 0 and y = 0) · grey line: reference · blue: the robot's path · "
                                "grey robot: the reference pose · orange: the robot")
                            .arg(gridStep(std::max(v.x_max - v.x_min, v.y_max - v.y_min))));
  }
  const QSignalBlocker block(slider_);
  slider_->setRange(0, last);
  showAt(chosen_t_);
}

void RobotView::setTime(double t_s) {
  chosen_t_ = t_s;
  clampChosenTime();
  showAt(chosen_t_);
}

void RobotView::clampChosenTime() {
  if (whole_ && log_ && !log_->samples.empty()) chosen_t_ = std::min(chosen_t_, log_->samples.back().t);
}

void RobotView::showAt(double t_s) {
  if (!log_ || log_->samples.empty()) return;
  // The sample at or before t (plus a hair, so that t = k T0 computed in floating point finds k).
  const auto it = std::upper_bound(log_->samples.begin(), log_->samples.end(), t_s + 1e-9,
                                   [](double t, const Sample& s) { return t < s.t; });
  const std::size_t k = it == log_->samples.begin() ? 0 : static_cast<std::size_t>(it - log_->samples.begin()) - 1;
  const QSignalBlocker block(slider_);
  slider_->setValue(static_cast<int>(k));
  showSample(k);
}

void RobotView::showSample(std::size_t k) {
  if (!log_ || log_->samples.empty()) return;
  k = std::min(k, log_->samples.size() - 1);
  t_ = log_->samples[k].t;
  display_->setSampleIndex(k);
  // A run that ends before the chosen time says so, and the chosen time comes back with a longer run.
  time_label_->setText(endsBeforeChosenTime() ? QString("t = %1 s, end (%2 s kept)").arg(t_, 0, 'f', 2).arg(chosen_t_, 0, 'f', 2)
                                              : QString("t = %1 s").arg(t_, 0, 'f', 2));
}

bool RobotView::endsBeforeChosenTime() const {
  if (!log_ || log_->samples.empty()) return false;
  // Beyond the last sample by more than half a sample period: not a time between two samples.
  const double last = log_->samples.back().t;
  const double period = log_->samples.size() > 1 ? last - log_->samples[log_->samples.size() - 2].t : 0.0;
  return t_ == last && chosen_t_ > last + 0.5 * period + 1e-9;
}

void RobotView::setPlaying(bool playing) {
  if (playing == isPlaying()) return;
  if (playing) {
    if (log_ && !log_->samples.empty() && t_ >= log_->samples.back().t) setTime(0.0);
    play_t_ = t_;
    clock_.start();
    timer_.start();
  } else {
    timer_.stop();
  }
  play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void RobotView::tick() {
  if (!log_ || log_->samples.empty()) return setPlaying(false);
  const double dt = static_cast<double>(clock_.restart()) * 1e-3 * speed_->currentData().toDouble();
  const double end = log_->samples.back().t;
  play_t_ = std::min(play_t_ + dt, end);
  const double before = t_;
  setTime(play_t_);
  if (t_ != before) Q_EMIT timeChanged(t_);
  if (play_t_ >= end) setPlaying(false);
}

}  // namespace wmr::ui
