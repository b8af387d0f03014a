#pragma once
// The robot view in a window: a QOpenGLWidget drawing through the same ArenaRenderer as the
// headless OSMesa view, with its entry points from QOpenGLContext::getProcAddress. The application
// must ask for a 3.3 core default surface format before the QApplication exists (STACK.md pitfall 8).

#include <memory>

#include <QOpenGLWidget>

#include "arena/arena_scene.hpp"
#include "arena/gl_functions.hpp"

namespace wmr::ui {

class ArenaRenderer;

class ArenaWidget : public QOpenGLWidget {
 public:
  explicit ArenaWidget(QWidget* parent = nullptr);
  ~ArenaWidget() override;

  void setRun(std::shared_ptr<const RunLog> log, const RobotParams& robot);
  void setSampleIndex(std::size_t k);

 protected:
  void initializeGL() override;
  void paintGL() override;

 private:
  std::shared_ptr<const RunLog> log_;
  RobotParams robot_;
  std::size_t k_ = 0;
  GlFunctions gl_;
  std::unique_ptr<ArenaRenderer> renderer_;
};

}  // namespace wmr::ui
