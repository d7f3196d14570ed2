// SPDX-License-Identifier: MIT
// Ray marching, generated vs hand-written (issue 6). For each scene it draws, in one process
// and interleaved frame by frame, the naive hand-written shader in bench/handwritten/ and the
// generated shader of the equivalent graph in graphs/bench/, once per march configuration
// (each technique switched on in turn, as render-node params, so no recompiles), and prints per
// frame median times, the ratio generated / hand-written, the hit-mask agreement with the
// hand-written picture and the mean colour difference. Results: docs/PERFORMANCE.md.
//
//   build/perf/bench/bench_raymarch [--frames N] [--size WxH] [--scene NAME] [--relaxation W]
//                                   [--footprint PX] [--images DIR]
//
// A plain main (not Google Benchmark): every configuration must be timed in the same run and
// interleaved, so that load from other processes hits them all alike.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench_util.h"
#include "fx/codegen.h"
#include "fx/gl_context.h"
#include "fx/graph_io.h"
#include "fx/image_io.h"
#include "fx/node_library.h"
#include "fx/renderer.h"

namespace fs = std::filesystem;

namespace {

using fx::bench::median;
using fx::bench::read_text;

fx::GeneratedShader contract_shader(std::string source) {
  fx::GeneratedShader shader;
  shader.source = std::move(source);
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, as the code generator keys programs
  for (unsigned char c : shader.source) h = (h ^ c) * 1099511628211ull;
  shader.hash = h;
  return shader;
}

// The hand-written source with HW_HITMASK defined (after the #version line).
std::string with_hitmask(std::string source) {
  const size_t eol = source.find('\n');
  source.insert(eol + 1, "#define HW_HITMASK 1\n");
  return source;
}

// One way of drawing a scene: a shader plus render-node param overrides.
struct Config {
  std::string label;
  const fx::GeneratedShader* shader = nullptr;
  const fx::GeneratedShader* mask_shader = nullptr;   // hand-written hit mask; null: debug = hit
  std::map<std::string, std::vector<double>> params;  // render-node param -> value
  std::vector<double> ms;
  fx::Image image, mask;
};

struct Scene {
  std::string name;
  double bound_radius = 0.0;  // from the graph's render node
};

}  // namespace

