// The renderer: accumulation of jittered sample passes, tile by tile, then one resolve pass
// through the shader's display transform (the contract is described in codegen.h / renderer.h).
#include "fx/renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "fx/gl_context.h"
#include "gl/gl_program.h"
#include "gl/render_target.h"

namespace fx {

ShaderBuildError::ShaderBuildError(std::vector<Diagnostic> diagnostics, std::string driver_log)
    : InputError(std::move(diagnostics)), driver_log_(std::move(driver_log)) {}

std::array<double, 2> sample_jitter(int index) {
  // R2 (Roberts 2018): the generalised golden ratio in 2D; fractional parts of n * (1/g, 1/g^2)
  // with g the plastic number, started at 0.5 so that sample 0 lands on the pixel centre.
  constexpr double g = 1.32471795724474602596;
  constexpr double a1 = 1.0 / g, a2 = 1.0 / (g * g);
  const double n = static_cast<double>(index);
  const double x = 0.5 + a1 * n, y = 0.5 + a2 * n;
  return {x - std::floor(x) - 0.5, y - std::floor(y) - 0.5};
}

namespace {

// Restores what the renderer changes, so it can draw inside the viewer's frame (ImGui and the
// window keep their own state).
class GlStateGuard {
 public:
  GlStateGuard() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_framebuffer_);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer_);
    glGetIntegerv(GL_VIEWPORT, viewport_);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array_);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture_);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture0_);
    blend_ = glIsEnabled(GL_BLEND);
    scissor_ = glIsEnabled(GL_SCISSOR_TEST);
    depth_ = glIsEnabled(GL_DEPTH_TEST);
    cull_ = glIsEnabled(GL_CULL_FACE);
    glGetIntegerv(GL_BLEND_SRC_RGB, &blend_src_rgb_);
    glGetIntegerv(GL_BLEND_DST_RGB, &blend_dst_rgb_);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &blend_src_alpha_);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &blend_dst_alpha_);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &blend_eq_rgb_);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blend_eq_alpha_);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
  }
  ~GlStateGuard() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_framebuffer_));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_framebuffer_));
    glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    glUseProgram(static_cast<GLuint>(program_));
    glBindVertexArray(static_cast<GLuint>(vertex_array_));
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture0_));
    glActiveTexture(static_cast<GLenum>(active_texture_));
    set(GL_BLEND, blend_);
    set(GL_SCISSOR_TEST, scissor_);
    set(GL_DEPTH_TEST, depth_);
    set(GL_CULL_FACE, cull_);
    glBlendFuncSeparate(static_cast<GLenum>(blend_src_rgb_), static_cast<GLenum>(blend_dst_rgb_),
                        static_cast<GLenum>(blend_src_alpha_), static_cast<GLenum>(blend_dst_alpha_));
    glBlendEquationSeparate(static_cast<GLenum>(blend_eq_rgb_), static_cast<GLenum>(blend_eq_alpha_));
  }
  GlStateGuard(const GlStateGuard&) = delete;
  GlStateGuard& operator=(const GlStateGuard&) = delete;

 private:
  static void set(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }
  GLint draw_framebuffer_ = 0, read_framebuffer_ = 0, viewport_[4] = {0, 0, 0, 0};
  GLint program_ = 0, vertex_array_ = 0, active_texture_ = GL_TEXTURE0, texture0_ = 0;
  GLint blend_src_rgb_ = GL_ONE, blend_dst_rgb_ = GL_ZERO, blend_src_alpha_ = GL_ONE, blend_dst_alpha_ = GL_ZERO;
  GLint blend_eq_rgb_ = GL_FUNC_ADD, blend_eq_alpha_ = GL_FUNC_ADD;
  GLboolean blend_ = GL_FALSE, scissor_ = GL_FALSE, depth_ = GL_FALSE, cull_ = GL_FALSE;
};

std::string gl_error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_CONTEXT_LOST: return "GL_CONTEXT_LOST";
    default: return "GL error " + std::to_string(e);
  }
}

