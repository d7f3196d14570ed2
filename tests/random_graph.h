// SPDX-License-Identifier: MIT
#pragma once
// Random VALID graphs built from the node library's own types, for property tests: node types
// picked by the port they feed, params within their ranges (sometimes exactly at an end) or
// among their enum options, links only between type-compatible ports, every required input
// linked, one render output, no cycles. The same seed gives the same graph.
#include <cstdint>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::test {

struct RandomGraphShape {
  int max_nodes = 14;  // soft: required inputs past it get nodes with no required inputs
  double optional_input_chance = 0.5;
  double param_link_chance = 0.08;  // a float/vec3 node drives a param
  double reuse_chance = 0.2;        // an input takes an existing node (a DAG, not only a tree)
  double set_param_chance = 0.6;    // otherwise the param keeps its default
  double stray_node_chance = 0.2;   // one unlinked node, which the generator prunes
};

Graph random_valid_graph(const NodeLibrary& library, std::uint64_t seed, const RandomGraphShape& shape = {});

}  // namespace fx::test
