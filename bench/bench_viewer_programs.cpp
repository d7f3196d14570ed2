// The viewer's programs of one graph (issue 12): the uniform one (target glsl-live: every param a
// uniform but enums, what a drag edits), the plain glsl target (enums uniforms too, what the
// viewer drew before) and the baked one (target glsl-baked: params constants but the camera and
// animated ones, what the viewer swaps in once the graph is still). Draws the same frames with
// each, interleaved frame by frame in one process, at the viewer's size, and prints the median
// frame time of each and the ratios to the baked one. (What a bake costs to compile is in the
// viewer's test-mode log: "program: baked (glslang .. ms, compile .. ms on the worker ...)".)
// Results: docs/PERFORMANCE.md.
//
//   build/release/bench/bench_viewer_programs [--frames N] [--size WxH] [graph.json ...]
//
// A plain main (not Google Benchmark): both programs must be timed in the same run and
// interleaved, so that load from other processes hits them alike.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_util.h"
#include "fx/codegen.h"
#include "fx/gl_context.h"
#include "fx/graph_io.h"
#include "fx/node_library.h"
#include "fx/renderer.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Variant {
  const char* label;
  fx::GeneratedShader shader;
  std::vector<double> frames;
};

// One full sample at the accumulation size, waited for (a draw budget makes every draw wait).
double draw_frame(fx::Renderer& r, int w, int h) {
  r.begin_accumulation(w, h);
  const auto t0 = Clock::now();
  r.advance_accumulation(1e9, 10.0, 1);
  return since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 15, width = 960, height = 540;
  std::vector<std::filesystem::path> graphs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames") frames = std::stoi(fx::bench::next_arg(argc, argv, i));
    else if (a == "--size") {
      const std::string s = fx::bench::next_arg(argc, argv, i);
      if (std::sscanf(s.c_str(), "%dx%d", &width, &height) != 2) return std::fprintf(stderr, "--size WxH\n"), 2;
    } else graphs.emplace_back(a);
  }
  if (graphs.empty())
    for (const char* g : {"graphs/examples/mandelbulb.json", "graphs/composed/mandelbox-from-folds.json"})
      graphs.emplace_back(std::filesystem::path(FX_SOURCE_DIR) / g);

  fx::HeadlessGlContext context;
  const fx::NodeLibrary library = fx::NodeLibrary::builtin();
  std::printf("%dx%d, %d frames each, interleaved; %s\n\n", width, height, frames, context.renderer().c_str());
  std::printf("| graph | glsl ms | glsl-live ms | glsl-baked ms | glsl / baked | live / baked |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const auto& path : graphs) {
    const fx::Graph graph = fx::load_graph_file(path, library);
    Variant variants[3] = {{"glsl", fx::generate_shader(graph, library, {fx::Target::Glsl, false})},
                           {"live", fx::generate_shader(graph, library, {fx::Target::GlslLive, false})},
                           {"baked", fx::generate_shader(graph, library, {fx::Target::GlslBaked, false})}};
    fx::Renderer renderer;
    for (Variant& v : variants) {  // compiled, and drawn once (llvmpipe compiles at a first draw)
      renderer.set_shader(v.shader);
      draw_frame(renderer, width, height);
    }
    for (int f = 0; f < frames; ++f)
      for (Variant& v : variants) {
        renderer.set_shader(v.shader);  // cached: no compile
        v.frames.push_back(draw_frame(renderer, width, height));
      }
    const double g = fx::bench::median(variants[0].frames), u = fx::bench::median(variants[1].frames),
                 b = fx::bench::median(variants[2].frames);
    std::printf("| %s | %.1f | %.1f | %.1f | %.2f | %.2f |\n",
                std::filesystem::relative(path, FX_SOURCE_DIR).string().c_str(), g * 1e3, u * 1e3, b * 1e3, g / b,
                u / b);
  }
  return 0;
}