void drain_gl_errors() {
  for (int i = 0; i < 32 && glGetError() != GL_NO_ERROR; ++i) {
  }
}

void throw_on_gl_error(const char* during) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw GlError(std::string("OpenGL reported ") + gl_error_name(e) + " during " + during);
}

// One rectangle of the target, in GL window coordinates (origin bottom left).
struct Tile {
  int x = 0, y = 0, width = 0, height = 0;
};

// Tiles covering width x height, from the top row of the picture down, so a partial result
// (or a progress display) fills in reading order.
std::vector<Tile> make_tiles(int width, int height, int tile_size) {
  std::vector<Tile> tiles;
  for (int top = 0; top < height; top += tile_size) {
    const int h = std::min(tile_size, height - top);
    for (int x = 0; x < width; x += tile_size) {
      tiles.push_back({x, height - top - h, std::min(tile_size, width - x), h});
    }
  }
  return tiles;
}

}  // namespace

struct Renderer::State {
  GLuint vertex_array = 0;
  gl::ProgramCache cache;
  gl::Program* program = nullptr;
  std::vector<ParamSlot> params;
  int max_tile = 0;  // the largest square both a texture and a viewport can be

  // render(): per-tile targets, reused between renders.
  gl::RenderTarget tile_accum, tile_resolve;

  // The progressive path.
  gl::RenderTarget progressive_accum, progressive_display;
  int progressive_samples = 0;
  double progressive_time = 0.0;

  void require_program() const {
    if (program == nullptr) throw std::logic_error("Renderer: set_shader() before drawing");
  }

  void draw(const Tile& viewport, double offset_x, double offset_y, int frame, int mode) const {
    glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
    glProgramUniform2f(program->id(), program->offset, static_cast<float>(offset_x), static_cast<float>(offset_y));
    glProgramUniform1i(program->id(), program->frame, frame);
    glProgramUniform1i(program->id(), program->mode, mode);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }

  void begin_draws(int width, int height, double time) const {
    glBindVertexArray(vertex_array);
    glUseProgram(program->id());
    glProgramUniform2f(program->id(), program->resolution, static_cast<float>(width), static_cast<float>(height));
    glProgramUniform1f(program->id(), program->time, static_cast<float>(time));
    glProgramUniform1i(program->id(), program->accum, 0);
  }

  void begin_accumulating() const {
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
  }

  void begin_resolving(const gl::RenderTarget& accum) const {
    glDisable(GL_BLEND);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, accum.texture());
  }
};

Renderer::Renderer() : state_(std::make_unique<State>()) {
  if (epoxy_gl_version() < 45) throw GlError("the renderer needs OpenGL 4.5 core; the current context is older");
  glCreateVertexArrays(1, &state_->vertex_array);
  GLint max_texture = 0, max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  state_->max_tile = std::max(1, std::min({max_texture, max_viewport[0], max_viewport[1]}));
}

Renderer::~Renderer() {
  // The targets and programs free themselves; the vertex array is the last GL object.
  if (state_->vertex_array != 0) glDeleteVertexArrays(1, &state_->vertex_array);
}

void Renderer::set_shader(const GeneratedShader& shader) {
  gl::Program& program = state_->cache.get(shader);
  state_->program = &program;
  state_->params = shader.params;
  for (const ParamSlot& slot : shader.params) set_param(slot.uniform, slot.value);
}

bool Renderer::has_shader() const { return state_->program != nullptr; }

