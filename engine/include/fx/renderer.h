// SPDX-License-Identifier: MIT
#pragma once
// The GL renderer: draws a generated shader (the Target::Glsl contract, see codegen.h) one
// jittered sample per pass into a float accumulation target, tile by tile, and resolves the
// running mean through the shader's display transform. Needs a current OpenGL 4.5 core context
// (HeadlessGlContext, or the viewer's window) for its whole life; no GL types leak out of here.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fx/codegen.h"
#include "fx/diagnostics.h"
#include "fx/image.h"
#include "fx/render_checkpoint.h"
#include "fx/render_passes.h"

namespace fx {

// The GL driver refused a generated shader. Each diagnostic names the node that produced the
// offending line (Diagnostic::node_id) and the line of the generated source (Diagnostic::line).
// An InputError, since the graph (or a custom node's code) is what has to change.
class ShaderBuildError : public InputError {
 public:
  ShaderBuildError(std::vector<Diagnostic> diagnostics, std::string driver_log);
  const std::string& driver_log() const { return driver_log_; }

 private:
  std::string driver_log_;
};

// Where a long render is, for progress bars. One unit of work = one sample pass over one tile.
inline constexpr double kDefaultDrawBudget = 0.5;  // seconds

struct RenderProgress {
  int tile = 0;  // tiles finished
  int tiles = 0;
  long long passes_done = 0;
  long long passes_total = 0;  // shrinks when a tile stops early (RenderSettings::noise)
  double seconds = 0.0;        // since render() started
  int converged = 0;           // tiles that stopped before the maximum of samples
};

// What the draw scheduler did, for --bench and the tests: each draw (one sample pass over one
// piece of a tile) is timed when a draw budget is set, and the piece side halves after a draw
// that ran over it.
struct DrawStats {
  long long draws = 0;
  double slowest_draw_seconds = 0.0;
  int slowest_draw_side = 0;  // the piece side of that draw
  std::vector<int> sides;     // every piece side used, in the order first used
  // The slowest draw at the final (smallest) side: what the budget holds to once it has adapted.
  double slowest_at_final_side_seconds = 0.0;
  int recoveries = 0;  // failed draws recovered from (context and state rebuilt)
};

struct RenderSettings {
  int width = 640;
  int height = 360;
  int samples = 1;    // jittered passes averaged per pixel; 1 = the raw, unjittered image
  int tile_size = 0;  // side of the square tiles drawn; 0 = kDefaultTileSize
  double time = 0.0;  // seconds, for animated params (fx_time)
  // Each draw waits for the GPU (glFinish) and is timed; one over this many seconds halves the
  // side of the pieces drawn after it, so no draw trips a driver watchdog (Windows: ~2 s).
  // 0 = no timing, the driver may queue draws.
  double draw_budget = kDefaultDrawBudget;
  // Called after every pass; keep it cheap (throttle printing on the caller's side).
  std::function<void(const RenderProgress&)> progress;
  // Test hook: return true to make draw number `draw` (0-based, in this render) fail as a lost
  // context would; the render recovers and redraws the tile it was in.
  std::function<bool(long long draw)> fail_draw;
  // The cone pre-pass per tile (multi-resolution first hit) where the shader has one; false
  // marches every camera ray from the camera.
  bool cone_prepass = true;
  // Draws the shader's stats mode instead of colour: per pixel, the sums over the samples of
  // camera-ray steps, shadow-ray steps, steps the cone saved, flags (fx/render_stats.h).
  bool stats = false;
  // The image holds each pixel's linear mean (the sum of samples over their count: before the
  // graph's exposure, tone map and gamma), alpha 1, instead of the display transform's output:
  // what a scene-linear EXR stores (`render -o out.exr`).
  bool linear = false;
  // Adaptive sampling: a tile stops before `samples` (then a maximum) once every pixel's noise,
  // the standard error of its mean luminance relative to the mean plus kNoiseFloor, is below
  // this (gl/tile_noise.h), checked after each pass from the `min_samples`-th on; 0 = every tile
  // takes `samples`. Needs the glsl target's mode 0, which writes the squared sample beside it.
  double noise = 0.0;
  int min_samples = 8;  // at least 2: a variance needs two samples
  // Also draws the glsl target's AOV mode (4) for every sample, with its jitter, into three
  // more targets: RenderJob::aovs() (fx/render_passes.h). About doubles the camera-ray work.
  bool aovs = false;
  // The display transform's own program (target `display` of the same graph, baked as the scene
  // is) resolves each tile instead of the scene's program in mode 1. llvmpipe compiles a program
  // again for each draw state, so a resolve with the scene's program cost a second compile of the
  // whole march, and its draw ran a masked pass of it; the display program costs neither. Empty:
  // the scene's program resolves.
  GeneratedShader display;
};

// Added to a pixel's mean luminance before dividing its standard error by it, so that near-black
// pixels (where a relative error is invisible) do not hold a tile: 1% of white.
inline constexpr double kNoiseFloor = 0.01;

// The samples one tile of a finished render took (adaptive sampling), in image coordinates:
// x, y of its top-left corner, row 0 at the top.
struct TileSamples {
  int x = 0, y = 0, width = 0, height = 0;
  int samples = 0;
};

inline constexpr int kDefaultTileSize = 256;
inline constexpr int kMinDrawSide = 8;  // pieces never shrink below this many pixels a side
// The largest picture render() accepts: 2^28 pixels (16384 x 16384), 4 GiB of float RGBA in
// memory. Tiles let it exceed the GPU's texture limit; host memory is what bounds it.
inline constexpr long long kMaxImagePixels = 1ll << 28;

// Sub-pixel offset of sample `index`, each component in [-0.5, 0.5). Sample 0 is (0, 0), the
// pixel centre, so one sample is the plain image; later ones follow the R2 low-discrepancy
// sequence, so any prefix covers the pixel evenly and renders are reproducible.
std::array<double, 2> sample_jitter(int index);

class RenderJob;

// A program compiled and linked with another GL context current, one that shares objects with
// the renderer's (a worker thread's: the viewer's baked program, editor/viewer/program_specialiser.h),
// so the thread that draws never waits for the driver. It is also drawn once there (a 1x1 sample
// and a resolve), because some drivers (llvmpipe) compile the machine code at the first draw.
class PreparedProgram {
 public:
  PreparedProgram();
  ~PreparedProgram();
  PreparedProgram(PreparedProgram&&) noexcept;
  PreparedProgram& operator=(PreparedProgram&&) noexcept;
  explicit operator bool() const;

