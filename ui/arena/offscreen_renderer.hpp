#pragma once
// The robot view without a display: an OSMesa 3.3 core context rendering into memory, read back
// as a QImage (top row first: OSMESA_Y_UP is cleared).

#include <memory>
#include <vector>

#include <QImage>

#include "arena/arena_scene.hpp"

namespace wmr::ui {

class OffscreenArena {
 public:
  /// Throws std::runtime_error if OSMesa cannot make a context of this size.
  OffscreenArena(int width_px, int height_px);
  ~OffscreenArena();
  OffscreenArena(const OffscreenArena&) = delete;
  OffscreenArena& operator=(const OffscreenArena&) = delete;

  /// Draws into a buffer of a new size, keeping the context (and its compiled shaders): a resize
  /// costs an allocation, not a new context. Throws std::runtime_error as the constructor does.
  void resize(int width_px, int height_px);
  int width() const;
  int height() const;

  QImage render(const std::vector<Vertex>& triangles, const ArenaView& view);
  /// GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string rendererName() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wmr::ui
