// SPDX-License-Identifier: MIT
// Render defaults vs a hand-written shader (issue 12). For each scene in bench/scenes/ (graphs
// whose render nodes are left at their defaults: only the camera is set), the graph is exported
// for the Shadertoy target (params baked) and the hand-written seed-style shader of the same
// scene (bench/scenes/handwritten/: common.glsl + <scene>.glsl + main.glsl) is taken as it is; both are
// wrapped the way Shadertoy wraps a mainImage body (fx::wrap_shadertoy, GLSL ES 3.00) and drawn
// by the small Shadertoy-style host below, interleaved frame by frame in one process so machine
// load hits them alike. Prints per scene the median ms, generated / hand-written, the hit-mask
// agreement (share of pixels where both hit or both miss) and the geometric mean of the ratios
// (of wall time, and of process CPU time, which the machine's other load disturbs less).
// Results and the command: docs/PERFORMANCE.md.
//
//   build/release/bench/bench_scenes [--frames N] [--size WxH] [--scene NAME] [--images DIR]
//                                    [--no-probe-bound | --compare-probe] [--compare-unroll]
//                                    [--loop NODE_TYPE.PARAM]... [--no-loop NODE_TYPE.PARAM]...
//
// The generated side is what `fxplorer compile --target shadertoy` writes: where no node declares
// a bound, the probed one (fx::apply_probed_bound, fx/bound_probe.h). --no-probe-bound leaves
// it out; --compare-probe times a third shader, the export without it, interleaved with the
// other two, and prints generated / unprobed.
//
// --compare-unroll times one more shader, the export with its loop counts plain constants
// (CodegenOptions::opaque_loops off: what the bake wrote before round 5), and prints generated /
// unrolled, whether the two pictures are the same and what each took to compile (program + the
// first draw, where llvmpipe compiles; run with MESA_SHADER_CACHE_DISABLE=true). --loop and
// --no-loop mark or unmark a param as a loop count ("loop": true) in this run's copy of the node
// library, to measure a node before its file is marked (docs/PERFORMANCE.md, round 5).
//
// A plain main (not Google Benchmark), for the same reason as bench_raymarch.
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_util.h"
#include "fx/bound_probe.h"
#include "fx/codegen.h"
#include "fx/gl_context.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/image.h"
#include "fx/image_io.h"
#include "fx/node_library.h"

namespace fs = std::filesystem;

namespace {

using fx::bench::median;
using fx::bench::read_text;

GLuint compile(GLenum stage, const std::string& source, const std::string& what) {
  GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(what + ": " + log);
  }
  return shader;
}

// A Shadertoy-style host: one full-screen triangle into an RGBA8 target of the frame's size,
// mainImage called per pixel at the pixel centre with iResolution, iTime, iFrame, iMouse set.
class ShadertoyHost {
 public:
  ShadertoyHost(int width, int height) : width_(width), height_(height) {
    glGenFramebuffers(1, &fbo_);
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    glGenVertexArrays(1, &vao_);
    vertex_ = compile(GL_VERTEX_SHADER,
                      "#version 300 es\n"
                      "void main() {\n"
                      "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
                      "  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);\n"
                      "}\n",
                      "vertex shader");
  }

  GLuint program(const std::string& body, const std::string& what) {
    GLuint fragment = compile(GL_FRAGMENT_SHADER, fx::wrap_shadertoy(body), what);
    GLuint program = glCreateProgram();
    glAttachShader(program, vertex_);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    glDeleteShader(fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error(what + ": link failed");
    return program;
  }

  // Draws one frame and reads it back (so the draw is finished when this returns).
  std::vector<unsigned char> draw(GLuint program) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
    glUseProgram(program);
    glUniform3f(glGetUniformLocation(program, "iResolution"), float(width_), float(height_), 1.0f);
    glUniform1f(glGetUniformLocation(program, "iTime"), 0.0f);
    glUniform1i(glGetUniformLocation(program, "iFrame"), 0);
    glUniform4f(glGetUniformLocation(program, "iMouse"), 0.0f, 0.0f, 0.0f, 0.0f);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<unsigned char> pixels(size_t(width_) * height_ * 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
  }

 private:
  int width_, height_;
  GLuint fbo_ = 0, texture_ = 0, vao_ = 0, vertex_ = 0;
};

struct Side {
  GLuint program = 0, mask_program = 0;
  std::vector<double> ms, cpu;  // wall and process CPU time per frame
  std::vector<unsigned char> image, mask;
  double compile_ms = 0.0;  // the programs built and the first draw (llvmpipe compiles there)
};

struct Scene {
  std::string name;
  Side hand, gen, unprobed;  // unprobed: the export without the probed bound (--compare-probe)
  Side unrolled;             // the export with plain constant loop counts (--compare-unroll)
  std::string bound;         // where the generated side's bound came from (ProbedBound::line)
};

void write_png(const std::vector<unsigned char>& rgba, int w, int h, const fs::path& path) {
  fx::Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 4; ++k) image.pixel(x, h - 1 - y)[k] = rgba[(size_t(y) * w + x) * 4 + k] / 255.0f;
  fx::write_image(image, path, fx::ImageFormat::Png);
}