 private:
  friend class Renderer;
  friend PreparedProgram prepare_program(const GeneratedShader& shader);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Call with a GL 4.5 core context current that shares objects with the renderer's; waits for
// the driver (glFinish). Throws ShaderBuildError.
PreparedProgram prepare_program(const GeneratedShader& shader);

// Programs a renderer keeps compiled; the least recently used beyond this are deleted. The
// viewer's share: its uniform program, baked and drag programs, and up to 6 warm drag programs
// (editor/model/bake_schedule.h).
inline constexpr size_t kMaxCachedPrograms = 16;

// A rectangle of a render target as fractions of its size, GL's way up (y = 0 at the bottom).
struct ImageFrame {
  double x = 0.0, y = 0.0, width = 1.0, height = 1.0;
  bool operator==(const ImageFrame&) const = default;
};

class Renderer {
 public:
  Renderer();  // a GL 4.5 core context must be current
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Makes `shader` the one drawn, compiling it unless the cache holds its hash. Resets every
  // parameter to the shader's table (ParamSlot::value). Throws ShaderBuildError.
  void set_shader(const GeneratedShader& shader);
  // The same with a program prepared on a shared context (prepare_program): nothing compiles
  // here. Params reset to the shader's table; the progressive accumulation goes on.
  void set_shader(const GeneratedShader& shader, PreparedProgram prepared);
  bool has_shader() const;
  // The code nodes of the current program whose loop guard fired (fx/code_node.h, kCodeLoopCap)
  // in its draws since it was compiled or cleared: what `render` and the viewer report. Waits
  // for the GPU where the program has guards (its graph's code nodes loop); free otherwise.
  std::vector<LoopGuardHit> loop_guard_hits() const;
  void clear_loop_guards();
  // Puts a program prepared on a shared context into the cache without drawing it: a later
  // set_shader of the same shader compiles nothing (the viewer's warm drag programs).
  void keep_program(const GeneratedShader& shader, PreparedProgram prepared);
  // The cache never lets the program of this hash go (the viewer's uniform program); one at a time.
  void pin_program(std::uint64_t hash);
  // Sets a parameter without recompiling. Returns false when the shader has no such parameter;
  // throws std::invalid_argument when the number of components is wrong for its type.
  bool set_param(std::string_view uniform, const std::vector<double>& value);

