// SPDX-License-Identifier: MIT
#pragma once
// The semantic checks of a graph, shared by the loader, the code generator and the editor (so
// graphs built in memory get the same messages as files). JSON-free: only the model and the
// node library.
#include <string>
#include <vector>

#include "fx/diagnostics.h"
#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx {

// Unique identifier-safe ids, known node types, known params of the right type and range, links
// between existing ports of compatible types, one link per input, no cycle, exactly one output
// node. Pointers assume nodes[i] <-> /nodes/i, links[k] <-> /links/k. Every diagnostic carries
// its DiagnosticKind. With `omitted` given, at most kMaxDiagnostics are returned and the others
// counted there.
std::vector<Diagnostic> validate_graph(const Graph& graph, const NodeLibrary& library, const std::string& filename = "",
                                       size_t* omitted = nullptr);

}  // namespace fx