// --loop / --no-loop: "mandelbox.iterations" marked (or unmarked) as a loop count in `library`.
void mark_loop(fx::NodeLibrary& library, const std::string& key, bool loop) {
  const size_t dot = key.find('.');
  const fx::NodeDef* def = dot == std::string::npos ? nullptr : library.find(key.substr(0, dot));
  const fx::ParamDef* param = def ? def->find_param(key.substr(dot + 1)) : nullptr;
  if (!param || param->type != fx::ParamType::Int) {
    std::fprintf(stderr, "--loop / --no-loop: %s is no int param of a node type\n", key.c_str());
    std::exit(2);
  }
  fx::NodeDef copy = *def;
  for (fx::ParamDef& p : copy.params)
    if (p.name == param->name) p.loop = loop;
  library.add(std::move(copy));
}

}  // namespace

int main(int argc, char** argv) {
  fx::bench::SceneOptions o;
  std::string images_dir;
  bool probe = true, compare = false, compare_unroll = false;
  std::vector<std::pair<std::string, bool>> loop_marks;
  for (int i = 1; i < argc; ++i) {
    if (fx::bench::scene_option(argc, argv, i, o)) continue;
    if (std::string(argv[i]) == "--images") images_dir = fx::bench::next_arg(argc, argv, i);
    else if (std::string(argv[i]) == "--no-probe-bound") probe = false;
    else if (std::string(argv[i]) == "--compare-probe") compare = true;
    else if (std::string(argv[i]) == "--compare-unroll") compare_unroll = true;
    else if (std::string(argv[i]) == "--loop") loop_marks.emplace_back(fx::bench::next_arg(argc, argv, i), true);
    else if (std::string(argv[i]) == "--no-loop") loop_marks.emplace_back(fx::bench::next_arg(argc, argv, i), false);
    else {
      std::fprintf(stderr,
                   "usage: %s [--frames N] [--size WxH] [--scene NAME] [--images DIR] [--no-probe-bound | "
                   "--compare-probe] [--compare-unroll] [--loop|--no-loop NODE_TYPE.PARAM]...\n",
                   argv[0]);
      return 2;
    }
  }

  const int frames = o.frames, width = o.width, height = o.height;
  const std::string only = o.only;
  const fs::path root = FX_SOURCE_DIR;
  const fs::path dir = root / "bench" / "scenes";
  fx::NodeLibrary library = fx::NodeLibrary::builtin();
  for (const auto& [key, loop] : loop_marks) mark_loop(library, key, loop);
  fx::HeadlessGlContext context;
  std::printf("GL_RENDERER: %s\n", context.renderer().c_str());
  std::printf("%dx%d, Shadertoy wrapper, %d interleaved frames per shader after a warm-up\n\n", width, height, frames);
  ShadertoyHost host(width, height);

  const std::vector<std::string> names = fx::bench::scene_names(dir);
  std::vector<Scene> scenes;
  for (const std::string& name : names) {
    if (!only.empty() && name != only) continue;
    Scene scene;
    scene.name = name;
    const std::string hand = read_text(dir / "handwritten" / "common.glsl") + "\n" +
                             read_text(dir / "handwritten" / (name + ".glsl")) + "\n" +
                             read_text(dir / "handwritten" / "main.glsl");
    scene.hand.program = host.program(hand, name + " (hand-written)");
    scene.hand.mask_program = host.program("#define HW_HITMASK 1\n" + hand, name + " (hand-written mask)");
    const fx::Graph file = fx::load_graph_file(dir / (name + ".json"), library);
    const auto programs = [&](fx::Graph graph, Side& side, const std::string& what, bool opaque_loops = true) {
      fx::CodegenOptions options{fx::Target::Shadertoy, true};
      options.opaque_loops = opaque_loops;
      const auto start = std::chrono::steady_clock::now();
      side.program = host.program(fx::generate_shader(graph, library, options).source, what);
      side.compile_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      graph.find(graph.output)->params["debug"] = std::string("hit");
      side.mask_program = host.program(fx::generate_shader(graph, library, options).source, what + " mask");
    };
    fx::Graph baked = file;
    scene.bound = fx::apply_probed_bound(baked, library, probe).line();
    programs(baked, scene.gen, name + " (generated)");
    if (compare) programs(file, scene.unprobed, name + " (generated, no probe)");
    if (compare_unroll) programs(baked, scene.unrolled, name + " (generated, loop counts constants)", false);
    scenes.push_back(std::move(scene));
  }
  // Warm-up (the driver compiles lazily), pictures and hit masks.
  const auto sides = [compare, compare_unroll](Scene& s) {
    std::vector<Side*> v{&s.hand, &s.gen};
    if (compare) v.push_back(&s.unprobed);
    if (compare_unroll) v.push_back(&s.unrolled);
    return v;
  };
  for (Scene& s : scenes)
    for (Side* side : sides(s)) {
      const auto start = std::chrono::steady_clock::now();
      side->image = host.draw(side->program);
      side->compile_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      side->mask = host.draw(side->mask_program);
    }
  for (int f = 0; f < frames; ++f)
    for (Scene& s : scenes)
      for (Side* side : sides(s)) {
        const auto start = std::chrono::steady_clock::now();
        const double cpu_start = fx::bench::cpu_ms();
        host.draw(side->program);
        side->cpu.push_back(fx::bench::cpu_ms() - cpu_start);
        side->ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      }

  std::printf("%-18s %10s %10s %8s %9s %10s %8s %8s %8s\n", "scene", "hand ms", "gen ms", "ratio", "cpu ratio",
              "hit agree", "hits hw", "hits gen", "col diff");
  double log_sum = 0.0, cpu_log_sum = 0.0, worst = 0.0, worst_agree = 100.0;
  double probe_log_sum = 0.0, probe_cpu_log_sum = 0.0, unroll_log_sum = 0.0, unroll_cpu_log_sum = 0.0;
  const size_t n = size_t(width) * height;
  for (const Scene& s : scenes) {
    size_t agree = 0, hits_hand = 0, hits_gen = 0;
    double diff = 0.0;
    for (size_t p = 0; p < n; ++p) {
      const bool a = s.hand.mask[p * 4] > 127, b = s.gen.mask[p * 4] > 127;
      agree += a == b;
      hits_hand += a;
      hits_gen += b;
      for (int k = 0; k < 3; ++k) diff += std::abs(int(s.hand.image[p * 4 + k]) - int(s.gen.image[p * 4 + k]));
    }
    const double hand_ms = median(s.hand.ms), gen_ms = median(s.gen.ms), ratio = gen_ms / hand_ms;
    const double cpu_ratio = median(s.gen.cpu) / median(s.hand.cpu);
    const double agree_pct = 100.0 * double(agree) / double(n);
    log_sum += std::log(ratio);
    cpu_log_sum += std::log(cpu_ratio);
    worst = std::max(worst, ratio);
    worst_agree = std::min(worst_agree, agree_pct);
    std::printf("%-18s %10.1f %10.1f %8.3f %9.3f %9.2f%% %7.1f%% %7.1f%% %8.2f\n", s.name.c_str(), hand_ms, gen_ms,
                ratio, cpu_ratio, agree_pct, 100.0 * double(hits_hand) / double(n),
                100.0 * double(hits_gen) / double(n), diff / double(3 * n));
    std::printf("%-18s %s\n", "", s.bound.c_str());
    if (compare) {
      size_t same = 0;
      for (size_t p = 0; p < n; ++p) same += (s.gen.mask[p * 4] > 127) == (s.unprobed.mask[p * 4] > 127);
      const double probe_ratio = gen_ms / median(s.unprobed.ms);
      const double probe_cpu = median(s.gen.cpu) / median(s.unprobed.cpu);
      probe_log_sum += std::log(probe_ratio);
      probe_cpu_log_sum += std::log(probe_cpu);
      std::printf("%-18s unprobed %.1f ms: gen / unprobed %.3f (cpu %.3f), hit masks agree %.2f%%\n", "",
                  median(s.unprobed.ms), probe_ratio, probe_cpu, 100.0 * double(same) / double(n));
    }
    if (compare_unroll) {
      size_t differ = 0;
      for (size_t p = 0; p < n * 4; ++p) differ += s.gen.image[p] != s.unrolled.image[p];
      const double ratio_u = gen_ms / median(s.unrolled.ms), cpu_u = median(s.gen.cpu) / median(s.unrolled.cpu);
      unroll_log_sum += std::log(ratio_u);
      unroll_cpu_log_sum += std::log(cpu_u);
      std::printf(
          "%-18s unrolled %.1f ms: gen / unrolled %.3f (cpu %.3f), %zu channel values differ; "
          "compile + first draw ms: gen %.0f, unrolled %.0f\n",
          "", median(s.unrolled.ms), ratio_u, cpu_u, differ, s.gen.compile_ms, s.unrolled.compile_ms);
    }
    if (!images_dir.empty()) {
      fs::create_directories(images_dir);
      write_png(s.hand.image, width, height, fs::path(images_dir) / (s.name + "_hand.png"));
      write_png(s.gen.image, width, height, fs::path(images_dir) / (s.name + "_generated.png"));
    }
  }
  if (!scenes.empty())
    std::printf("\ngeometric mean ratio %.3f (cpu %.3f), worst %.3f, least hit agreement %.2f%% (%zu scenes)\n",
                std::exp(log_sum / double(scenes.size())), std::exp(cpu_log_sum / double(scenes.size())), worst,
                worst_agree, scenes.size());
  if (compare && !scenes.empty())
    std::printf("geometric mean gen / unprobed %.3f (cpu %.3f)\n", std::exp(probe_log_sum / double(scenes.size())),
                std::exp(probe_cpu_log_sum / double(scenes.size())));
  if (compare_unroll && !scenes.empty())
    std::printf("geometric mean gen / unrolled %.3f (cpu %.3f)\n", std::exp(unroll_log_sum / double(scenes.size())),
                std::exp(unroll_cpu_log_sum / double(scenes.size())));
  return 0;
}
