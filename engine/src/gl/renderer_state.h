// SPDX-License-Identifier: MIT
#pragma once
// The renderer's GL objects and the draw primitives shared by Renderer (the progressive path)
// and RenderJob (tiled renders), with what it takes to rebuild them after a lost context.
#include <epoxy/gl.h>

#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fx/renderer.h"
#include "gl/draw_scheduler.h"
#include "gl/gl_program.h"
#include "gl/render_target.h"
#include "gl/target_set.h"

namespace fx {

using ParamValues = std::map<std::string, std::vector<double>, std::less<>>;

struct Renderer::State {
  GLuint vertex_array = 0;
  gl::ProgramCache cache;
  gl::Program* program = nullptr;
  GeneratedShader shader;  // the current one: recompiled from here after a lost context
  ParamValues values;      // what set_param wrote, written again after a rebuild
  int max_tile = 0;        // the largest square both a texture and a viewport can be
  std::function<void()> context_reset;

  // RenderJob: per-tile targets, reused between renders. The accumulation's layer 0 is the sum
  // of samples; with adaptive sampling layer 1 holds their squares (fragment output 1).
  gl::TargetSet tile_accum;
  gl::RenderTarget tile_resolve;
  gl::TargetSet tile_aov;      // RenderSettings::aovs: the sums of mode 4's three outputs
  gl::RenderTarget tile_cone;  // the cone pre-pass's start per block of the tile (RG32F)

  // The progressive path.
  gl::RenderTarget progressive_accum, progressive_display;
  // The display is float (RGBA32F) so that the resolve draws in the samples' state (one compile
  // per program on llvmpipe, see prepare_program). The cone pre-pass's start per block of the
  // whole picture (RGBA32F for the same reason), marched before the first draw after a
  // restart; stale once a param or the program's graph changes.
  gl::RenderTarget progressive_cone;
  bool progressive_cone_valid = false;
  // Renderer::set_display_shader: the resolve's own program (not in the cache: it must outlive
  // every trim), rebuilt from its shader after a lost context.
  std::unique_ptr<gl::Program> display_program;
  GeneratedShader display_shader;
  ParamValues display_values;
  int progressive_samples = 0;
  double progressive_time = 0.0;
  ImageFrame progressive_frame;  // where the camera's image lies in the target
  // The frame in the target's pixels: its size (fx_resolution) and its origin (taken off fx_offset).
  std::array<double, 2> progressive_image_size() const {
    return {progressive_frame.width * progressive_accum.width(), progressive_frame.height * progressive_accum.height()};
  }
  std::array<double, 2> progressive_image_origin() const {
    return {progressive_frame.x * progressive_accum.width(), progressive_frame.y * progressive_accum.height()};
  }
  gl::PassPieces progressive_pass;
  // Starts small: the viewer's first draw at a new size should not hold a UI frame up.
  gl::DrawSizer progressive_sizer{0.0, kDefaultTileSize / 2, kDefaultTileSize * 4, true};

  // Makes `next` (in the cache) the program drawn: params reset to the shader's table, the
  // least recently used programs beyond kMaxCachedPrograms deleted.
  void use(gl::Program& next, const GeneratedShader& next_shader);
  void create_objects();
  // After a failed draw: a fresh context (if a reset function is set) and every object again;
  // the progressive target comes back cleared, at its size.
  void rebuild();
  void require_program() const {
    if (program == nullptr) throw std::logic_error("Renderer: set_shader() before drawing");
  }
  // Writes one parameter into `target`; false when the program has no such active uniform.
  bool write_param(const gl::Program& target, std::string_view uniform, const std::vector<double>& value) const;
  void write_params(const gl::Program& target, const ParamValues& params) const;

  void draw(const gl::Program& p, const gl::Tile& viewport, double offset_x, double offset_y, int frame,
            int mode) const;
  // `width` x `height`: the image the camera spans (fx_resolution), in pixels of the target.
  void begin_draws(const gl::Program& p, double width, double height, double time) const;
  void begin_accumulating() const;
  void begin_resolving(const gl::RenderTarget& accum) const;

  // The cone pre-pass (multi-resolution first hit, nodes/output/render.glsl's fx_cone_pass), for
  // programs that have one (has_cone_prepass): one cone per kConeBlock x kConeBlock pixels of
  // `area` (x, y: its origin in the picture) into `cone`, a texel per block at least. Changes the draw
  // framebuffer and blending; the caller binds its accumulation target after it.
  // `blended`: onto a cleared target with the accumulation's blending (the progressive path's
  // one draw state), else blending off.
  // `image_origin`: where the image's pixel (0, 0) lies in the target (the progressive frame's).
  void draw_cone_pass(const gl::Program& p, gl::RenderTarget& cone, const gl::Tile& area, bool blended = false,
                      std::array<double, 2> image_origin = {0.0, 0.0}) const;
  // The program's samples start from `cone` (texture unit 1), or from the camera (nullptr).
  static void read_cone(const gl::Program& p, const gl::RenderTarget* cone);
  // Before the progressive path's sample draws: binds the textures they see in the state
  // prepare_program compiled the program for, marches progressive_cone when it is stale and has
  // the program read it. True when it drew that cone pass.
  bool prepare_progressive_draws();
  void bind_progressive_textures(const gl::RenderTarget& unit0, const gl::RenderTarget& unit1) const;
};

// The cone pre-pass's blocks: 8x8 pixels, one texel of the start target each.
inline constexpr int kConeBlock = 8;
inline constexpr int cone_blocks(int pixels) { return (pixels + kConeBlock - 1) / kConeBlock; }

// Whether the program has the cone pre-pass (the glsl targets' fx_cone, fx_cone_block).
bool has_cone_prepass(const gl::Program& p);

// Waits for the draws so far and says whether they failed: a GL error, a context reset, or the
// test hook's injected failure.
bool draws_failed(bool injected);
void drain_gl_errors();
[[noreturn]] void throw_gl_failure(const std::string& during);
double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b);

}  // namespace fx