bool Renderer::set_param(std::string_view uniform, const std::vector<double>& value) {
  state_->require_program();
  const gl::Program& program = *state_->program;
  const gl::UniformInfo* info = program.find_uniform(uniform);
  if (info == nullptr || uniform.starts_with("fx_")) {
    // A parameter the compiler optimised away still counts as known.
    return std::any_of(state_->params.begin(), state_->params.end(),
                       [&](const ParamSlot& s) { return s.uniform == uniform; });
  }
  const int components = gl::uniform_components(info->type);
  if (components == 0 || static_cast<int>(value.size()) != components) {
    throw std::invalid_argument("parameter " + std::string(uniform) + " takes " + std::to_string(components) +
                                " component(s), got " + std::to_string(value.size()));
  }
  const bool is_float = info->type == GL_FLOAT || info->type == GL_FLOAT_VEC2 || info->type == GL_FLOAT_VEC3 ||
                        info->type == GL_FLOAT_VEC4;
  if (is_float) {
    float v[4] = {0, 0, 0, 0};
    for (int i = 0; i < components; ++i) v[i] = static_cast<float>(value[static_cast<size_t>(i)]);
    switch (components) {
      case 1: glProgramUniform1fv(program.id(), info->location, 1, v); break;
      case 2: glProgramUniform2fv(program.id(), info->location, 1, v); break;
      case 3: glProgramUniform3fv(program.id(), info->location, 1, v); break;
      default: glProgramUniform4fv(program.id(), info->location, 1, v); break;
    }
  } else {
    // int, enum index and bool uniforms are all set through the integer entry points.
    GLint v[4] = {0, 0, 0, 0};
    for (int i = 0; i < components; ++i) v[i] = static_cast<GLint>(std::lround(value[static_cast<size_t>(i)]));
    switch (components) {
      case 1: glProgramUniform1iv(program.id(), info->location, 1, v); break;
      case 2: glProgramUniform2iv(program.id(), info->location, 1, v); break;
      case 3: glProgramUniform3iv(program.id(), info->location, 1, v); break;
      default: glProgramUniform4iv(program.id(), info->location, 1, v); break;
    }
  }
  return true;
}

Image Renderer::render(const RenderSettings& settings) {
  state_->require_program();
  if (settings.width < 1 || settings.height < 1) throw std::invalid_argument("render size must be at least 1x1");
  if (settings.samples < 1) throw std::invalid_argument("render needs at least one sample");
  if (static_cast<long long>(settings.width) * settings.height > kMaxImagePixels) {
    throw std::invalid_argument("render size exceeds the largest image (" + std::to_string(kMaxImagePixels) +
                                " pixels)");
  }
  const int tile_size =
      std::min(settings.tile_size > 0 ? settings.tile_size : kDefaultTileSize, state_->max_tile);
  const std::vector<Tile> tiles = make_tiles(settings.width, settings.height, tile_size);
  const int target_w = std::min(tile_size, settings.width), target_h = std::min(tile_size, settings.height);

  GlStateGuard guard;
  drain_gl_errors();
  state_->tile_accum.ensure(target_w, target_h, GL_RGBA32F);
  state_->tile_resolve.ensure(target_w, target_h, GL_RGBA32F);
  state_->begin_draws(settings.width, settings.height, settings.time);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);

  Image image(settings.width, settings.height);
  std::vector<float> tile_pixels(static_cast<size_t>(target_w) * static_cast<size_t>(target_h) * 4);
  RenderProgress progress;
  progress.tiles = static_cast<int>(tiles.size());
  progress.passes_total = static_cast<long long>(tiles.size()) * settings.samples;
  const auto started = std::chrono::steady_clock::now();

  for (const Tile& tile : tiles) {
    // The tile's own targets start at (0, 0): gl_FragCoord is tile-local and fx_offset carries
    // the tile origin, so every pixel computes exactly what one big draw would.
    const Tile local{0, 0, tile.width, tile.height};
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, state_->tile_accum.framebuffer());
    glViewport(0, 0, target_w, target_h);
    const float zero[4] = {0, 0, 0, 0};
    glClearBufferfv(GL_COLOR, 0, zero);
    state_->begin_accumulating();
    for (int s = 0; s < settings.samples; ++s) {
      const auto jitter = sample_jitter(s);
      state_->draw(local, tile.x + jitter[0], tile.y + jitter[1], s, 0);
      ++progress.passes_done;
      if (settings.progress) {
        // Waiting for the pass keeps the progress (and its ETA) honest; without a callback the
        // driver is free to queue passes.
        glFinish();
        progress.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        settings.progress(progress);
      }
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, state_->tile_resolve.framebuffer());
    state_->begin_resolving(state_->tile_accum);
    state_->draw(local, tile.x, tile.y, settings.samples, 1);

    glBindFramebuffer(GL_READ_FRAMEBUFFER, state_->tile_resolve.framebuffer());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, tile.width, tile.height, GL_RGBA, GL_FLOAT, tile_pixels.data());
    throw_on_gl_error("rendering");
    // GL rows run bottom-up, the image's top-down.
    for (int row = 0; row < tile.height; ++row) {
      const int image_y = settings.height - 1 - (tile.y + row);
      const float* src = tile_pixels.data() + static_cast<size_t>(row) * static_cast<size_t>(tile.width) * 4;
      std::copy(src, src + static_cast<size_t>(tile.width) * 4, image.pixel(tile.x, image_y));
    }
    ++progress.tile;
  }
  return image;
}

