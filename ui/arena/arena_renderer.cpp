#include "arena/arena_renderer.hpp"

#include <stdexcept>
#include <string>

namespace wmr::ui {

namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 colour;
uniform vec4 transform;  // scale x, scale y, offset x, offset y: world [m] to clip space
out vec4 v_colour;
void main() {
  gl_Position = vec4(position * transform.xy + transform.zw, 0.0, 1.0);
  v_colour = colour;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec4 v_colour;
out vec4 frag;
void main() { frag = v_colour; }
)";

GLuint compile(const GlFunctions& gl, GLenum type, const char* source) {
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    gl.DeleteShader(shader);
    throw std::runtime_error(std::string("robot view: shader does not compile: ") + log);
  }
  return shader;
}

}  // namespace

ArenaRenderer::ArenaRenderer(const GlFunctions& gl) : gl_(gl) {
  const GLuint vs = compile(gl_, GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(gl_, GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = gl_.CreateProgram();
  gl_.AttachShader(program_, vs);
  gl_.AttachShader(program_, fs);
  gl_.LinkProgram(program_);
  gl_.DeleteShader(vs);
  gl_.DeleteShader(fs);
  GLint ok = 0;
  gl_.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("robot view: shader program does not link");
  transform_ = gl_.GetUniformLocation(program_, "transform");
  gl_.GenVertexArrays(1, &vao_);
  gl_.GenBuffers(1, &vbo_);
  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, x)));
  gl_.EnableVertexAttribArray(0);
  gl_.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, colour)));
  gl_.EnableVertexAttribArray(1);
  gl_.BindVertexArray(0);
}

ArenaRenderer::~ArenaRenderer() {
  gl_.DeleteBuffers(1, &vbo_);
  gl_.DeleteVertexArrays(1, &vao_);
  gl_.DeleteProgram(program_);
}

void ArenaRenderer::render(const std::vector<Vertex>& triangles, const ArenaView& view) {
  gl_.Viewport(0, 0, view.width_px, view.height_px);
  gl_.ClearColor(kBackground.r, kBackground.g, kBackground.b, 1.0f);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
  gl_.Enable(GL_BLEND);
  // Keep destination alpha at 1 so PNGs and widget grabs are opaque (blending with glBlendFuncSeparate).
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const double m = view.metresPerPixel();
  const double cx = 0.5 * (view.x_min + view.x_max), cy = 0.5 * (view.y_min + view.y_max);
  const double sx = 2.0 / (m * view.width_px), sy = 2.0 / (m * view.height_px);
  gl_.UseProgram(program_);
  gl_.Uniform4f(transform_, static_cast<float>(sx), static_cast<float>(sy), static_cast<float>(-cx * sx),
                static_cast<float>(-cy * sy));
  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size() * sizeof(Vertex)), triangles.data(),
                 GL_STREAM_DRAW);
  gl_.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size()));
  gl_.BindVertexArray(0);
  gl_.UseProgram(0);
}

}  // namespace wmr::ui
