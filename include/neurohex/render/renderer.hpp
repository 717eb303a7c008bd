#pragma once
/// @file renderer.hpp
/// Offscreen rendering of a MuJoCo scene without a display: EGL surfaceless (Mesa llvmpipe on a
/// machine without GPU) + MuJoCo's own OpenGL renderer (mjr_*), read back as an RgbImage.
///
/// @code
///   neurohex::render::Renderer renderer(model, 640, 480);   // once: EGL + GL context
///   neurohex::render::CameraParams camera;                 // follows body 1
///   neurohex::render::RgbImage frame;
///   for (...) {
///     mj_step(model, data);
///     renderer.render_into(model, data, camera, frame);   // no allocation after the 1st frame
///     video.write_frame(frame);
///   }
/// @endcode
///
/// What the model should set (docs/render.md):
///   - nothing for the image size: the offscreen buffer is sized from the constructor's width
///     and height, whatever `<visual><global offwidth offheight>` says;
///   - at least one `<light>`, or keep MuJoCo's headlight (on by default) — otherwise the
///     picture is black;
///   - shadows and anti-aliasing are off by default (RenderParams): with software rendering
///     each costs several times the frame time (docs/render.md).
///
/// Threads: a Renderer owns one OpenGL context. render() makes it current on the calling
/// thread, so use one Renderer from one thread at a time (several Renderers may coexist).
#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string_view>

#include "neurohex/core/fields.hpp"
#include "neurohex/render/camera.hpp"
#include "neurohex/render/image.hpp"

namespace neurohex::render {

/// The rendering environment failed: no EGL display, no OpenGL context, a GL error. Not the
/// user's input (that is InputError); the CLI reports it and exits with kExitFailed.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Largest image side accepted (pixels); Mesa llvmpipe's renderbuffer limit is 16384.
inline constexpr int kMaxImageSide = 8192;

/// Rendering options that do not change from frame to frame.
struct RenderParams {
  bool shadows = false;      ///< Shadow maps: ≈ 4× slower in software (MUJOCO.md: 65 vs 15 fps).
  bool reflections = false;  ///< Reflective floors (another full scene pass each).
  bool skybox = true;        ///< The model's skybox texture, if it has one.
  int max_geoms = 4000;      ///< mjvScene capacity; geoms beyond it are not drawn. > 0.
  /// Multisample anti-aliasing samples, in [0, 16] (0 = off). Off by default: in llvmpipe any
  /// multisampling makes a 640×480 frame ≈ 3× slower (docs/render.md), for smoother edges.
  int samples = 0;
  /// Side of the shadow map texture (pixels), in [64, 8192]; only used with shadows. MuJoCo's
  /// default (vis.quality.shadowsize) is 4096, very slow in software rendering.
  int shadow_size = 1024;
  /// Draw the rangefinder rays (MuJoCo's mjVIS_RANGEFINDER, on by default): shows what the
  /// front range sensors see.
  bool rangefinder_rays = true;

  /// Throws InputError naming the key and range for a bad value.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(shadows, reflections, skybox, max_geoms, samples, shadow_size, rangefinder_rays)
};

/// An offscreen renderer of one model at a fixed image size.
class Renderer {
 public:
  /// Creates the EGL display and context and uploads the model's meshes and textures.
  /// Throws InputError when width or height is outside [1, kMaxImageSide] or params are bad,
  /// RenderError when EGL or OpenGL cannot be initialised (message says which call failed).
  Renderer(const mjModel* model, int width, int height, const RenderParams& params = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the current state of `data` (after mj_forward/mj_step, so positions are up to
  /// date) into `out`, resized to width() × height(), top row first. `model` must be the model
  /// given to the constructor (its meshes and textures are on the GPU side). `data` is not
  /// changed except for MuJoCo's visualisation scratch. Throws InputError for a bad camera
  /// (e.g. an unknown body id), RenderError if OpenGL fails.
  void render_into(const mjModel* model, mjData* data, const CameraParams& camera, RgbImage& out);

  /// Same as render_into, returning a new image.
  [[nodiscard]] RgbImage render(const mjModel* model, mjData* data, const CameraParams& camera);

  /// Re-sends every height field of `model` to the GPU side. Call it after changing
  /// mjModel::hfield_data (e.g. a World reset that draws a new uneven terrain); otherwise the
  /// picture keeps showing the heights the model had when the Renderer was created.
  void upload_height_fields(const mjModel* model);

  [[nodiscard]] int width() const;
  [[nodiscard]] int height() const;
  /// The OpenGL renderer string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  [[nodiscard]] std::string_view gl_renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// True when an EGL surfaceless OpenGL context can be created on this machine (tests use it
/// to skip with a message instead of failing where no EGL is installed).
[[nodiscard]] bool egl_available();

}  // namespace neurohex::render
