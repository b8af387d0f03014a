#include "arena/offscreen_renderer.hpp"

#include <stdexcept>
#include <string>

#include <GL/osmesa.h>

#include "arena/arena_renderer.hpp"

namespace wmr::ui {

struct OffscreenArena::Impl {
  OSMesaContext context = nullptr;
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
  GlFunctions gl;
  std::unique_ptr<ArenaRenderer> renderer;

  /// Every GL call acts on the thread's current context, and another arena (a resized view makes
  /// a new one before the old one goes) may have made its own current since: so first this one.
  void makeCurrent() { OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, width, height); }
};

namespace {

void checkSize(int width_px, int height_px) {
  if (width_px < 1 || height_px < 1 || width_px > 16384 || height_px > 16384)
    throw std::runtime_error("robot view: size out of range (" + std::to_string(width_px) + "×" +
                             std::to_string(height_px) + " px; 1 to 16384 each)");
}

}  // namespace

OffscreenArena::OffscreenArena(int width_px, int height_px) : impl_(std::make_unique<Impl>()) {
  checkSize(width_px, height_px);
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (impl_->context == nullptr) throw std::runtime_error("robot view: OSMesa could not create a 3.3 core context");
  impl_->width = width_px;
  impl_->height = height_px;
  impl_->pixels.assign(static_cast<std::size_t>(width_px) * height_px * 4, 0);
  if (!OSMesaMakeCurrent(impl_->context, impl_->pixels.data(), GL_UNSIGNED_BYTE, width_px, height_px)) {
    OSMesaDestroyContext(impl_->context);
    throw std::runtime_error("robot view: OSMesaMakeCurrent failed");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 is the top row, as in QImage
  impl_->gl.load([](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); });
  impl_->renderer = std::make_unique<ArenaRenderer>(impl_->gl);
}

void OffscreenArena::resize(int width_px, int height_px) {
  checkSize(width_px, height_px);
  if (width_px == impl_->width && height_px == impl_->height) return;
  std::vector<unsigned char> pixels(static_cast<std::size_t>(width_px) * height_px * 4, 0);
  if (!OSMesaMakeCurrent(impl_->context, pixels.data(), GL_UNSIGNED_BYTE, width_px, height_px)) {
    impl_->makeCurrent();  // back on the old buffer, which is still there
    throw std::runtime_error("robot view: OSMesaMakeCurrent failed for the new size");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  impl_->pixels = std::move(pixels);  // the vector's buffer moves: the context keeps pointing at it
  impl_->width = width_px;
  impl_->height = height_px;
}

int OffscreenArena::width() const { return impl_->width; }
int OffscreenArena::height() const { return impl_->height; }

OffscreenArena::~OffscreenArena() {
  // The renderer deletes its buffers and program by name: in this context, not in the current one
  // (where the same names belong to another arena's objects).
  if (impl_->context != nullptr) impl_->makeCurrent();
  impl_->renderer.reset();
  if (impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

QImage OffscreenArena::render(const std::vector<Vertex>& triangles, const ArenaView& view) {
  impl_->makeCurrent();
  ArenaView v = view;
  v.width_px = impl_->width;
  v.height_px = impl_->height;
  impl_->renderer->render(triangles, v);
  impl_->gl.Finish();
  return QImage(impl_->pixels.data(), impl_->width, impl_->height, QImage::Format_RGBA8888).copy();
}

std::string OffscreenArena::rendererName() const {
  impl_->makeCurrent();
  const auto* name = impl_->gl.GetString(GL_RENDERER);
  return name != nullptr ? reinterpret_cast<const char*>(name) : "";
}

}  // namespace wmr::ui
