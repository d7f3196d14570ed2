// SPDX-License-Identifier: MIT
// The cone pre-pass (multi-resolution first hit) in the CLI renderer: for each scene in
// bench/scenes/ (render defaults), the baked glsl target drawn by fx::Renderer (tiled, as
// `fxplorer render` draws, the probed bound included) with RenderSettings::cone_prepass on and off, interleaved frame
// by frame in one process. Prints per scene the median ms of each, on / off, how far the two pictures differ, and the
// shader's own counts (fx/render_stats.h) with the pre-pass on. bench_scenes cannot show it: its Shadertoy host draws
// one pass. Results: docs/PERFORMANCE.md.
// --viewer times the viewer's progressive path instead (one full sample after a restart, as a
// still frame or each frame of an orbit draws it: the cones over the whole picture, then the
// sample), the glsl-baked program with the render node's cone_prepass on and off, and the
// resolve of that picture by the scene's program (mode 1) and by the display program
// (Renderer::set_display_shader, what the viewer resolves with).
//
//   build/release/bench/bench_cone [--frames N] [--size WxH] [--scene NAME] [--viewer]
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_util.h"
#include "fx/bound_probe.h"
#include "fx/codegen.h"
#include "fx/gl_context.h"
#include "fx/graph_io.h"
#include "fx/node_library.h"
#include "fx/render_stats.h"
#include "fx/renderer.h"

namespace fs = std::filesystem;

using fx::bench::cpu_ms;

