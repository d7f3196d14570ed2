// SPDX-License-Identifier: MIT
// The renderer: the shader and its params, the progressive (viewer) accumulation drawn a budget
// at a time, and the rebuild after a lost context. Tiled renders are RenderJob (render_job.cpp).
#include "fx/renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "fx/gl_context.h"
#include "gl/gl_program.h"
#include "gl/gl_state_guard.h"
#include "gl/render_target.h"
#include "gl/renderer_state.h"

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

}  // namespace

void drain_gl_errors() {
  for (int i = 0; i < 32 && glGetError() != GL_NO_ERROR; ++i) {
  }
}

bool draws_failed(bool injected) {
  glFinish();
  const GLenum error = glGetError();
  // Non-robust contexts (llvmpipe's) always answer GL_NO_ERROR here; robust ones name a reset.
  const GLenum reset = glGetGraphicsResetStatus();
  if (error != GL_NO_ERROR) drain_gl_errors();
  return injected || error != GL_NO_ERROR || reset != GL_NO_ERROR;
}

void throw_gl_failure(const std::string& during) {
  const GLenum e = glGetError();
  throw GlError("OpenGL reported " + (e != GL_NO_ERROR ? gl_error_name(e) : std::string("a failed draw")) + " during " +
                during);
}

double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

void Renderer::State::create_objects() {
  glCreateVertexArrays(1, &vertex_array);
  GLint max_texture = 0, max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  max_tile = std::max(1, std::min({max_texture, max_viewport[0], max_viewport[1]}));
}

void Renderer::State::rebuild() {
  const int accum_w = progressive_accum.width(), accum_h = progressive_accum.height();
  if (context_reset) {
    // The old context's names mean nothing in the new one; deleting them there could free
    // the new context's objects of the same number.
    cache.abandon_all();
    if (display_program) display_program->abandon();
    for (gl::RenderTarget* t : {&tile_resolve, &tile_cone, &progressive_accum, &progressive_display, &progressive_cone})
      t->abandon();
    tile_accum.abandon();
    tile_aov.abandon();
    vertex_array = 0;
    program = nullptr;
    context_reset();
  } else {
    drain_gl_errors();
    cache.clear();
    for (gl::RenderTarget* t : {&tile_resolve, &tile_cone, &progressive_accum, &progressive_display, &progressive_cone})
      t->release();
    tile_accum.release();
    tile_aov.release();
    if (vertex_array != 0) glDeleteVertexArrays(1, &vertex_array);
    vertex_array = 0;
    program = nullptr;
  }
  display_program.reset();  // deleted in the old context when there is no reset function
  create_objects();
  if (!shader.source.empty()) {
    program = &cache.get(shader);
    write_params(*program, values);
  }
  if (!display_shader.source.empty()) {
    display_program = std::make_unique<gl::Program>(display_shader);
    write_params(*display_program, display_values);
  }
  progressive_samples = 0;
  progressive_pass.clear();
  progressive_cone_valid = false;
  if (accum_w > 0) {
    progressive_accum.ensure(accum_w, accum_h, GL_RGBA32F);
    progressive_display.ensure(accum_w, accum_h, GL_RGBA32F);
    const float zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(progressive_accum.framebuffer(), GL_COLOR, 0, zero);
  }
}

bool Renderer::State::write_param(const gl::Program& target, std::string_view uniform,
                                  const std::vector<double>& value) const {
  const gl::UniformInfo* info = target.find_uniform(uniform);
  if (info == nullptr || uniform.starts_with("fx_")) return false;
  gl::write_uniform(target.id(), *info, uniform, value);
  return true;
}

void Renderer::State::write_params(const gl::Program& target, const ParamValues& params) const {
  for (const auto& [uniform, value] : params) write_param(target, uniform, value);
}

void Renderer::State::draw(const gl::Program& p, const gl::Tile& viewport, double offset_x, double offset_y, int frame,
                           int mode) const {
  glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  glProgramUniform2f(p.id(), p.offset, static_cast<float>(offset_x), static_cast<float>(offset_y));
  glProgramUniform1i(p.id(), p.frame, frame);
  glProgramUniform1i(p.id(), p.mode, mode);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void Renderer::State::begin_draws(const gl::Program& p, double width, double height, double time) const {
  glBindVertexArray(vertex_array);
  glUseProgram(p.id());
  p.bind_loop_guards();
  glProgramUniform2f(p.id(), p.resolution, static_cast<float>(width), static_cast<float>(height));
  glProgramUniform1f(p.id(), p.time, static_cast<float>(time));
  glProgramUniform1i(p.id(), p.accum, 0);
}

void Renderer::State::begin_accumulating() const {
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE);
}

