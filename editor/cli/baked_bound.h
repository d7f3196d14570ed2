// SPDX-License-Identifier: MIT
#pragma once
// The probed scene bound for the commands that bake (fx/bound_probe.h, issue 12). Defined twice,
// as the heavy commands are (docs/architecture.md, "Libraries and what they link"): in the light
// fxplorer (gl_forward.cpp), a graph that needs a probe hands the whole command line to
// fxplorer-gl; in fxplorer-gl (baked_bound.cpp), a headless GL context probes it.
#include <string>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::cli {

// The graph to generate: `graph` itself, or a copy with the probed bound set on its render node
// when no node declares one and bound_radius is 0. `probe` false (--no-probe-bound): `graph`.
// Without a GL context, one line on stderr ("FILE: note: ...") and `graph`: the shader is right,
// only unbounded. `line`, when given, receives "bound: ..." (ProbedBound::line) or "".
Graph graph_to_bake(const Graph& graph, const NodeLibrary& library, const std::string& file, bool probe,
                    std::string* line = nullptr);

}  // namespace fx::cli
