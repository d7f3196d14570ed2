// SPDX-License-Identifier: MIT
#pragma once
// Node previews without a window: for a node whose output is an sdf, a colour or a fold step,
// a small graph that shows what that output does (its upstream subgraph under a fixed camera,
// light and background), and a hash of that graph that keys the viewer's thumbnail cache.
#include <cstdint>
#include <optional>
#include <string>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::editor {

struct NodePreview {
  Graph graph;             // validates against the library; its output is a render node
  std::uint64_t hash = 0;  // of serialize_graph(graph): equal previews share a thumbnail
};

// None when the node is missing, of an unknown type, or its output is not sdf / color / fold.
// The subgraph is taken as it stands: a preview of a broken subgraph fails to validate, and the
// caller skips it.
std::optional<NodePreview> build_node_preview(const Graph& graph, const NodeLibrary& library,
                                              const std::string& node_id);

}  // namespace fx::editor