bool has_cone_prepass(const gl::Program& p) {
  return p.find_uniform("fx_cone") != nullptr && p.find_uniform("fx_cone_block") != nullptr;
}

void Renderer::State::draw_cone_pass(const gl::Program& p, gl::RenderTarget& cone, const gl::Tile& area, bool blended,
                                     std::array<double, 2> image_origin) const {
  const gl::Tile blocks{0, 0, cone_blocks(area.width), cone_blocks(area.height)};
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, cone.framebuffer());
  if (blended) begin_accumulating();
  else glDisable(GL_BLEND);
  glProgramUniform1i(p.id(), p.find_uniform("fx_cone_block")->location, kConeBlock);
  draw(p, blocks, area.x - image_origin[0], area.y - image_origin[1], 0, 2);
}

void Renderer::State::read_cone(const gl::Program& p, const gl::RenderTarget* cone) {
  glProgramUniform1i(p.id(), p.find_uniform("fx_cone_block")->location, cone ? kConeBlock : 0);
  if (cone == nullptr) return;
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, cone->texture());
  glActiveTexture(GL_TEXTURE0);
  glProgramUniform1i(p.id(), p.find_uniform("fx_cone")->location, 1);
}

void Renderer::State::bind_progressive_textures(const gl::RenderTarget& unit0, const gl::RenderTarget& unit1) const {
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, unit1.texture());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, unit0.texture());
}

bool Renderer::State::prepare_progressive_draws() {
  const bool cone = has_cone_prepass(*program);
  bool drew = false;
  // One cone pass serves every sample until a restart: the cones are as wide as a block's
  // widest ray with any jitter (fx_cone_pass), and a pass is 1/64 of a sample's rays.
  if (cone && !progressive_cone_valid) {
    progressive_cone.ensure(cone_blocks(progressive_accum.width()), cone_blocks(progressive_accum.height()),
                            GL_RGBA32F);
    const float zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(progressive_cone.framebuffer(), GL_COLOR, 0, zero);
    bind_progressive_textures(progressive_display, progressive_accum);  // neither is read, nor drawn into
    draw_cone_pass(*program, progressive_cone, {0, 0, progressive_accum.width(), progressive_accum.height()}, true,
                   progressive_image_origin());
    progressive_cone_valid = true;
    drew = true;
  }
  // The samples: the display at unit 0 (fx_accum, not read by them), the cones (or any float
  // texture) at unit 1.
  bind_progressive_textures(progressive_display, cone ? progressive_cone : progressive_display);
  if (cone) read_cone(*program, &progressive_cone);
  return drew;
}

void Renderer::State::begin_resolving(const gl::RenderTarget& accum) const {
  glDisable(GL_BLEND);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, accum.texture());
}

Renderer::Renderer() : state_(std::make_unique<State>()) {
  if (epoxy_gl_version() < 45) throw GlError("the renderer needs OpenGL 4.5 core; the current context is older");
  state_->create_objects();
}

Renderer::~Renderer() {
  // The targets and programs free themselves; the vertex array is the last GL object.
  if (state_->vertex_array != 0) glDeleteVertexArrays(1, &state_->vertex_array);
}

struct PreparedProgram::Impl {
  std::unique_ptr<gl::Program> program;
};

PreparedProgram::PreparedProgram() = default;
PreparedProgram::~PreparedProgram() = default;
PreparedProgram::PreparedProgram(PreparedProgram&&) noexcept = default;
PreparedProgram& PreparedProgram::operator=(PreparedProgram&&) noexcept = default;
PreparedProgram::operator bool() const { return impl_ && impl_->program; }

