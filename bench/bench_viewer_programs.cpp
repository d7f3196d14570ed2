// SPDX-License-Identifier: MIT
// The viewer's programs of one graph (issue 12): the uniform one (target glsl-live: every param a
// uniform but enums and those at a fast value, what an edit draws first), the general uniform
// one (glsl-live with CodegenOptions::fast_values off: what the viewer draws once an edit has
// moved a param off its fast value), the plain glsl target (enums uniforms too, what the
// viewer drew before) and the baked one (target glsl-baked: params constants but the camera and
// animated ones, what the viewer swaps in once the graph is still). Draws the same frames with
// each, interleaved frame by frame in one process, at the viewer's size, and prints the median
// frame time of each and the ratios to the baked one. (What a bake costs to compile is in the
// viewer's test-mode log: "program: baked (glslang .. ms, compile .. ms on the worker ...)".)
// Results: docs/PERFORMANCE.md.
//
//   build/release/bench/bench_viewer_programs [--frames N] [--size WxH] [--dump DIR] [--try FILE]
//                                             [--live NODE.PARAM[,NODE.PARAM...]]... [--live-all] [graph.json ...]
//
// --dump DIR writes each program's source (DIR/<graph>.<target>.frag); --try FILE adds a fourth
// program, the glsl-live one with its source replaced by FILE (same uniforms): a hand edit of a
// dumped shader timed against the others in the same run, to find what the bake gains.
// --live adds a drag program (glsl-baked with those params uniforms, what the viewer draws
// while they are dragged; repeatable, a comma joins params of one program), --live-all one per
// param of the graph (not the camera; enums are constants in every program), each interleaved
// with the others; a second table gives each one's time, its ratio to the baked program (wall
// and CPU) and what fx::prepare_program took (the viewer worker's compile, link and first draw).
//
// A plain main (not Google Benchmark): both programs must be timed in the same run and
// interleaved, so that load from other processes hits them alike.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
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
  std::string label;
  fx::GeneratedShader shader;
  std::vector<double> frames, cpu;  // wall and process CPU seconds per frame
  double compile_seconds = 0.0;     // set_shader the first time
};

// "bulb.power,sun.position" -> the codegen's live params.
std::set<std::pair<std::string, std::string>> parse_live(const std::string& list) {
  std::set<std::pair<std::string, std::string>> out;
  for (size_t at = 0; at <= list.size();) {
    size_t end = list.find(',', at);
    if (end == std::string::npos) end = list.size();
    const std::string key = list.substr(at, end - at);
    const size_t dot = key.find('.');
    if (dot != std::string::npos) out.insert({key.substr(0, dot), key.substr(dot + 1)});
    at = end + 1;
  }
  return out;
}