namespace {

// The viewer's progressive path: medians of wall and CPU ms of one full sample after a restart,
// the program with the pre-pass and the one without interleaved frame by frame.
// Median ms of a resolve of the progressive picture into an RGBA8 framebuffer (the window),
// waited for.
double time_resolves(fx::Renderer& renderer, int width, int height, int count) {
  GLuint texture = 0, framebuffer = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &texture);
  glTextureStorage2D(texture, 1, GL_RGBA8, width, height);
  glCreateFramebuffers(1, &framebuffer);
  glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, texture, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  std::vector<double> ms;
  for (int i = -1; i < count; ++i) {  // -1: the first draw in this state compiles
    const auto start = std::chrono::steady_clock::now();
    renderer.resolve_to_bound_framebuffer();
    glFinish();
    if (i >= 0)
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteTextures(1, &texture);
  return fx::bench::median(ms);
}

void time_viewer(fx::Renderer& renderer, const fx::Graph& graph, const fx::NodeLibrary& library, int frames, int width,
                 int height, double out[6]) {
  fx::Graph plain = graph;
  plain.find(plain.output)->params["cone_prepass"] = std::string("off");
  const fx::GeneratedShader with = fx::generate_shader(graph, library, {fx::Target::GlslBaked, false});
  const fx::GeneratedShader without = fx::generate_shader(plain, library, {fx::Target::GlslBaked, false});
  std::vector<double> ms[2], cpu[2];
  for (int f = -1; f < frames; ++f)  // frame -1: compile and first draw
    for (int k = 0; k < 2; ++k) {
      renderer.set_shader(k == 0 ? with : without);
      renderer.begin_accumulation(width, height);
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = cpu_ms();
      renderer.advance_accumulation(1e9, 10.0, 1);  // a draw budget waits for every draw
      if (f < 0) continue;
      cpu[k].push_back(cpu_ms() - cpu_start);
      ms[k].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
  for (int k = 0; k < 2; ++k) {
    out[k] = fx::bench::median(ms[k]);
    out[2 + k] = fx::bench::median(cpu[k]);
  }
  // The last picture (without the pre-pass) resolved both ways.
  out[4] = time_resolves(renderer, width, height, frames);
  renderer.set_display_shader(fx::generate_shader(graph, library, {fx::Target::Display, false}));
  out[5] = time_resolves(renderer, width, height, frames);
  renderer.set_display_shader({});
}

}  // namespace

int main(int argc, char** argv) {
  fx::bench::SceneOptions o;
  bool viewer = false;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--viewer") viewer = true;
    else if (!fx::bench::scene_option(argc, argv, i, o)) {
      std::fprintf(stderr, "usage: %s [--frames N] [--size WxH] [--scene NAME] [--viewer]\n", argv[0]);
      return 2;
    }
  const int frames = o.frames, width = o.width, height = o.height;
  const std::string only = o.only;
  const fs::path dir = fs::path(FX_SOURCE_DIR) / "bench" / "scenes";
  const fx::NodeLibrary library = fx::NodeLibrary::builtin();
  fx::HeadlessGlContext context;
  fx::Renderer renderer;
  std::printf("GL_RENDERER: %s\n%dx%d, 1 sample, %s, %d interleaved frames each\n\n", renderer.gl_renderer().c_str(),
              width, height, viewer ? "the viewer's progressive path" : "fx::Renderer tiles", frames);
  const std::vector<std::string> names = fx::bench::scene_names(dir);
  std::printf("%-18s %9s %9s %7s %9s %9s %7s %10s %9s %10s  %s\n", "scene", "cone ms", "plain ms", "ratio", "cone cpu",
              "plain cpu", "ratio", "differ>2", "max diff", "hit agree", "counts with the pre-pass");
  double log_sum = 0.0, cpu_log_sum = 0.0;
  int count = 0;
  for (const std::string& name : names) {
    if (!only.empty() && name != only) continue;
    fx::Graph graph = fx::load_graph_file(dir / (name + ".json"), library);
    if (viewer) {  // the viewer's programs have no probed bound
      double t[6];
      time_viewer(renderer, graph, library, frames, width, height, t);
      log_sum += std::log(t[0] / t[1]);
      cpu_log_sum += std::log(t[2] / t[3]);
      ++count;
      std::printf("%-18s %9.1f %9.1f %7.3f %9.1f %9.1f %7.3f  resolve ms: scene program %.1f, display program %.1f\n",
                  name.c_str(), t[0], t[1], t[0] / t[1], t[2], t[3], t[2] / t[3], t[4], t[5]);
      continue;
    }
    fx::apply_probed_bound(graph, library);  // as `fxplorer render` bakes it (fx/bound_probe.h)
    renderer.set_shader(fx::generate_shader(graph, library, {fx::Target::Glsl, true}));
    fx::RenderSettings on;
    on.width = width;
    on.height = height;
    fx::RenderSettings off = on;
    off.cone_prepass = false;
    const fx::Image a = renderer.render(on), b = renderer.render(off);  // warm-up and pictures
    std::vector<double> ms_on, ms_off, cpu_on, cpu_off;
    for (int f = 0; f < frames; ++f)
      for (bool cone : {true, false}) {
        const auto start = std::chrono::steady_clock::now();
        const double cpu_start = cpu_ms();
        renderer.render(cone ? on : off);
        (cone ? cpu_on : cpu_off).push_back(cpu_ms() - cpu_start);
        (cone ? ms_on : ms_off)
            .push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      }
    size_t differ = 0;
    float worst = 0.0f;
    for (size_t p = 0; p < a.rgba.size(); p += 4) {
      float d = 0.0f;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a.rgba[p + k] - b.rgba[p + k]) * 255.0f);
      differ += d > 2.0f;
      worst = std::max(worst, d);
    }
    // Hit masks (debug "hit"): where the two marches disagree about hitting the surface.
    fx::Graph masked = graph;
    masked.find(masked.output)->params["debug"] = std::string("hit");
    renderer.set_shader(fx::generate_shader(masked, library, {fx::Target::Glsl, true}));
    const fx::Image mask_on = renderer.render(on), mask_off = renderer.render(off);
    size_t agree = 0;
    for (size_t p = 0; p < mask_on.rgba.size(); p += 4) agree += (mask_on.rgba[p] > 0.5f) == (mask_off.rgba[p] > 0.5f);
    renderer.set_shader(fx::generate_shader(graph, library, {fx::Target::Glsl, true}));
    fx::RenderSettings counting = on;
    counting.stats = true;
    const fx::RenderStats stats = fx::summarise_stats(renderer.render(counting));
    const double ratio = fx::bench::median(ms_on) / fx::bench::median(ms_off);
    const double cpu_ratio = fx::bench::median(cpu_on) / fx::bench::median(cpu_off);
    log_sum += std::log(ratio);
    cpu_log_sum += std::log(cpu_ratio);
    ++count;
    std::printf("%-18s %9.1f %9.1f %7.3f %9.1f %9.1f %7.3f %9.2f%% %9.0f %9.3f%%  %s\n", name.c_str(),
                fx::bench::median(ms_on), fx::bench::median(ms_off), ratio, fx::bench::median(cpu_on),
                fx::bench::median(cpu_off), cpu_ratio, 100.0 * double(differ) / double(a.rgba.size() / 4), worst,
                100.0 * double(agree) / double(mask_on.rgba.size() / 4), fx::stats_line(stats).c_str());
  }
  if (count > 0)
    std::printf("\ngeometric mean cone / plain: wall %.3f, cpu %.3f (%d scenes)\n", std::exp(log_sum / count),
                std::exp(cpu_log_sum / count), count);
  return 0;
}