PreparedProgram prepare_program(const GeneratedShader& shader) {
  PreparedProgram prepared;
  prepared.impl_ = std::make_unique<PreparedProgram::Impl>();
  prepared.impl_->program = std::make_unique<gl::Program>(shader);
  const gl::Program& p = *prepared.impl_->program;
  // The progressive path's draws in the one state the renderer makes them all in (the cone
  // pass, the samples, the resolve: a float target with additive blending, float textures at
  // units 0 and 1; prepare_progressive_draws, resolve_to_bound_framebuffer). llvmpipe compiles a
  // variant of the program at its first draw in each state (target format, blending, the bound
  // textures' formats and whether their sizes are powers of two; 3x3, like most picture sizes,
  // is not), and it does so per context: there the one state is what keeps the swap to one
  // compile on the UI thread (docs/PERFORMANCE.md). Drivers whose contexts share compiled
  // variants have nothing left to compile at the swap. Vertex arrays and framebuffers are not
  // shared between contexts: these are this context's own.
  gl::RenderTarget sum, display, cones;
  sum.ensure(3, 3, GL_RGBA32F);
  display.ensure(3, 3, GL_RGBA32F);
  cones.ensure(3, 3, GL_RGBA32F);
  GLuint vertex_array = 0;
  glCreateVertexArrays(1, &vertex_array);
  glBindVertexArray(vertex_array);
  glUseProgram(p.id());
  p.bind_loop_guards();  // binding points are the context's own, the buffer is shared
  glViewport(0, 0, 1, 1);
  glProgramUniform2f(p.id(), p.resolution, 1.0f, 1.0f);
  glProgramUniform1i(p.id(), p.accum, 0);
  const bool cone = has_cone_prepass(p);
  if (cone) {
    glProgramUniform1i(p.id(), p.find_uniform("fx_cone")->location, 1);
    glProgramUniform1i(p.id(), p.find_uniform("fx_cone_block")->location, kConeBlock);
  }
  auto bind = [](const gl::RenderTarget& unit0, const gl::RenderTarget& unit1) {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, unit1.texture());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, unit0.texture());
  };
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, sum.framebuffer());
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE);
  bind(display, cones);
  for (int mode : {2, 0}) {
    if (mode == 2 && !cone) continue;
    glProgramUniform1i(p.id(), p.mode, mode);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, display.framebuffer());
  bind(sum, cones);
  glProgramUniform1i(p.id(), p.mode, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  glFinish();
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glUseProgram(0);
  glBindVertexArray(0);
  glDeleteVertexArrays(1, &vertex_array);
  return prepared;
}

void Renderer::State::use(gl::Program& next, const GeneratedShader& next_shader) {
  program = &next;
  shader = next_shader;
  values.clear();
  for (const ParamSlot& slot : shader.params)
    if (write_param(*program, slot.uniform, slot.value)) values[slot.uniform] = slot.value;
  cache.trim(kMaxCachedPrograms, program);
}

void Renderer::set_shader(const GeneratedShader& shader) {
  state_->use(state_->cache.get(shader), shader);
  state_->progressive_cone_valid = false;  // another graph, or the same with its table's values
}

void Renderer::set_shader(const GeneratedShader& shader, PreparedProgram prepared) {
  if (!prepared) throw std::invalid_argument("Renderer::set_shader: an empty PreparedProgram");
  state_->use(state_->cache.put(shader, std::move(prepared.impl_->program)), shader);
}

void Renderer::keep_program(const GeneratedShader& shader, PreparedProgram prepared) {
  if (!prepared) throw std::invalid_argument("Renderer::keep_program: an empty PreparedProgram");
  state_->cache.put(shader, std::move(prepared.impl_->program));
  state_->cache.trim(kMaxCachedPrograms, state_->program);
}

void Renderer::pin_program(std::uint64_t hash) { state_->cache.pin(hash); }

void Renderer::set_display_shader(const GeneratedShader& display) {
  State& s = *state_;
  // The viewer sets it at every rebuild; most leave the display transform as it was (only the
  // uniforms' defaults may differ), so the program it has is kept rather than compiled again.
  const bool same =
      s.display_program && !display.source.empty() && same_program(s.display_shader.source, display.source);
  if (!same) s.display_program.reset();
  s.display_values.clear();
  s.display_shader = display;
  if (display.source.empty()) return;
  if (!same) {
    try {
      s.display_program = std::make_unique<gl::Program>(display);
    } catch (...) {
      s.display_shader = GeneratedShader{};
      throw;
    }
  }
  for (const ParamSlot& slot : display.params)
    if (s.write_param(*s.display_program, slot.uniform, slot.value)) s.display_values[slot.uniform] = slot.value;
}

bool Renderer::has_shader() const { return state_->program != nullptr; }

std::vector<LoopGuardHit> Renderer::loop_guard_hits() const {
  return state_->program ? state_->program->loop_guard_hits() : std::vector<LoopGuardHit>{};
}

void Renderer::clear_loop_guards() {
  if (state_->program) state_->program->clear_loop_guards();
}

bool Renderer::set_param(std::string_view uniform, const std::vector<double>& value) {
  state_->require_program();
  if (state_->display_program && state_->write_param(*state_->display_program, uniform, value))
    state_->display_values[std::string(uniform)] = value;
  const bool known = std::any_of(state_->shader.params.begin(), state_->shader.params.end(),
                                 [&](const ParamSlot& s) { return s.uniform == uniform; });
  // A parameter the compiler optimised away still counts as known.
  if (!state_->write_param(*state_->program, uniform, value)) return known;
  std::vector<double>& held = state_->values[std::string(uniform)];
  if (held != value) state_->progressive_cone_valid = false;  // the field or the camera moved
  held = value;
  return true;
}

