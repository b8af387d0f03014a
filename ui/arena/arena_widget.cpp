#include "arena/arena_widget.hpp"

#include <QOpenGLContext>

#include "arena/arena_renderer.hpp"

namespace wmr::ui {

ArenaWidget::ArenaWidget(QWidget* parent) : QOpenGLWidget(parent) {}

ArenaWidget::~ArenaWidget() {
  makeCurrent();
  renderer_.reset();
  doneCurrent();
}

void ArenaWidget::setRun(std::shared_ptr<const RunLog> log, const RobotParams& robot) {
  log_ = std::move(log);
  robot_ = robot;
  k_ = log_ && !log_->samples.empty() ? log_->samples.size() - 1 : 0;
  update();
}

void ArenaWidget::setSampleIndex(std::size_t k) {
  k_ = k;
  update();
}

void ArenaWidget::initializeGL() {
  QOpenGLContext* ctx = context();
  gl_.load([ctx](const char* name) { return reinterpret_cast<void*>(ctx->getProcAddress(name)); });
  renderer_ = std::make_unique<ArenaRenderer>(gl_);
}

void ArenaWidget::paintGL() {
  if (!renderer_) return;
  const qreal ratio = devicePixelRatioF();
  const int w = static_cast<int>(width() * ratio), h = static_cast<int>(height() * ratio);
  const ArenaFrame frame = arenaFrame(log_.get(), k_, robot_, w, h);
  renderer_->render(frame.triangles, frame.view);
}

}  // namespace wmr::ui
