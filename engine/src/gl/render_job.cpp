// SPDX-License-Identifier: MIT
// Tiled renders a budget at a time: each tile accumulates its samples in its own float target,
// drawn in pieces that the draw budget sizes, then is resolved and read back into the image.
// A failed draw rebuilds the renderer and redraws the tile it was in; finished tiles are kept.
#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <stdexcept>

#include "fx/gl_context.h"
#include "fx/renderer.h"
#include "gl/gl_state_guard.h"
#include "gl/renderer_state.h"
#include "gl/tile_noise.h"

namespace fx {
namespace {

using Clock = std::chrono::steady_clock;

// A tile that fails this many times in a row is not a passing driver hiccup.
constexpr int kMaxTileFailures = 3;

std::uint64_t fnv1a(std::uint64_t h, const void* data, size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

}  // namespace

struct RenderJob::State {
  Renderer::State& renderer;
  RenderSettings settings;
  GeneratedShader shader;
  ParamValues values;
  gl::DrawSizer sizer;
  int tile_size = 0;
  int target_w = 0, target_h = 0;
  Image image;
  AovImage aovs;
  std::deque<gl::Tile> tiles;  // still to draw; the front one is in progress
  RenderProgress progress;
  Clock::time_point started = Clock::now();
  long long draws = 0;  // numbers the draws for the failure hook
  bool cancelled = false;

  // The tile in progress.
  bool tile_started = false;
  int sample = 0;
  gl::PassPieces pieces;
  int failures_in_tile = 0;
  std::vector<TileSamples> tile_samples;  // finished tiles
  std::vector<float> sums, squares;       // the convergence test's read-back
  std::array<std::vector<float>, 3> aov_sums;

  State(Renderer::State& r, RenderSettings s, int tile)
      : renderer(r),
        settings(std::move(s)),
        shader(r.shader),
        values(r.values),
        sizer(settings.draw_budget, tile, tile, false),
        tile_size(tile) {}

  gl::Program& program() { return renderer.cache.get(shader); }

  bool adaptive() const { return settings.noise > 0.0; }
  // The first pass after which a tile may stop: a variance needs two samples.
  int first_check() const { return std::max(2, std::min(settings.min_samples, settings.samples)); }

  gl::Program& prepare() {
    gl::Program& p = program();
    renderer.write_params(p, values);
    renderer.tile_accum.ensure(target_w, target_h, adaptive() ? 2 : 1);
    if (settings.aovs) renderer.tile_aov.ensure(target_w, target_h, 3);
    renderer.tile_resolve.ensure(target_w, target_h, GL_RGBA32F);
    if (has_cone_prepass(p)) {
      renderer.tile_cone.ensure(cone_blocks(target_w), cone_blocks(target_h), GL_RG32F);
    }
    renderer.begin_draws(p, settings.width, settings.height, settings.time);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    return p;
  }

  gl::Program& recover() {
    if (++failures_in_tile >= kMaxTileFailures) {
      const gl::Tile& t = tiles.front();
      throw GlError("the tile at " + std::to_string(t.x) + "," + std::to_string(t.y) + " failed " +
                    std::to_string(failures_in_tile) + " times in a row, each after rebuilding the GL state");
    }
    sizer.count_recovery();
    renderer.rebuild();
    progress.passes_done -= sample;  // the tile's samples went with its target
    tile_started = false;
    return prepare();
  }

  // Marches the tile's cones into tile_cone and has the tile's samples read it.
  void draw_cone_pass(const gl::Program& p, const gl::Tile& tile) {
    if (settings.cone_prepass) renderer.draw_cone_pass(p, renderer.tile_cone, tile);
    read_cone(p);
  }
  // Has the samples read tile_cone (or no cone). Again at each step that goes on with a tile:
  // what ran between two steps may have bound another texture there.
  void read_cone(const gl::Program& p) const {
    Renderer::State::read_cone(p, settings.cone_prepass ? &renderer.tile_cone : nullptr);
  }