void Renderer::set_context_reset(std::function<void()> reset) { state_->context_reset = std::move(reset); }

Image Renderer::render(const RenderSettings& settings) {
  RenderJob job(*this, settings);
  while (!job.step(1e9)) {
  }
  return job.take_image();
}

void Renderer::begin_accumulation(int width, int height, double time, const ImageFrame& frame) {
  if (width < 1 || height < 1) throw std::invalid_argument("accumulation target must be at least 1x1");
  if (!(frame.width > 0.0 && frame.height > 0.0 && std::isfinite(frame.x) && std::isfinite(frame.y) &&
        std::isfinite(frame.width) && std::isfinite(frame.height)))
    throw std::invalid_argument("the image frame must have a finite position and a positive size");
  if (width > state_->max_tile || height > state_->max_tile) {
    throw std::invalid_argument("accumulation target larger than the GL maximum (" + std::to_string(state_->max_tile) +
                                ")");
  }
  state_->progressive_accum.ensure(width, height, GL_RGBA32F);
  state_->progressive_display.ensure(width, height, GL_RGBA32F);
  const float zero[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(state_->progressive_accum.framebuffer(), GL_COLOR, 0, zero);
  state_->progressive_samples = 0;
  state_->progressive_time = time;
  state_->progressive_frame = frame;
  state_->progressive_pass.clear();
  state_->progressive_cone_valid = false;
}

void Renderer::add_sample() { advance_accumulation(1e9, 0.0, state_->progressive_samples + 1); }

double Renderer::advance_accumulation(double budget_seconds, double draw_budget, int max_samples) {
  State& s = *state_;
  s.require_program();
  if (!s.progressive_accum.allocated()) throw std::logic_error("Renderer: begin_accumulation() before add_sample()");
  const auto started = std::chrono::steady_clock::now();
  if (s.progressive_samples >= max_samples) return 0.0;
  const bool timed = draw_budget > 0.0;
  if (timed) s.progressive_sizer.set_budget(draw_budget);
  const gl::Tile whole{0, 0, s.progressive_accum.width(), s.progressive_accum.height()};
  gl::GlStateGuard guard;
  drain_gl_errors();
  const auto image = s.progressive_image_size();
  const auto origin = s.progressive_image_origin();
  s.begin_draws(*s.program, image[0], image[1], s.progressive_time);
  // The cone pass after a restart is this call's first draw: timed like the samples' (a draw
  // waits to be timed), and the budget checked after it, as after any draw.
  const auto cone_t0 = std::chrono::steady_clock::now();
  const bool cone_drawn = s.prepare_progressive_draws();
  if (cone_drawn && timed) {
    glFinish();
    s.progressive_sizer.record_other(seconds_between(cone_t0, std::chrono::steady_clock::now()));
  }
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.progressive_accum.framebuffer());
  s.begin_accumulating();
  int failures = 0;
  for (long long drawn = cone_drawn ? 1 : 0; s.progressive_samples < max_samples; ++drawn) {
    if (s.progressive_pass.empty())
      s.progressive_pass.start(whole, timed ? s.progressive_sizer.side() : kDefaultTileSize);
    const gl::Tile piece = s.progressive_pass.front();
    const double elapsed = seconds_between(started, std::chrono::steady_clock::now());
    if (drawn > 0 && elapsed + (timed ? s.progressive_sizer.predict(piece) : 0.0) > budget_seconds) break;
    // One target for the whole picture: gl_FragCoord is already global, fx_offset is the jitter
    // less the frame's origin.
    const auto jitter = sample_jitter(s.progressive_samples);
    const auto t0 = std::chrono::steady_clock::now();
    s.draw(*s.program, piece, jitter[0] - origin[0], jitter[1] - origin[1], s.progressive_samples, 0);
    if (timed) {
      if (draws_failed(false)) {
        // The accumulation is lost with the context: rebuilt cleared, it starts again.
        if (++failures > 2) throw_gl_failure("a progressive sample");
        s.progressive_sizer.count_recovery();
        s.rebuild();
        s.begin_draws(*s.program, image[0], image[1], s.progressive_time);
        s.prepare_progressive_draws();
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.progressive_accum.framebuffer());
        s.begin_accumulating();
        continue;
      }
    }
    s.progressive_pass.pop_front();
    // Only what is still to draw is re-cut: the piece just drawn is done.
    if (timed && s.progressive_sizer.record(piece, seconds_between(t0, std::chrono::steady_clock::now())))
      s.progressive_pass.resplit(s.progressive_sizer.side());
    if (s.progressive_pass.empty()) {
      ++s.progressive_samples;
      if (timed) s.progressive_sizer.pass_done();
    }
  }
  return seconds_between(started, std::chrono::steady_clock::now());
}

