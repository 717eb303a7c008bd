#pragma once
/// @file egl_context.hpp
/// Internal: an OpenGL context without any window or surface (EGL_MESA_platform_surfaceless).
#include <EGL/egl.h>

namespace neurohex::render {

/// One desktop-OpenGL (compatibility profile, as MuJoCo's renderer needs) EGL context.
/// The EGL display is shared by all contexts of the process and stays initialised until exit.
class EglContext {
 public:
  /// Throws RenderError naming the EGL call that failed and its error code.
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes the context current on the calling thread (cheap when it already is).
  void make_current() const;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace neurohex::render
