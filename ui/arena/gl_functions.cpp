#include "arena/gl_functions.hpp"

#include <stdexcept>

namespace wmr::ui {

void GlFunctions::load(const std::function<void*(const char*)>& resolve) {
  const auto get = [&](auto& fn, const char* name) {
    void* p = resolve(name);
    if (p == nullptr) throw std::runtime_error(std::string("OpenGL: missing entry point ") + name);
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(p);
  };
  get(Viewport, "glViewport");
  get(ClearColor, "glClearColor");
  get(Clear, "glClear");
  get(Enable, "glEnable");
  get(BlendFuncSeparate, "glBlendFuncSeparate");
  get(CreateShader, "glCreateShader");
  get(ShaderSource, "glShaderSource");
  get(CompileShader, "glCompileShader");
  get(GetShaderiv, "glGetShaderiv");
  get(GetShaderInfoLog, "glGetShaderInfoLog");
  get(DeleteShader, "glDeleteShader");
  get(CreateProgram, "glCreateProgram");
  get(AttachShader, "glAttachShader");
  get(LinkProgram, "glLinkProgram");
  get(GetProgramiv, "glGetProgramiv");
  get(GetProgramInfoLog, "glGetProgramInfoLog");
  get(DeleteProgram, "glDeleteProgram");
  get(UseProgram, "glUseProgram");
  get(GetUniformLocation, "glGetUniformLocation");
  get(Uniform4f, "glUniform4f");
  get(GenVertexArrays, "glGenVertexArrays");
  get(BindVertexArray, "glBindVertexArray");
  get(DeleteVertexArrays, "glDeleteVertexArrays");
  get(GenBuffers, "glGenBuffers");
  get(BindBuffer, "glBindBuffer");
  get(BufferData, "glBufferData");
  get(DeleteBuffers, "glDeleteBuffers");
  get(VertexAttribPointer, "glVertexAttribPointer");
  get(EnableVertexAttribArray, "glEnableVertexAttribArray");
  get(DrawArrays, "glDrawArrays");
  get(Finish, "glFinish");
  get(GetString, "glGetString");
}

}  // namespace wmr::ui