void Renderer::begin_accumulation(int width, int height, double time) {
  if (width < 1 || height < 1) throw std::invalid_argument("accumulation target must be at least 1x1");
  if (width > state_->max_tile || height > state_->max_tile) {
    throw std::invalid_argument("accumulation target larger than the GL maximum (" +
                                std::to_string(state_->max_tile) + ")");
  }
  state_->progressive_accum.ensure(width, height, GL_RGBA32F);
  state_->progressive_display.ensure(width, height, GL_RGBA8);
  const float zero[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(state_->progressive_accum.framebuffer(), GL_COLOR, 0, zero);
  state_->progressive_samples = 0;
  state_->progressive_time = time;
}

void Renderer::add_sample() {
  state_->require_program();
  gl::RenderTarget& accum = state_->progressive_accum;
  if (!accum.allocated()) throw std::logic_error("Renderer: begin_accumulation() before add_sample()");
  GlStateGuard guard;
  state_->begin_draws(accum.width(), accum.height(), state_->progressive_time);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, accum.framebuffer());
  state_->begin_accumulating();
  const auto jitter = sample_jitter(state_->progressive_samples);
  // One target for the whole picture: gl_FragCoord is already global, fx_offset is the jitter.
  for (const Tile& tile : make_tiles(accum.width(), accum.height(), kDefaultTileSize)) {
    state_->draw(tile, jitter[0], jitter[1], state_->progressive_samples, 0);
  }
  ++state_->progressive_samples;
}

int Renderer::accumulated_samples() const { return state_->progressive_samples; }

void Renderer::resolve_to_bound_framebuffer() {
  state_->require_program();
  gl::RenderTarget& accum = state_->progressive_accum;
  gl::RenderTarget& display = state_->progressive_display;
  if (!accum.allocated()) throw std::logic_error("Renderer: begin_accumulation() before resolving");
  GLint destination = 0, viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &destination);
  glGetIntegerv(GL_VIEWPORT, viewport);
  GlStateGuard guard;
  if (state_->progressive_samples == 0) {
    // Nothing accumulated: the mean is undefined (0/0), show black rather than NaN.
    const float black[4] = {0, 0, 0, 1};
    glClearNamedFramebufferfv(display.framebuffer(), GL_COLOR, 0, black);
  } else {
    state_->begin_draws(accum.width(), accum.height(), state_->progressive_time);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, display.framebuffer());
    state_->begin_resolving(accum);
    state_->draw({0, 0, accum.width(), accum.height()}, 0.0, 0.0, state_->progressive_samples, 1);
  }
  // A blit places the picture in the caller's viewport, scaled if the target is smaller
  // (dynamic resolution), whatever the caller's framebuffer origin.
  const bool same_size = viewport[2] == display.width() && viewport[3] == display.height();
  glBlitNamedFramebuffer(display.framebuffer(), static_cast<GLuint>(destination), 0, 0, display.width(),
                         display.height(), viewport[0], viewport[1], viewport[0] + viewport[2],
                         viewport[1] + viewport[3], GL_COLOR_BUFFER_BIT, same_size ? GL_NEAREST : GL_LINEAR);
}

size_t Renderer::cached_programs() const { return state_->cache.size(); }

std::string Renderer::gl_renderer() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return renderer != nullptr ? renderer : "unknown";
}

}  // namespace fx
