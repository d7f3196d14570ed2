// SPDX-License-Identifier: MIT
// Editor edits on big graphs: paste into a graph that already holds every pasted id, so each
// pasted node needs a fresh id (the case issue 11 found quadratic). Run:
// build/release/bench/bench_editor (docs/PERFORMANCE.md records the figures and the command).
#include <benchmark/benchmark.h>

#include "fx/graph_io.h"
#include "model/editor_document.h"

namespace {

const fx::NodeLibrary& library() {
  static const fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  return lib;
}

void BM_PasteCollidingIds(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  fx::Graph clip;
  for (int i = 0; i < n; ++i)
    clip.nodes.push_back(
        {i == 0 ? std::string("box_fold") : "box_fold_" + std::to_string(i + 1), "box_fold", {}, {0, 0}});
  const std::string text = fx::serialize_graph(clip);
  fx::Graph graph = fx::load_graph_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", library());
  graph.nodes.insert(graph.nodes.end(), clip.nodes.begin(), clip.nodes.end());
  for (auto _ : state) {
    state.PauseTiming();
    fx::editor::EditorDocument doc(library(), graph);
    state.ResumeTiming();
    doc.apply(fx::editor::Paste{text});
    benchmark::DoNotOptimize(doc.graph().nodes.size());
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_PasteCollidingIds)->Arg(500)->Arg(2000)->Arg(8000)->Unit(benchmark::kMillisecond)->Complexity();

}  // namespace

BENCHMARK_MAIN();