  void finish_tile(const gl::Program& p, const gl::Tile& tile, std::vector<float>& pixels) {
    const gl::Tile local{0, 0, tile.width, tile.height};
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, renderer.tile_resolve.framebuffer());
    if (!settings.display.source.empty()) {  // RenderSettings::display
      gl::Program& display = renderer.cache.get(settings.display);
      renderer.write_params(display, values);  // exposure, gamma: animated ones too
      renderer.begin_draws(display, settings.width, settings.height, settings.time);
      renderer.begin_resolving(renderer.tile_accum.layer(0));
      renderer.draw(display, local, tile.x, tile.y, settings.samples, 1);
      renderer.begin_draws(p, settings.width, settings.height, settings.time);  // the next tile's samples
    } else {
      renderer.begin_resolving(renderer.tile_accum.layer(0));
      renderer.draw(p, local, tile.x, tile.y, settings.samples, 1);
    }
    // Stats are read raw: the resolve's display transform would mangle the counts. So is the
    // linear mean, divided here by the count each pixel's alpha holds.
    const bool raw = settings.stats || settings.linear;
    read_back(raw ? renderer.tile_accum.layer(0) : renderer.tile_resolve, tile, pixels);
    if (settings.aovs) read_back(renderer.tile_accum.layer(0), tile, sums);  // the counts
    if (settings.linear && !settings.stats) {
      for (size_t i = 0; i < pixels.size(); i += 4) {
        const float count = std::max(pixels[i + 3], 1.0f);
        for (size_t c = 0; c < 3; ++c) pixels[i + c] /= count;
        pixels[i + 3] = 1.0f;
      }
    }
    // GL rows run bottom-up, the image's top-down.
    for (int row = 0; row < tile.height; ++row) {
      const int image_y = settings.height - 1 - (tile.y + row);
      const float* src = pixels.data() + static_cast<size_t>(row) * static_cast<size_t>(tile.width) * 4;
      std::copy(src, src + static_cast<size_t>(tile.width) * 4, image.pixel(tile.x, image_y));
    }
    if (settings.aovs) finish_aovs(tile, sums);
  }

  // The AOV sums of the tile as means (fx/render_passes.h): over the samples that hit, or over
  // all of them (coverage, steps); `counts` is the beauty's read-back, alpha = samples.
  void finish_aovs(const gl::Tile& tile, const std::vector<float>& counts) {
    for (int i = 0; i < 3; ++i) read_back(renderer.tile_aov.layer(i), tile, aov_sums[static_cast<size_t>(i)]);
    const auto& [normal_depth, position_hits, albedo_steps] = aov_sums;
    for (int row = 0; row < tile.height; ++row) {
      for (int col = 0; col < tile.width; ++col) {
        const size_t i = (static_cast<size_t>(row) * static_cast<size_t>(tile.width) + static_cast<size_t>(col)) * 4;
        float* out = aovs.pixel(tile.x + col, settings.height - 1 - (tile.y + row));
        const float samples = std::max(counts[i + 3], 1.0f), hits = position_hits[i + 3];
        out[kAovCoverage] = hits / samples;
        out[kAovSteps] = albedo_steps[i + 3] / samples;
        if (hits <= 0.0f) {
          std::fill(out, out + kAovCoverage, 0.0f);
          std::fill(out + kAovAlbedo, out + kAovAlbedo + 3, 0.0f);
          out[kAovDepth] = kMissDepth;
          continue;
        }
        const float n[3] = {normal_depth[i], normal_depth[i + 1], normal_depth[i + 2]};
        const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (size_t c = 0; c < 3; ++c) {
          out[kAovNormal + c] = length > 0.0f ? n[c] / length : 0.0f;
          out[kAovPosition + c] = position_hits[i + c] / hits;
          out[kAovAlbedo + c] = albedo_steps[i + c] / hits;
        }
        out[kAovDepth] = normal_depth[i + 3] / hits;
      }
    }
  }

  // The tile's pixels of `target`, GL rows (bottom-up).
  static void read_back(const gl::RenderTarget& target, const gl::Tile& tile, std::vector<float>& out) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    out.resize(static_cast<size_t>(tile.width) * static_cast<size_t>(tile.height) * 4);
    glReadPixels(0, 0, tile.width, tile.height, GL_RGBA, GL_FLOAT, out.data());
  }

  // Adaptive sampling: whether the tile's noisiest pixel is below the threshold now.
  bool converged(const gl::Tile& tile) {
    read_back(renderer.tile_accum.layer(0), tile, sums);
    read_back(renderer.tile_accum.layer(1), tile, squares);
    return gl::tile_noise(sums, squares) < settings.noise;
  }

  void record_tile(const gl::Tile& tile) {
    tile_samples.push_back({tile.x, settings.height - tile.y - tile.height, tile.width, tile.height, sample});
    if (sample >= settings.samples) return;
    ++progress.converged;
    progress.passes_total -= settings.samples - sample;
  }

  void report_pass() {
    ++progress.passes_done;
    if (!settings.progress) return;
    // Waiting for the pass keeps the progress (and its ETA) honest; without a callback the
    // driver is free to queue passes.
    glFinish();
    progress.seconds = seconds_between(started, Clock::now());
    settings.progress(progress);
  }
};

