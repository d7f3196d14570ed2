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
struct RenderProgress {
  int tile = 0;          // tiles finished
  int tiles = 0;
  long long passes_done = 0;
  long long passes_total = 0;
  double seconds = 0.0;  // since render() started
};

struct RenderSettings {
  int width = 640;
  int height = 360;
  int samples = 1;     // jittered passes averaged per pixel; 1 = the raw, unjittered image
  int tile_size = 0;   // side of the square tiles drawn; 0 = kDefaultTileSize
  double time = 0.0;   // seconds, for animated params (fx_time)
  // Called after every pass; keep it cheap (throttle printing on the caller's side).
  std::function<void(const RenderProgress&)> progress;
};

inline constexpr int kDefaultTileSize = 256;
// The largest picture render() accepts: 2^28 pixels (16384 x 16384), 4 GiB of float RGBA in
// memory. Tiles let it exceed the GPU's texture limit; host memory is what bounds it.
inline constexpr long long kMaxImagePixels = 1ll << 28;

// Sub-pixel offset of sample `index`, each component in [-0.5, 0.5). Sample 0 is (0, 0), the
// pixel centre, so one sample is the plain image; later ones follow the R2 low-discrepancy
// sequence, so any prefix covers the pixel evenly and renders are reproducible.
std::array<double, 2> sample_jitter(int index);

class Renderer {
 public:
  Renderer();  // a GL 4.5 core context must be current
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Makes `shader` the one drawn, compiling it unless the cache holds its hash. Resets every
  // parameter to the shader's table (ParamSlot::value). Throws ShaderBuildError.
  void set_shader(const GeneratedShader& shader);
  bool has_shader() const;
  // Sets a parameter without recompiling. Returns false when the shader has no such parameter;
  // throws std::invalid_argument when the number of components is wrong for its type.
  bool set_param(std::string_view uniform, const std::vector<double>& value);

  // A complete picture: tiles x samples passes. Throws GlError on driver failures.
  Image render(const RenderSettings& settings);

  // The progressive path (the viewer): accumulate into a width x height target one pass at a
  // time and show the running mean after each. begin_accumulation() is cheap when the size is
  // unchanged (it only clears), so call it whenever the camera or a parameter moves.
  void begin_accumulation(int width, int height, double time = 0.0);
  void add_sample();  // one pass over the whole target, drawn tile by tile
  int accumulated_samples() const;
  // Draws the display image into the currently bound draw framebuffer, scaled to the current
  // viewport (so a smaller target can be shown full size while the camera moves).
  void resolve_to_bound_framebuffer();

  // Programs compiled so far (the cache is keyed by GeneratedShader::hash).
  size_t cached_programs() const;
  std::string gl_renderer() const;  // GL_RENDERER

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fx
