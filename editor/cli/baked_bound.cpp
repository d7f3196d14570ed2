// SPDX-License-Identifier: MIT
// fxplorer-gl's graph_to_bake (baked_bound.h): a headless context made only when the graph
// needs a probe, so a compile of a bounded graph costs no EGL start.
#include "baked_bound.h"

#include <iostream>

#include "fx/bound_probe.h"
#include "fx/gl_context.h"

namespace fx::cli {

Graph graph_to_bake(const Graph& graph, const NodeLibrary& library, const std::string& file, bool probe,
                    std::string* line) {
  if (line) line->clear();
  if (!probe || scene_bound_source(graph, library) != SceneBoundSource::Unbounded) return graph;
  Graph copy = graph;
  try {
    HeadlessGlContext context;
    const ProbedBound bound = apply_probed_bound(copy, library);
    if (line) *line = bound.line();
  } catch (const GlError& e) {
    std::cerr << file << ": note: no GL context for the bound probe (" << e.what()
              << "); the shader marches unbounded\n";
    return graph;
  }
  return copy;
}

}  // namespace fx::cli
