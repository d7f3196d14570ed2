// SPDX-License-Identifier: MIT
// The analysis passes of the code generator: index, reachability, type check, schedule, naming.
#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "fx/code_node.h"
#include "fx/codegen_passes.h"
#include "fx/graph_validation.h"
#include "graph_order.h"

namespace fx::passes {

GraphIndex index_graph(const Graph& graph, const NodeLibrary& library) {
  size_t omitted = 0;
  auto problems = validate_graph(graph, library, "", &omitted);
  if (!problems.empty()) throw InputError(std::move(problems), omitted);
  return index_valid_graph(graph, library);
}

GraphIndex index_valid_graph(const Graph& graph, const NodeLibrary& library) {
  GraphIndex index;
  index.graph = &graph;
  const size_t n = graph.nodes.size();
  index.defs.resize(n);
  index.feeds.resize(n);
  std::unordered_map<std::string, int> by_id;
  by_id.reserve(n);
  DiagnosticSink unknown;
  for (size_t i = 0; i < n; ++i) {
    by_id.emplace(graph.nodes[i].id, static_cast<int>(i));
    index.defs[i] = definition_of(graph.nodes[i], library);
    // Validation reports unknown types; a flattened library group whose file used a type that a
    // later node folder took away (or a caller that skipped validation) must not reach a null
    // definition below.
    if (!index.defs[i])
      unknown.add({"", 0, 0, graph.nodes[i].id, "/nodes/" + std::to_string(i) + "/type",
                   "unknown node type '" + graph.nodes[i].type + "'", DiagnosticKind::UnknownNodeType});
  }
  unknown.throw_if_any();
  for (const Link& l : graph.links) index.feeds[by_id.at(l.to.node)][l.to.port] = by_id.at(l.from.node);
  std::string output = graph.output;
  if (output.empty())  // in-memory graphs may leave it to the single output node
    for (size_t i = 0; i < n; ++i)
      if (index.defs[i]->output == PortType::None) output = graph.nodes[i].id;
  index.output = by_id.at(output);
  return index;
}

std::vector<bool> reachable_from_output(const GraphIndex& index) {
  std::vector<bool> reached(index.defs.size(), false);
  std::vector<int> stack{index.output};
  reached[index.output] = true;
  while (!stack.empty()) {
    int i = stack.back();
    stack.pop_back();
    for (const auto& [_, source] : index.feeds[i])
      if (!reached[source]) {
        reached[source] = true;
        stack.push_back(source);
      }
  }
  return reached;
}

void type_check(const GraphIndex& index, const std::vector<bool>& reachable) {
  DiagnosticSink sink;
  for (size_t i = 0; i < index.defs.size(); ++i) {
    if (!reachable[i]) continue;
    const Node& node = index.graph->nodes[i];
    for (const PortDef& in : index.defs[i]->inputs)
      if (!in.optional && !index.feeds[i].count(in.name))
        sink.add({"", 0, 0, node.id, "/nodes/" + std::to_string(i),
                  "required input '" + in.name + "' (" + std::string(port_type_name(in.type)) + ") of node type '" +
                      node.type + "' is not connected",
                  DiagnosticKind::MissingInput});
  }
  sink.throw_if_any();
}

std::vector<int> schedule(const GraphIndex& index, const std::vector<bool>& reachable) {
  std::vector<std::vector<int>> deps(index.defs.size());
  for (size_t i = 0; i < index.defs.size(); ++i)
    for (const auto& [_, source] : index.feeds[i]) deps[i].push_back(source);
  std::vector<int> order = topological_order(deps, reachable, nullptr);
  // index_graph ran validate_graph, which reports every cycle to the user (Cycle diagnostics);
  // a cycle here means a GraphIndex built some other way, a bug in the caller.
  if (order.size() != static_cast<size_t>(std::count(reachable.begin(), reachable.end(), true)))
    throw std::logic_error("schedule: the graph index has a cycle (index_graph validates the graph first)");
  return order;
}

std::vector<std::string> assign_names(const GraphIndex& index, const std::vector<int>& order) {
  std::vector<std::string> names(index.defs.size());
  std::unordered_set<std::string> used;  // every function name and every uniform name taken so far
  // Where the search for a free "<base>_<k>" resumes: each k below it was taken when tried, and
  // taken names stay taken, so thousands of ids collapsing to one base cost linear time.
  std::unordered_map<std::string, int> next_suffix;
  for (int i : order) {
    std::string base;
    for (char c : index.graph->nodes[i].id) {
      if (c == '/') c = '_';  // a flattened group's path: "hybrid/fold1" -> hybrid_fold1
      if (c != '_' || (!base.empty() && base.back() != '_')) base += c;
    }
    while (!base.empty() && base.back() == '_') base.pop_back();
    if (base.empty()) base = "node";
    auto uniforms_free = [&](const std::string& candidate) {
      if (used.count("n_" + candidate)) return false;
      for (const ParamDef& p : index.defs[i]->params)
        if (used.count("u_" + candidate + "_" + p.name)) return false;
      return true;
    };
    std::string name = base;
    if (!uniforms_free(name)) {
      int& suffix = next_suffix.try_emplace(base, 2).first->second;
      do name = base + "_" + std::to_string(suffix++);
      while (!uniforms_free(name));
    }
    used.insert("n_" + name);
    for (const ParamDef& p : index.defs[i]->params) used.insert("u_" + name + "_" + p.name);
    names[i] = name;
  }
  return names;
}

}  // namespace fx::passes
