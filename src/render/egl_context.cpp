#include "egl_context.hpp"

#include <EGL/eglext.h>
#include <fmt/format.h>

#include <mutex>

#include "neurohex/render/renderer.hpp"

namespace neurohex::render {

namespace {

[[noreturn]] void fail(const char* call) {
  throw RenderError(
      fmt::format("EGL: {} failed (error 0x{:04x}); offscreen rendering needs Mesa's EGL "
                  "(libegl-mesa0, libgl1-mesa-dri: run scripts/setup)",
                  call, static_cast<unsigned>(eglGetError())));
}

EGLDisplay open_surfaceless_display() {
  const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
  EGLDisplay display =
      get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) fail("eglInitialize");
  return display;
}

/// The process-wide surfaceless display, initialised on first use and kept until the process
/// exits: eglTerminate would unload Mesa's driver (and its LLVM), which every later renderer
/// would have to load again, and leaves LeakSanitizer reports from the unloaded modules.
EGLDisplay shared_display() {
  static std::mutex mutex;
  static EGLDisplay display = EGL_NO_DISPLAY;
  const std::lock_guard lock(mutex);
  if (display == EGL_NO_DISPLAY) display = open_surfaceless_display();
  return display;
}

EGLConfig choose_config(EGLDisplay display) {
  // clang-format off
  const EGLint attributes[] = {
      EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24,
      EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
      EGL_NONE};
  // clang-format on
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(display, attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
    fail("eglChooseConfig (8-bit RGB, 24-bit depth, desktop OpenGL)");
  }
  return config;
}

}  // namespace

EglContext::EglContext() {
  display_ = shared_display();
  try {
    const EGLConfig config = choose_config(display_);
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) fail("eglBindAPI(EGL_OPENGL_API)");
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext");
    make_current();
  } catch (...) {
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    throw;
  }
}

EglContext::~EglContext() {
  if (eglGetCurrentContext() == context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display_, context_);
}

void EglContext::make_current() const {
  if (eglGetCurrentContext() == context_) return;
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
    fail("eglMakeCurrent (surfaceless)");
  }
}

}  // namespace neurohex::render