RenderJob::RenderJob(Renderer& renderer, RenderSettings settings) {
  Renderer::State& r = *renderer.state_;
  r.require_program();
  if (settings.width < 1 || settings.height < 1) throw std::invalid_argument("render size must be at least 1x1");
  if (settings.samples < 1) throw std::invalid_argument("render needs at least one sample");
  if (static_cast<long long>(settings.width) * settings.height > kMaxImagePixels) {
    throw std::invalid_argument("render size exceeds the largest image (" + std::to_string(kMaxImagePixels) +
                                " pixels)");
  }
  if (!(settings.draw_budget >= 0.0))
    throw std::invalid_argument("the draw budget must be 0 (untimed) or more seconds");
  if (!(settings.noise >= 0.0) || !std::isfinite(settings.noise))
    throw std::invalid_argument("the noise threshold must be 0 (off) or a positive number");
  if (settings.noise > 0.0 && settings.min_samples < 2)
    throw std::invalid_argument("adaptive sampling needs a minimum of at least 2 samples");
  if (settings.aovs && glGetProgramResourceIndex(r.program->id(), GL_PROGRAM_OUTPUT, "fx_out2") == GL_INVALID_INDEX)
    throw std::invalid_argument("AOV passes need a shader with the glsl target's mode 4 (fx_out2)");
  if (settings.noise > 0.0 &&
      glGetProgramResourceIndex(r.program->id(), GL_PROGRAM_OUTPUT, "fx_out1") == GL_INVALID_INDEX)
    throw std::invalid_argument("adaptive sampling needs a shader whose samples write their squares to fx_out1");
  const int tile = std::min(settings.tile_size > 0 ? settings.tile_size : kDefaultTileSize, r.max_tile);
  state_ = std::make_unique<State>(r, std::move(settings), tile);
  State& s = *state_;
  s.target_w = std::min(tile, s.settings.width);
  s.target_h = std::min(tile, s.settings.height);
  s.image = Image(s.settings.width, s.settings.height);
  if (s.settings.aovs) s.aovs = AovImage(s.settings.width, s.settings.height);
  const std::vector<gl::Tile> tiles = gl::make_tiles({0, 0, s.settings.width, s.settings.height}, tile);
  s.tiles.assign(tiles.begin(), tiles.end());
  s.progress.tiles = static_cast<int>(tiles.size());
  s.progress.passes_total = static_cast<long long>(tiles.size()) * s.settings.samples;
}

RenderJob::~RenderJob() = default;

bool RenderJob::step(double budget_seconds) {
  State& s = *state_;
  if (s.cancelled || s.tiles.empty()) return true;
  const auto started = Clock::now();
  const bool timed = s.settings.draw_budget > 0.0;
  gl::GlStateGuard guard;
  drain_gl_errors();
  gl::Program* p = &s.prepare();
  if (s.tile_started && has_cone_prepass(*p)) s.read_cone(*p);  // the last step left no cone (below)
  std::vector<float> pixels;
  for (long long drawn = 0; !s.tiles.empty(); ++drawn) {
    const gl::Tile tile = s.tiles.front();
    // The tile's own targets start at (0, 0): gl_FragCoord is tile-local and fx_offset carries
    // the tile origin, so every pixel computes exactly what one big draw would.
    const gl::Tile local{0, 0, tile.width, tile.height};
    if (!s.tile_started) {
      s.renderer.tile_accum.clear();
      if (s.settings.aovs) s.renderer.tile_aov.clear();
      if (has_cone_prepass(*p)) s.draw_cone_pass(*p, tile);
      s.sample = 0;
      s.pieces.start(local, s.sizer.side());
      s.tile_started = true;
    }
    const gl::Tile piece = s.pieces.front();
    if (drawn > 0 && seconds_between(started, Clock::now()) + s.sizer.predict(piece) > budget_seconds) break;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.renderer.tile_accum.framebuffer());
    s.renderer.begin_accumulating();
    const auto jitter = sample_jitter(s.sample);
    const auto t0 = Clock::now();
    s.renderer.draw(*p, piece, tile.x + jitter[0], tile.y + jitter[1], s.sample, s.settings.stats ? 3 : 0);
    if (s.settings.aovs) {  // the same sample's first hit, into the AOV targets
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.renderer.tile_aov.framebuffer());
      s.renderer.draw(*p, piece, tile.x + jitter[0], tile.y + jitter[1], s.sample, 4);
    }
    const bool injected = s.settings.fail_draw && s.settings.fail_draw(s.draws);
    ++s.draws;
    if ((timed || injected) && draws_failed(injected)) {
      p = &s.recover();
      continue;
    }
    s.pieces.pop_front();
    // Only what is still to draw is re-cut: the piece just drawn is done.
    if (timed && s.sizer.record(piece, seconds_between(t0, Clock::now()))) s.pieces.resplit(s.sizer.side());
    if (!s.pieces.empty()) continue;
    ++s.sample;
    s.report_pass();
    const bool more =
        s.sample < s.settings.samples && !(s.adaptive() && s.sample >= s.first_check() && s.converged(tile));
    if (more) {
      s.pieces.start(local, s.sizer.side());
      continue;
    }
    s.finish_tile(*p, tile, pixels);
    if (glGetError() != GL_NO_ERROR || glGetGraphicsResetStatus() != GL_NO_ERROR) {
      p = &s.recover();
      continue;
    }
    s.record_tile(tile);
    s.tiles.pop_front();
    s.tile_started = false;
    s.failures_in_tile = 0;
    ++s.progress.tile;
  }
  // The progressive path draws with the renderer's own values; this job's are only its own
  // (the cone's start target among them: the progressive path binds its own at each step).
  if (has_cone_prepass(*p)) Renderer::State::read_cone(*p, nullptr);
  if (s.renderer.program == p) s.renderer.write_params(*p, s.renderer.values);
  return s.tiles.empty();
}

