#pragma once
// The GL entry points the robot view uses, loaded through a resolver: OSMesaGetProcAddress for
// the headless renderer, QOpenGLContext::getProcAddress in the window. Nothing here links libGL:
// with Qt in the process, a directly linked gl* call may resolve to libglvnd instead of OSMesa and
// draw nothing.

#include <functional>
#include <string>

#include <GL/glcorearb.h>

namespace wmr::ui {

// GL 1.0/1.1 entry points have no PFN typedefs once Qt's <GL/gl.h> came first: spell them out.
using GlViewportFn = void(APIENTRYP)(GLint, GLint, GLsizei, GLsizei);
using GlClearColorFn = void(APIENTRYP)(GLfloat, GLfloat, GLfloat, GLfloat);
using GlClearFn = void(APIENTRYP)(GLbitfield);
using GlEnableFn = void(APIENTRYP)(GLenum);
using GlDrawArraysFn = void(APIENTRYP)(GLenum, GLint, GLsizei);
using GlFinishFn = void(APIENTRYP)();
using GlGetStringFn = const GLubyte*(APIENTRYP)(GLenum);

struct GlFunctions {
  GlViewportFn Viewport = nullptr;
  GlClearColorFn ClearColor = nullptr;
  GlClearFn Clear = nullptr;
  GlEnableFn Enable = nullptr;
  PFNGLBLENDFUNCSEPARATEPROC BlendFuncSeparate = nullptr;
  PFNGLCREATESHADERPROC CreateShader = nullptr;
  PFNGLSHADERSOURCEPROC ShaderSource = nullptr;
  PFNGLCOMPILESHADERPROC CompileShader = nullptr;
  PFNGLGETSHADERIVPROC GetShaderiv = nullptr;
  PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog = nullptr;
  PFNGLDELETESHADERPROC DeleteShader = nullptr;
  PFNGLCREATEPROGRAMPROC CreateProgram = nullptr;
  PFNGLATTACHSHADERPROC AttachShader = nullptr;
  PFNGLLINKPROGRAMPROC LinkProgram = nullptr;
  PFNGLGETPROGRAMIVPROC GetProgramiv = nullptr;
  PFNGLGETPROGRAMINFOLOGPROC GetProgramInfoLog = nullptr;
  PFNGLDELETEPROGRAMPROC DeleteProgram = nullptr;
  PFNGLUSEPROGRAMPROC UseProgram = nullptr;
  PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation = nullptr;
  PFNGLUNIFORM4FPROC Uniform4f = nullptr;
  PFNGLGENVERTEXARRAYSPROC GenVertexArrays = nullptr;
  PFNGLBINDVERTEXARRAYPROC BindVertexArray = nullptr;
  PFNGLDELETEVERTEXARRAYSPROC DeleteVertexArrays = nullptr;
  PFNGLGENBUFFERSPROC GenBuffers = nullptr;
  PFNGLBINDBUFFERPROC BindBuffer = nullptr;
  PFNGLBUFFERDATAPROC BufferData = nullptr;
  PFNGLDELETEBUFFERSPROC DeleteBuffers = nullptr;
  PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer = nullptr;
  PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray = nullptr;
  GlDrawArraysFn DrawArrays = nullptr;
  GlFinishFn Finish = nullptr;
  GlGetStringFn GetString = nullptr;

  /// Loads every entry point; throws std::runtime_error naming the first one missing.
  void load(const std::function<void*(const char*)>& resolve);
};

}  // namespace wmr::ui