int main(int argc, char** argv) {
  int frames = 5;
  int width = 640, height = 360;
  std::string only;
  std::string images_dir;
  double relaxation_arg = 0.0;  // 0: each graph's own value
  double footprint_arg = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return fx::bench::next_arg(argc, argv, i); };
    if (a == "--frames") frames = std::stoi(next());
    else if (a == "--size") std::sscanf(next().c_str(), "%dx%d", &width, &height);
    else if (a == "--scene") only = next();
    else if (a == "--relaxation") relaxation_arg = std::stod(next());
    else if (a == "--images") images_dir = next();
    else if (a == "--footprint") footprint_arg = std::stod(next());
    else {
      std::fprintf(
          stderr,
          "usage: %s [--frames N] [--size WxH] [--scene NAME] [--relaxation W] [--footprint PX] [--images DIR]\n",
          argv[0]);
      return 2;
    }
  }

  const fs::path root = FX_SOURCE_DIR;
  const fx::NodeLibrary library = fx::NodeLibrary::builtin();
  fx::HeadlessGlContext context;
  fx::Renderer renderer;
  std::printf("GL_RENDERER: %s\n", renderer.gl_renderer().c_str());
  std::printf("%dx%d, 1 sample, %d interleaved frames per configuration after a warm-up\n\n", width, height, frames);

  std::vector<Scene> scenes = {{"mandelbulb"}, {"mandelbox"}, {"quaternion_julia"}};
  for (Scene& scene : scenes) {
    if (!only.empty() && scene.name != only) continue;
    const std::string hand_src = read_text(root / "bench" / "handwritten" / (scene.name + ".frag"));
    const fx::GeneratedShader hand = contract_shader(hand_src);
    const fx::GeneratedShader hand_mask = contract_shader(with_hitmask(hand_src));
    fx::Graph graph = fx::load_graph_file(root / "graphs" / "bench" / (scene.name + ".json"), library);
    const fx::GeneratedShader gen = fx::generate_shader(graph, library, {fx::Target::Glsl, false});
    // The technique settings are the graph's (tuned per scene); --relaxation/--footprint override.
    auto graph_value = [&](const char* param) { return gen.find_param(graph.output, param)->value.at(0); };
    scene.bound_radius = graph_value("bound_radius");
    const double relaxation = relaxation_arg > 0.0 ? relaxation_arg : graph_value("relaxation");
    const double footprint_px = footprint_arg > 0.0 ? footprint_arg : graph_value("footprint");
    const double shadow_footprint = graph_value("shadow_footprint");

    // The naive march (what the hand-written shader does), then each technique on top.
    using P = std::map<std::string, std::vector<double>>;
    const P naive = {
        {"threshold", {0}}, {"normals", {1}}, {"bound_radius", {-1}}, {"relaxation", {1}}, {"shadow_footprint", {0}}};
    P footprint = naive;
    footprint["threshold"] = {1};
    footprint["footprint"] = {footprint_px};
    P tetra = footprint;
    tetra["normals"] = {0};
    P bound = tetra;
    bound["bound_radius"] = {scene.bound_radius};
    P shadow = bound;
    shadow["shadow_footprint"] = {shadow_footprint};
    P relaxed = shadow;
    relaxed["relaxation"] = {relaxation};
    P relax_only = naive;
    relax_only["relaxation"] = {relaxation};
    P bound_only = naive;
    bound_only["bound_radius"] = {scene.bound_radius};

    // Baked: the graph with the full configuration written into it, params as constants.
    fx::Graph baked_graph = graph;
    fx::Node* out = baked_graph.find(baked_graph.output);
    out->params["threshold"] = std::string("footprint");
    out->params["normals"] = std::string("tetrahedral");
    out->params["bound_radius"] = scene.bound_radius;
    out->params["relaxation"] = relaxation;
    out->params["footprint"] = footprint_px;
    out->params["shadow_footprint"] = shadow_footprint;
    const fx::GeneratedShader baked = fx::generate_shader(baked_graph, library, {fx::Target::Glsl, true});

    std::vector<Config> configs;
    configs.push_back({"hand-written (bench/handwritten)", &hand, &hand_mask, {}, {}, {}, {}});
    configs.push_back({"generated, naive march", &gen, nullptr, naive, {}, {}, {}});
    configs.push_back({"  naive + relaxation only", &gen, nullptr, relax_only, {}, {}, {}});
    configs.push_back({"  naive + bound only", &gen, nullptr, bound_only, {}, {}, {}});
    configs.push_back({"+ footprint threshold", &gen, nullptr, footprint, {}, {}, {}});
    configs.push_back({"+ tetrahedral normals", &gen, nullptr, tetra, {}, {}, {}});
    configs.push_back({"+ bounding sphere", &gen, nullptr, bound, {}, {}, {}});
    configs.push_back({"+ shadow-ray footprint threshold", &gen, nullptr, shadow, {}, {}, {}});
    configs.push_back({"+ over-relaxation", &gen, nullptr, relaxed, {}, {}, {}});
    configs.push_back({"+ baked constants", &baked, nullptr, {}, {}, {}, {}});

    fx::RenderSettings settings;
    settings.width = width;
    settings.height = height;
    settings.samples = 1;
    auto apply = [&](const Config& c, int debug) {
      renderer.set_shader(*c.shader);
      for (const auto& [param, value] : c.params) {
        const fx::ParamSlot* slot = c.shader->find_param(graph.output, param);
        if (!slot || !renderer.set_param(slot->uniform, value)) throw std::runtime_error("no render param " + param);
      }
      if (debug && !c.mask_shader) {
        const fx::ParamSlot* slot = c.shader->find_param(graph.output, "debug");
        if (slot) renderer.set_param(slot->uniform, {double(debug)});
      }
    };
    // Warm-up (program compile and JIT), pictures and hit masks.
    for (Config& c : configs) {
      apply(c, 0);
      c.image = renderer.render(settings);
      if (c.mask_shader) {
        renderer.set_shader(*c.mask_shader);
        c.mask = renderer.render(settings);
      } else if (c.shader == &baked) {
        fx::Graph mask_graph = baked_graph;
        mask_graph.find(mask_graph.output)->params["debug"] = std::string("hit");
        renderer.set_shader(fx::generate_shader(mask_graph, library, {fx::Target::Glsl, true}));
        c.mask = renderer.render(settings);
      } else {
        apply(c, 3);
        c.mask = renderer.render(settings);
      }
    }
    for (int f = 0; f < frames; ++f) {
      for (Config& c : configs) {
        apply(c, 0);
        const auto start = std::chrono::steady_clock::now();
        renderer.render(settings);  // ends in a read-back: the draw is done when it returns
        c.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      }
    }

    const Config& ref = configs.front();
    const double ref_ms = median(ref.ms);
    const long long n = static_cast<long long>(width) * height;
    std::printf("== %s (graphs/bench/%s.json vs bench/handwritten/%s.frag)\n", scene.name.c_str(), scene.name.c_str(),
                scene.name.c_str());
    std::printf("   footprint %g px, bound radius %g, shadow footprint %g, relaxation %g\n", footprint_px,
                scene.bound_radius, shadow_footprint, relaxation);
    std::printf("%-34s %10s %8s %8s %10s %10s\n", "configuration", "median ms", "min ms", "ratio", "hit agree",
                "colour diff");
    for (Config& c : configs) {
      long long agree = 0, hits = 0;
      double diff = 0.0;
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const bool a = ref.mask.pixel(x, y)[0] > 0.5f, b = c.mask.pixel(x, y)[0] > 0.5f;
          agree += a == b;
          hits += b;
          for (int k = 0; k < 3; ++k) diff += std::fabs(ref.image.pixel(x, y)[k] - c.image.pixel(x, y)[k]);
        }
      const double med = median(c.ms);
      std::printf("%-34s %10.1f %8.1f %8.3f %9.2f%% %10.2f   (hits %.1f%%)\n", c.label.c_str(), med,
                  *std::min_element(c.ms.begin(), c.ms.end()), med / ref_ms, 100.0 * double(agree) / double(n),
                  255.0 * diff / double(3 * n), 100.0 * double(hits) / double(n));
    }
    std::printf("\n");
    if (!images_dir.empty()) {
      fs::create_directories(images_dir);
      const fs::path dir = images_dir;
      fx::write_image(ref.image, dir / (scene.name + "_hand.png"), fx::ImageFormat::Png);
      fx::write_image(configs.back().image, dir / (scene.name + "_generated.png"), fx::ImageFormat::Png);
      // The step heat map of the full generated configuration.
      apply(configs[configs.size() - 2], 1);
      fx::write_image(renderer.render(settings), dir / (scene.name + "_steps.png"), fx::ImageFormat::Png);
      apply(configs[1], 1);
      fx::write_image(renderer.render(settings), dir / (scene.name + "_steps_naive.png"), fx::ImageFormat::Png);
    }
  }
  return 0;
}
