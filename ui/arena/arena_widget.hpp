#pragma once
// The robot view in a window: a QOpenGLWidget drawing through the same ArenaRenderer as the
// headless OSMesa view, with its entry points from QOpenGLContext::getProcAddress. The application
// must ask for a 3.3 core default surface format before the QApplication exists.

#include <memory>

#include <QOpenGLWidget>

#include "arena/arena_display.hpp"
#include "arena/arena_scene.hpp"
#include "arena/gl_functions.hpp"

namespace wmr::ui {

class ArenaRenderer;

class ArenaWidget : public QOpenGLWidget, public ArenaDisplay {
 public:
  explicit ArenaWidget(QWidget* parent = nullptr);
  ~ArenaWidget() override;
  QWidget* widget() override { return this; }

 protected:
  void initializeGL() override;
  void paintGL() override;
  void redraw() override { update(); }

 private:
  GlFunctions gl_;
  std::unique_ptr<ArenaRenderer> renderer_;
};

}  // namespace wmr::ui