// One full sample at the accumulation size, waited for (a draw budget makes every draw wait).
void draw_frame(fx::Renderer& r, int w, int h, Variant* v = nullptr) {
  r.begin_accumulation(w, h);
  const auto t0 = Clock::now();
  const double c0 = fx::bench::cpu_ms();
  r.advance_accumulation(1e9, 10.0, 1);
  if (v) {
    v->frames.push_back(since(t0));
    v->cpu.push_back(1e-3 * (fx::bench::cpu_ms() - c0));
  }
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 15, width = 960, height = 540;
  std::vector<std::filesystem::path> graphs;
  std::filesystem::path dump_dir, try_file;
  std::vector<std::string> live_lists;
  bool live_all = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames") frames = std::stoi(fx::bench::next_arg(argc, argv, i));
    else if (a == "--size") {
      const std::string s = fx::bench::next_arg(argc, argv, i);
      if (std::sscanf(s.c_str(), "%dx%d", &width, &height) != 2) return std::fprintf(stderr, "--size WxH\n"), 2;
    } else if (a == "--dump") dump_dir = fx::bench::next_arg(argc, argv, i);
    else if (a == "--try") try_file = fx::bench::next_arg(argc, argv, i);
    else if (a == "--live") live_lists.push_back(fx::bench::next_arg(argc, argv, i));
    else if (a == "--live-all") live_all = true;
    else graphs.emplace_back(a);
  }
  if (graphs.empty())
    for (const char* g : {"graphs/examples/mandelbulb.json", "graphs/composed/mandelbox-from-folds.json"})
      graphs.emplace_back(std::filesystem::path(FX_SOURCE_DIR) / g);

  fx::HeadlessGlContext context;
  const fx::NodeLibrary library = fx::NodeLibrary::builtin();
  std::printf("%dx%d, %d frames each, interleaved; %s\n\n", width, height, frames, context.renderer().c_str());
  std::printf(
      "| graph | glsl ms | glsl-live ms | general ms | glsl-baked ms | glsl / baked | live / baked | general / "
      "baked |%s\n",
      try_file.empty() ? "" : " tried ms | tried / baked |");
  std::printf("|---|---|---|---|---|---|---|---|%s\n", try_file.empty() ? "" : "---|---|");
  std::string drag_rows;
  for (const auto& path : graphs) {
    const fx::Graph graph = fx::load_graph_file(path, library);
    std::vector<Variant> variants = {
        {"glsl", fx::generate_shader(graph, library, {fx::Target::Glsl, false}), {}, {}},
        {"live", fx::generate_shader(graph, library, {fx::Target::GlslLive, false}), {}, {}},
        {"baked", fx::generate_shader(graph, library, {fx::Target::GlslBaked, false}), {}, {}}};
    fx::CodegenOptions general{fx::Target::GlslLive, false};
    general.fast_values = false;
    variants.push_back({"general", fx::generate_shader(graph, library, general), {}, {}});
    std::vector<std::string> lists = live_lists;
    if (live_all)
      for (const fx::ParamSlot& slot : variants[3].shader.params)
        if (!(slot.node_id == graph.output && slot.param.starts_with("camera_")))
          lists.push_back(slot.node_id + "." + slot.param);
    const size_t first_drag = variants.size() + (try_file.empty() ? 0 : 1);
    if (!dump_dir.empty()) {
      std::filesystem::create_directories(dump_dir);
      for (const Variant& v : variants) {
        std::ofstream out(dump_dir / (path.stem().string() + "." + v.label + ".frag"));
        out << v.shader.source;
      }
    }
    if (!try_file.empty()) {
      Variant tried{"tried", variants[3].shader, {}, {}};  // every uniform
      tried.shader.source = fx::bench::read_text(try_file);
      tried.shader.hash = std::hash<std::string>{}(tried.shader.source);  // its own program
      variants.push_back(std::move(tried));
    }
    for (const std::string& list : lists) {
      fx::CodegenOptions options{fx::Target::GlslBaked, false};
      options.live_params = parse_live(list);
      Variant drag{list, fx::generate_shader(graph, library, options), {}, {}};
      if (drag.shader.hash == variants[2].shader.hash) {
        std::fprintf(stderr, "%s: %s names no param of the graph's (or an enum): the baked program\n",
                     path.string().c_str(), list.c_str());
        continue;
      }
      variants.push_back(std::move(drag));
    }
    fx::Renderer renderer;
    for (Variant& v : variants) {  // compiled, and drawn once (llvmpipe compiles at a first draw)
      // What the viewer's worker does with it: compile, link, one 1x1 draw (the machine code).
      const auto t0 = Clock::now();
      fx::PreparedProgram prepared = fx::prepare_program(v.shader);
      v.compile_seconds = since(t0);
      renderer.set_shader(v.shader, std::move(prepared));
      draw_frame(renderer, width, height);
    }
    for (int f = 0; f < frames; ++f)
      for (Variant& v : variants) {
        renderer.set_shader(v.shader);  // cached: no compile
        draw_frame(renderer, width, height, &v);
      }
    const double g = fx::bench::median(variants[0].frames), u = fx::bench::median(variants[1].frames),
                 b = fx::bench::median(variants[2].frames), n = fx::bench::median(variants[3].frames);
    std::printf("| %s | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f | %.2f |",
                std::filesystem::relative(path, FX_SOURCE_DIR).string().c_str(), g * 1e3, u * 1e3, n * 1e3, b * 1e3,
                g / b, u / b, n / b);
    if (!try_file.empty()) {
      const double t = fx::bench::median(variants[4].frames);
      std::printf(" %.1f | %.2f |", t * 1e3, t / b);
    }
    // Process CPU time (llvmpipe's threads draw in it): the work, less the neighbours' load.
    std::printf(" CPU ratios to baked:");
    for (const Variant& v : variants)
      if (&v - variants.data() < static_cast<std::ptrdiff_t>(first_drag))
        std::printf(" %s %.2f", v.label.c_str(), fx::bench::median(v.cpu) / fx::bench::median(variants[2].cpu));
    std::printf("\n");
    for (size_t k = first_drag; k < variants.size(); ++k) {
      const Variant& v = variants[k];
      const double d = fx::bench::median(v.frames);
      char row[512];
      std::snprintf(row, sizeof row, "| %s | %s | %.1f | %.1f | %.2f | %.2f | %.2f | %.0f | %.0f |\n",
                    std::filesystem::relative(path, FX_SOURCE_DIR).string().c_str(), v.label.c_str(), d * 1e3, b * 1e3,
                    d / b, fx::bench::median(v.cpu) / fx::bench::median(variants[2].cpu), u / b,
                    v.compile_seconds * 1e3, variants[2].compile_seconds * 1e3);
      drag_rows += row;
    }
  }
  if (!drag_rows.empty()) {
    std::printf(
        "\n| graph | dragged (live) | drag ms | glsl-baked ms | drag / baked | (CPU) | live / baked | drag "
        "compile ms | baked compile ms |\n|---|---|---|---|---|---|---|---|---|\n%s",
        drag_rows.c_str());
  }
  return 0;
}