int Renderer::accumulated_samples() const { return state_->progressive_samples; }

double Renderer::pass_fraction() const {
  const State& s = *state_;
  if (s.progressive_pass.empty() || !s.progressive_accum.allocated()) return 0.0;
  const double total = static_cast<double>(s.progressive_accum.width()) * s.progressive_accum.height();
  return 1.0 - static_cast<double>(s.progressive_pass.remaining_pixels()) / total;
}

const DrawStats& Renderer::accumulation_stats() const { return state_->progressive_sizer.stats(); }

namespace {
void blit_display(const gl::RenderTarget& display, GLuint destination, const GLint viewport[4]);
}  // namespace

void Renderer::resolve_to_bound_framebuffer() {
  State& s = *state_;
  s.require_program();
  gl::RenderTarget& accum = s.progressive_accum;
  gl::RenderTarget& display = s.progressive_display;
  if (!accum.allocated()) throw std::logic_error("Renderer: begin_accumulation() before resolving");
  GLint destination = 0, viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &destination);
  glGetIntegerv(GL_VIEWPORT, viewport);
  gl::GlStateGuard guard;
  if (s.progressive_samples == 0 && s.progressive_pass.empty()) {
    // Nothing accumulated: the mean is undefined (0/0), show black rather than NaN.
    const float black[4] = {0, 0, 0, 1};
    glClearNamedFramebufferfv(display.framebuffer(), GL_COLOR, 0, black);
  } else {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, display.framebuffer());
    if (s.display_program) {  // the display transform alone: nothing of the march runs
      s.begin_draws(*s.display_program, accum.width(), accum.height(), s.progressive_time);
      s.begin_resolving(accum);
      s.draw(*s.display_program, {0, 0, accum.width(), accum.height()}, 0.0, 0.0, s.progressive_samples, 1);
      return blit_display(display, static_cast<GLuint>(destination), viewport);
    }
    s.begin_draws(*s.program, accum.width(), accum.height(), s.progressive_time);
    // In the samples' draw state (a float target, additive blending onto zero, float textures at
    // units 0 and 1, as prepare_program drew it): llvmpipe compiles a program once per state
    // it draws in, and a resolve in a state of its own cost one more compile at every swap.
    const float zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(display.framebuffer(), GL_COLOR, 0, zero);
    s.begin_accumulating();
    s.bind_progressive_textures(accum, s.progressive_cone.allocated() ? s.progressive_cone : accum);
    s.draw(*s.program, {0, 0, accum.width(), accum.height()}, 0.0, 0.0, s.progressive_samples, 1);
  }
  blit_display(display, static_cast<GLuint>(destination), viewport);
}

void Renderer::show_to_bound_framebuffer() {
  const gl::RenderTarget& display = state_->progressive_display;
  if (!display.allocated()) throw std::logic_error("Renderer: begin_accumulation() before showing");
  GLint destination = 0, viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &destination);
  glGetIntegerv(GL_VIEWPORT, viewport);
  blit_display(display, static_cast<GLuint>(destination), viewport);
}

namespace {

void blit_display(const gl::RenderTarget& display, GLuint destination, const GLint viewport[4]) {
  // A blit places the picture in the caller's viewport, scaled if the target is smaller
  // (dynamic resolution), whatever the caller's framebuffer origin.
  const bool same_size = viewport[2] == display.width() && viewport[3] == display.height();
  glBlitNamedFramebuffer(display.framebuffer(), destination, 0, 0, display.width(), display.height(), viewport[0],
                         viewport[1], viewport[0] + viewport[2], viewport[1] + viewport[3], GL_COLOR_BUFFER_BIT,
                         same_size ? GL_NEAREST : GL_LINEAR);
}

}  // namespace

size_t Renderer::cached_programs() const { return state_->cache.size(); }

long long Renderer::compiled_programs() const { return state_->cache.compiled(); }

bool Renderer::has_program(std::uint64_t hash) const { return state_->cache.contains(hash); }

std::string Renderer::gl_renderer() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return renderer != nullptr ? renderer : "unknown";
}

}  // namespace fx