bool RenderJob::done() const { return state_->tiles.empty(); }
void RenderJob::cancel() { state_->cancelled = true; }
bool RenderJob::cancelled() const { return state_->cancelled; }

RenderProgress RenderJob::progress() const {
  RenderProgress p = state_->progress;
  p.seconds = seconds_between(state_->started, Clock::now());
  return p;
}

const DrawStats& RenderJob::stats() const { return state_->sizer.stats(); }
const std::vector<TileSamples>& RenderJob::tile_samples() const { return state_->tile_samples; }
const Image& RenderJob::image() const { return state_->image; }
Image RenderJob::take_image() { return std::move(state_->image); }
const AovImage& RenderJob::aovs() const { return state_->aovs; }
AovImage RenderJob::take_aovs() { return std::move(state_->aovs); }

std::uint64_t RenderJob::key() const {
  const State& s = *state_;
  std::uint64_t h = 1469598103934665603ull;
  h = fnv1a(h, s.shader.source.data(), s.shader.source.size());
  for (const auto& [uniform, value] : s.values) {
    h = fnv1a(h, uniform.data(), uniform.size() + 1);
    h = fnv1a(h, value.data(), value.size() * sizeof(double));
  }
  const int numbers[8] = {s.settings.width,
                          s.settings.height,
                          s.settings.samples,
                          s.settings.cone_prepass ? 1 : 0,
                          s.settings.stats ? 1 : 0,
                          s.settings.linear ? 1 : 0,
                          s.adaptive() ? s.first_check() : 0,
                          s.settings.aovs ? 1 : 0};
  h = fnv1a(h, numbers, sizeof numbers);
  h = fnv1a(h, &s.settings.noise, sizeof s.settings.noise);
  return fnv1a(h, &s.settings.time, sizeof s.settings.time);
}

RenderCheckpoint RenderJob::checkpoint() const {
  const State& s = *state_;
  RenderCheckpoint c;
  c.key = key();
  for (const gl::Tile& t : s.tiles) c.pending.push_back({t.x, t.y, t.width, t.height});
  c.image = s.image;
  return c;
}

void RenderJob::resume(const RenderCheckpoint& c) {
  State& s = *state_;
  // A checkpoint keeps the beauty only.
  if (s.settings.aovs) throw std::invalid_argument("AOV passes cannot be resumed from a checkpoint");
  if (c.key != key() || c.image.width != s.settings.width || c.image.height != s.settings.height) {
    throw std::invalid_argument(
        "the checkpoint belongs to another graph or other render settings (size, samples, time, noise)");
  }
  s.image = c.image;
  s.tiles.clear();
  // Re-cut at this render's tile size: the targets are only that big.
  for (const RenderCheckpoint::Rect& r : c.pending)
    for (const gl::Tile& t : gl::make_tiles({r.x, r.y, r.width, r.height}, s.tile_size)) s.tiles.push_back(t);
  s.tile_started = false;
  s.progress.tile = 0;
  s.progress.tiles = static_cast<int>(s.tiles.size());
  s.progress.passes_done = 0;
  s.progress.converged = 0;
  s.progress.passes_total = static_cast<long long>(s.tiles.size()) * s.settings.samples;
}

}  // namespace fx
