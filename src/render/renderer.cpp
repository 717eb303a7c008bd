#include "neurohex/render/renderer.hpp"

#include <GL/gl.h>
#include <fmt/format.h>

#include <cstring>
#include <string>
#include <vector>

#include "egl_context.hpp"
#include "mjv_camera.hpp"
#include "neurohex/core/validate.hpp"

namespace neurohex::render {

namespace {
constexpr int kMaxSamples = 16;
constexpr int kMaxGeoms = 1'000'000;
constexpr int kMinShadowSize = 64;

/// MuJoCo sizes its offscreen framebuffer and shadow map from mjModel::vis (offwidth,
/// offheight, offsamples, shadowsize). A shallow copy of the model header with those fields
/// replaced lets the constructor's size and params win without touching the caller's model;
/// mjr_makeContext only reads the model, and the copy shares (never frees) the caller's arrays.
mjModel with_buffers(const mjModel* model, int width, int height, const RenderParams& params) {
  mjModel sized = *model;
  sized.vis.global.offwidth = width;
  sized.vis.global.offheight = height;
  sized.vis.quality.offsamples = params.samples;
  sized.vis.quality.shadowsize = params.shadow_size;
  return sized;
}
}  // namespace

void RenderParams::validate(std::string_view where) const {
  require_in(where, "max_geoms", max_geoms, 1, kMaxGeoms);
  require_in(where, "samples", samples, 0, kMaxSamples);
  require_in(where, "shadow_size", shadow_size, kMinShadowSize, kMaxImageSide);
}

struct Renderer::Impl {
  EglContext egl;
  int width = 0;
  int height = 0;
  RenderParams params;
  mjvScene scene{};
  mjrContext context{};
  mjvOption option{};
  std::vector<unsigned char> bottom_up;  // mjr_readPixels' row order
  std::string gl_renderer;

  Impl(const mjModel* model, int w, int h, const RenderParams& p) : width(w), height(h), params(p) {
    mjv_defaultOption(&option);
    option.flags[mjVIS_RANGEFINDER] = params.rangefinder_rays ? 1 : 0;
    mjv_defaultScene(&scene);
    mjv_makeScene(model, &scene, params.max_geoms);
    scene.flags[mjRND_SHADOW] = params.shadows ? 1 : 0;
    scene.flags[mjRND_REFLECTION] = params.reflections ? 1 : 0;
    scene.flags[mjRND_SKYBOX] = params.skybox ? 1 : 0;
    mjr_defaultContext(&context);
    const mjModel sized = with_buffers(model, width, height, params);
    mjr_makeContext(&sized, &context, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    if (context.currentBuffer != mjFB_OFFSCREEN || context.offWidth < width ||
        context.offHeight < height) {
      release();
      throw RenderError(fmt::format("OpenGL: cannot create a {}x{} offscreen buffer (got {}x{})",
                                    width, height, context.offWidth, context.offHeight));
    }
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    gl_renderer = name != nullptr ? name : "unknown";
    bottom_up.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                     kRgbChannels);
  }
  ~Impl() { release(); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  /// Frees the GL objects (needs the context current) and the scene; never throws.
  void release() noexcept {
    try {
      egl.make_current();
      mjr_freeContext(&context);
    } catch (const RenderError&) {
      // The context is gone: its GL objects went with it.
    }
    mjv_freeScene(&scene);
  }

  void draw(const mjModel* model, mjData* data, const CameraParams& camera) {
    mjvCamera cam = to_mjv_camera(camera, model, data);
    egl.make_current();
    mjv_updateScene(model, data, &option, nullptr, &cam, mjCAT_ALL, &scene);
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    const mjrRect viewport{0, 0, width, height};
    mjr_render(viewport, &scene, &context);
    mjr_readPixels(bottom_up.data(), nullptr, viewport, &context);
  }

  void copy_top_down(RgbImage& out) const {
    out.resize(width, height);
    const std::size_t row = static_cast<std::size_t>(width) * kRgbChannels;
    for (int y = 0; y < height; ++y) {
      const std::size_t src = static_cast<std::size_t>(height - 1 - y) * row;
      std::memcpy(out.pixels.data() + static_cast<std::size_t>(y) * row, bottom_up.data() + src,
                  row);
    }
  }
};

Renderer::Renderer(const mjModel* model, int width, int height, const RenderParams& params) {
  constexpr std::string_view where = "renderer";
  if (model == nullptr) throw InputError("renderer: no model");
  require_in(where, "width", width, 1, kMaxImageSide);
  require_in(where, "height", height, 1, kMaxImageSide);
  params.validate(where);
  impl_ = std::make_unique<Impl>(model, width, height, params);
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::render_into(const mjModel* model, mjData* data, const CameraParams& camera,
                           RgbImage& out) {
  impl_->draw(model, data, camera);
  impl_->copy_top_down(out);
}

RgbImage Renderer::render(const mjModel* model, mjData* data, const CameraParams& camera) {
  RgbImage image;
  render_into(model, data, camera, image);
  return image;
}

void Renderer::upload_height_fields(const mjModel* model) {
  impl_->egl.make_current();
  for (int i = 0; i < model->nhfield; ++i) mjr_uploadHField(model, &impl_->context, i);
}

int Renderer::width() const {
  return impl_->width;
}
int Renderer::height() const {
  return impl_->height;
}
std::string_view Renderer::gl_renderer() const {
  return impl_->gl_renderer;
}

bool egl_available() {
  try {
    const EglContext probe;
    return true;
  } catch (const RenderError&) {
    return false;
  }
}

}  // namespace neurohex::render
