// SPDX-License-Identifier: MIT
#pragma once
// Topological ordering of a dependency graph, shared by graph validation and the generator.
#include <vector>

namespace fx {

// deps[i] lists the nodes that node i depends on (its link sources); only nodes with
// include[i] take part. Kahn's algorithm, iterative (no recursion, fine for 100 000-deep chains),
// ties broken by index so the order is deterministic. Returns dependencies before dependents.
// When the graph has a cycle the result is shorter than the included count and `cycle` (if
// given) receives the node indices on one cycle, in link order.
std::vector<int> topological_order(const std::vector<std::vector<int>>& deps, const std::vector<bool>& include,
                                   std::vector<int>* cycle);

}  // namespace fx
