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

void ArenaWidget::initializeGL() {
  QOpenGLContext* ctx = context();
  gl_.load([ctx](const char* name) { return reinterpret_cast<void*>(ctx->getProcAddress(name)); });
  renderer_ = std::make_unique<ArenaRenderer>(gl_);
}

void ArenaWidget::paintGL() {
  if (!renderer_) return;
  const qreal ratio = devicePixelRatioF();
  const int w = static_cast<int>(width() * ratio), h = static_cast<int>(height() * ratio);
  const ArenaFrame scene = frame(w, h);
  renderer_->render(scene.triangles, scene.view);
}

}  // namespace wmr::ui