  // A complete picture: a RenderJob stepped to the end. Throws GlError on driver failures that
  // recovery could not get past.
  Image render(const RenderSettings& settings);

  // The progressive path (the viewer): accumulate into a width x height target one pass at a
  // time and show the running mean after each. begin_accumulation() is cheap when the size is
  // unchanged (it only clears), so call it whenever the camera or a parameter moves. `frame` is
  // where the camera's image lies in the target: the viewer puts the render's frame on the part
  // of the window its panels leave, and what lies outside it is the view beyond the frame.
  void begin_accumulation(int width, int height, double time = 0.0, const ImageFrame& frame = {});
  void add_sample();  // finishes the pass in progress (a whole pass if none is), untimed
  // Draws pieces of passes until about `budget_seconds` are spent or `max_samples` passes are
  // complete; each draw is timed and its piece sized to take at most `draw_budget` seconds. A
  // pass may end in a later call: the target's alpha counts samples per pixel, so a resolve in
  // between is still each pixel's own mean. Returns the seconds spent.
  double advance_accumulation(double budget_seconds, double draw_budget, int max_samples);
  int accumulated_samples() const;  // complete passes
  double pass_fraction() const;     // of the pass in progress, 0 when none is
  const DrawStats& accumulation_stats() const;
  // The program the progressive path resolves with: the same graph generated for
  // Target::Display (the display transform alone). Without one, the shader's own mode 1
  // resolves, which on a CPU rasteriser also pays a masked pass of the whole march. Its params
  // start at its table's values; set_param writes them in both programs from then on. An empty
  // shader (no source) goes back to mode 1. Throws ShaderBuildError.
  void set_display_shader(const GeneratedShader& display);
  // Draws the display image into the currently bound draw framebuffer, scaled to the current
  // viewport (so a smaller target can be shown full size while the camera moves).
  void resolve_to_bound_framebuffer();
  // The last resolved picture again, without resolving (the mean has not moved enough to matter).
  void show_to_bound_framebuffer();

  // After a failed draw (a GL error, a lost context) the renderer rebuilds its GL objects
  // (program recompiled from the GeneratedShader, params, targets) and redraws from the last
  // finished tile. With a reset function set, it first calls it to make a fresh context current
  // (objects of the old one are abandoned, not deleted); without, it rebuilds in the current one.
  void set_context_reset(std::function<void()> reset);

  // Programs compiled so far (the cache is keyed by GeneratedShader::hash).
  size_t cached_programs() const;
  long long compiled_programs() const;         // programs this renderer compiled itself (not prepared ones)
  bool has_program(std::uint64_t hash) const;  // set_shader of a shader with this hash compiles nothing
  std::string gl_renderer() const;             // GL_RENDERER

 private:
  friend class RenderJob;
  struct State;
  std::unique_ptr<State> state_;
};

// A render that can be advanced a little at a time (the viewer's F12 between UI frames), cancelled,
// checkpointed and resumed. It keeps the shader and param values the renderer had when it was
// made, so edits between steps do not reach the picture, and leaves the renderer's progressive
// target and current params as they were after each step.
class RenderJob {
 public:
  // Throws std::invalid_argument for bad settings, std::logic_error without a shader.
  RenderJob(Renderer& renderer, RenderSettings settings);
  ~RenderJob();
  RenderJob(const RenderJob&) = delete;
  RenderJob& operator=(const RenderJob&) = delete;

  // Draws until about `budget_seconds` are spent (at least one draw); returns done().
  // Throws GlError when a tile keeps failing after recovery.
  bool step(double budget_seconds);
  bool done() const;
  void cancel();
  bool cancelled() const;
  RenderProgress progress() const;
  const DrawStats& stats() const;
  // The tiles this job finished, in drawing order, with the samples each took.
  const std::vector<TileSamples>& tile_samples() const;
  const Image& image() const;  // finished tiles; the rest black until drawn
  Image take_image();
  // With RenderSettings::aovs, the passes of the finished tiles (fx/render_passes.h); else empty.
  const AovImage& aovs() const;
  AovImage take_aovs();

  // Everything that decides the pixels (shader source, param values, size, samples, time).
  std::uint64_t key() const;
  RenderCheckpoint checkpoint() const;
  // Continues from `checkpoint`: its finished tiles are kept, its pending ones drawn. Throws
  // std::invalid_argument when it came from another shader or other settings.
  void resume(const RenderCheckpoint& checkpoint);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fx
