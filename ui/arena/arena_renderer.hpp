#pragma once
// Draws an arena (triangles from arena_scene) with a GL 3.3 core context, through the function
// table: one drawing path for the window (QOpenGLWidget) and the headless view (OSMesa).

#include <vector>

#include "arena/arena_scene.hpp"
#include "arena/gl_functions.hpp"

namespace wmr::ui {

class ArenaRenderer {
 public:
  /// Needs a current context; throws std::runtime_error if the shaders do not build.
  explicit ArenaRenderer(const GlFunctions& gl);
  ~ArenaRenderer();
  ArenaRenderer(const ArenaRenderer&) = delete;
  ArenaRenderer& operator=(const ArenaRenderer&) = delete;

  void render(const std::vector<Vertex>& triangles, const ArenaView& view);

 private:
  const GlFunctions& gl_;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0;
  GLint transform_ = -1;
};

}  // namespace wmr::ui
