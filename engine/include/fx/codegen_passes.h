#pragma once
// The code generator's passes, exposed one by one so each can be tested on its own.
// generate_shader() (codegen.h) runs them in this order:
//   index -> reachable (build from the output, prune) -> type_check -> schedule (topological
//   sort) -> assign_names -> emit.
#include <map>
#include <string>
#include <vector>

#include "fx/codegen.h"

namespace fx::passes {

// The graph resolved against the library: each node's definition and what feeds each input.
struct GraphIndex {
  const Graph* graph = nullptr;
  std::vector<const NodeDef*> defs;              // per node
  std::vector<std::map<std::string, int>> feeds; // per node: input port or param -> source node
  int output = -1;                               // index of the output node
};

// Validates the graph (validate_graph) and indexes it. Throws InputError.
GraphIndex index_graph(const Graph& graph, const NodeLibrary& library);

// Nodes the output depends on, walking links backwards (iterative). Others are pruned.
std::vector<bool> reachable_from_output(const GraphIndex& index);

// Every required input of a reachable node is connected. Throws InputError naming each.
void type_check(const GraphIndex& index, const std::vector<bool>& reachable);

// Reachable nodes, dependencies first, ties by file order. index_graph has reported any cycle
// (validate_graph); one in an index built some other way is a std::logic_error.
std::vector<int> schedule(const GraphIndex& index, const std::vector<bool>& reachable);

// A GLSL-safe base name per scheduled node (indexed like graph.nodes, "" for pruned ones):
// the id with runs of '_' collapsed (GLSL reserves "__"), made unique, also across the
// uniform names u_<name>_<param> it implies.
std::vector<std::string> assign_names(const GraphIndex& index, const std::vector<int>& order);

// Writes the shader. Identifiers come only from assign_names; graph text reaches the source
// only inside a sanitised header comment.
GeneratedShader emit(const GraphIndex& index, const std::vector<int>& order, const std::vector<std::string>& names,
                     const NodeLibrary& library, const CodegenOptions& options);

}  // namespace fx::passes
