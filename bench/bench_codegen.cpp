// SPDX-License-Identifier: MIT
// Code generation and glslang validation cost on synthetic graphs of 10 .. 10 000 nodes, and
// warm validation of the Mandelbulb example. Run: build/release/bench/bench_codegen
// (docs/PERFORMANCE.md records the figures and the exact command).
#include <benchmark/benchmark.h>

#include "fx/codegen.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"

namespace {

const fx::NodeLibrary& library() {
  static const fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  return lib;
}

// A field of spheres: each sphere is translated, and the translated spheres are folded into a
// left-leaning chain of unions. n counts every node (about n/3 spheres), plus the render node.
fx::Graph sphere_field(int n) {
  fx::Graph g;
  g.title = "bench";
  g.output = "render";
  g.nodes.push_back({"render", "render", {}, {0, 0}});
  std::string last;
  int i = 0;
  while (static_cast<int>(g.nodes.size()) + 3 <= n || last.empty()) {
    std::string s = "s" + std::to_string(i), t = "t" + std::to_string(i), u = "u" + std::to_string(i);
    g.nodes.push_back({s, "sphere", {{"radius", 0.1}}, {0, 0}});
    g.nodes.push_back({t, "translate", {{"offset", std::vector<double>{0.01 * (i % 1000), 0.0, 0.0}}}, {0, 0}});
    g.links.push_back({{s, "out"}, {t, "in"}});
    if (last.empty()) {
      last = t;
    } else {
      g.nodes.push_back({u, "union", {}, {0, 0}});
      g.links.push_back({{last, "out"}, {u, "a"}});
      g.links.push_back({{t, "out"}, {u, "b"}});
      last = u;
    }
    ++i;
  }
  g.links.push_back({{last, "out"}, {"render", "scene"}});
  return g;
}

void BM_Generate(benchmark::State& state) {
  fx::Graph g = sphere_field(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(fx::generate_shader(g, library()));
  state.counters["nodes"] = static_cast<double>(g.nodes.size());
  state.SetComplexityN(static_cast<int64_t>(g.nodes.size()));
}
BENCHMARK(BM_Generate)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Complexity();

void BM_GenerateAndValidate(benchmark::State& state) {
  fx::Graph g = sphere_field(static_cast<int>(state.range(0)));
  fx::validate_glsl("#version 450 core\nvoid main() {}\n", fx::GlslDialect::Desktop450);  // warm glslang
  for (auto _ : state) {
    auto shader = fx::generate_shader(g, library());
    auto result = fx::validate_generated(shader, fx::GlslDialect::Desktop450);
    if (!result.ok) state.SkipWithError("generated shader did not validate");
  }
  state.counters["nodes"] = static_cast<double>(g.nodes.size());
}
BENCHMARK(BM_GenerateAndValidate)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_ParseGraph(benchmark::State& state) {
  std::string text = fx::serialize_graph(sphere_field(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(fx::parse_graph(text, "bench.json", library()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseGraph)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ValidateMandelbulbExample(benchmark::State& state) {
  fx::Graph g = fx::load_graph_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", library());
  auto shader = fx::generate_shader(g, library());
  fx::validate_generated(shader, fx::GlslDialect::Desktop450);  // the first parse builds glslang's built-ins
  for (auto _ : state) benchmark::DoNotOptimize(fx::validate_generated(shader, fx::GlslDialect::Desktop450));
}
BENCHMARK(BM_ValidateMandelbulbExample)->Unit(benchmark::kMillisecond);

void BM_CodegenAndValidateMandelbulbExample(benchmark::State& state) {
  fx::Graph g = fx::load_graph_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", library());
  fx::validate_generated(fx::generate_shader(g, library()), fx::GlslDialect::Desktop450);
  for (auto _ : state)
    benchmark::DoNotOptimize(fx::validate_generated(fx::generate_shader(g, library()), fx::GlslDialect::Desktop450));
}
BENCHMARK(BM_CodegenAndValidateMandelbulbExample)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
