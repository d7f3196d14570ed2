// SPDX-License-Identifier: MIT
#pragma once
// The code generator's passes, exposed one by one so each can be tested on its own.
// generate_shader() (codegen.h) runs them in this order:
//   flatten (groups, codegen/flatten.cpp) -> index -> reachable (build from the output, prune) -> type_check ->
//   schedule (topological sort) -> assign_names -> emit.
#include <map>
#include <string>
#include <vector>

#include "fx/codegen.h"

namespace fx::passes {

// The graph resolved against the library: each node's definition and what feeds each input.
struct GraphIndex {
  const Graph* graph = nullptr;
  std::vector<const NodeDef*> defs;               // per node
  std::vector<std::map<std::string, int>> feeds;  // per node: input port or param -> source node
  int output = -1;                                // index of the output node
};

// Validates the graph (validate_graph) and indexes it. Throws InputError.
GraphIndex index_graph(const Graph& graph, const NodeLibrary& library);
// The same index of a graph already validated: the flattened graph, whose inner ids are paths.
GraphIndex index_valid_graph(const Graph& graph, const NodeLibrary& library);

// The graph with every group node replaced by its inner nodes (recursively), ids "group/inner",
// exposed params' values set on the inner params they stand for, links through group ports
// rewired to the inner ends, tracks on exposed params moved to the inner params. Run on a graph
// validate_graph accepted.
struct FlatGraph {
  Graph graph;
  std::vector<std::string> pointers;  // per flat node: its JSON pointer in the file
  // flat (node, param) -> the top-level group's (node, exposed param) that sets it
  std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> exposed;
};
FlatGraph flatten_groups(const Graph& graph, const NodeLibrary& library);
bool has_groups(const Graph& graph, const NodeLibrary& library);

// Nodes the output depends on, walking links backwards (iterative). Others are pruned.
std::vector<bool> reachable_from_output(const GraphIndex& index);

// Every required input of a reachable node is connected. Throws InputError naming each.
void type_check(const GraphIndex& index, const std::vector<bool>& reachable);

// Reachable nodes, dependencies first, ties by file order. index_graph has reported any cycle
// (validate_graph); one in an index built some other way is a std::logic_error.
std::vector<int> schedule(const GraphIndex& index, const std::vector<bool>& reachable);

// A GLSL-safe base name per scheduled node (indexed like graph.nodes, "" for pruned ones):
// the id with a group path's '/' as '_' and runs of '_' collapsed (GLSL reserves "__"), made unique, also across the
// uniform names u_<name>_<param> it implies.
std::vector<std::string> assign_names(const GraphIndex& index, const std::vector<int>& order);

// Scene bounds (codegen/bounds.cpp). Every sdf node n gets `vec4 nb_<n>()`: a sphere
// (centre xyz, radius w) holding its surface, from its metadata's "bound" expression (params
// substituted), or unbounded (w = -1) without one; FX_BOUND_NONE (w = -2) is empty.
std::string bound_function(const std::string& name, const std::string& substituted_bound);
// What `@port.bound` becomes: the bound of the node that feeds it (fed_name), or for an
// unconnected input the bound of its default (fx_none_sdf is empty; a custom default, unbounded).
std::string input_bound_glsl(const PortDef& port, const std::string* fed_name);

// Writes the shader. Identifiers come only from assign_names; graph text reaches the source
// only inside a sanitised header comment.
GeneratedShader emit(const GraphIndex& index, const std::vector<int>& order, const std::vector<std::string>& names,
                     const NodeLibrary& library, const CodegenOptions& options);

}  // namespace fx::passes
