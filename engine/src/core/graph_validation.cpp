// SPDX-License-Identifier: MIT
// validate_graph: the semantic checks of a graph (docs/architecture.md, "Errors").
#include "fx/graph_validation.h"

#include <unordered_map>

#include "animation_io.h"
#include "code_node_io.h"
#include "exposed_params.h"
#include "graph_order.h"
#include "group_io.h"
#include "json_util.h"
#include "text_util.h"

namespace fx {

std::vector<Diagnostic> validate_graph(const Graph& g, const NodeLibrary& library, const std::string& filename,
                                       size_t* omitted) {
  std::vector<Diagnostic> out;
  using K = DiagnosticKind;
  auto error = [&](K kind, const std::string& node, const std::string& pointer, const std::string& message) {
    if (omitted && out.size() >= kMaxDiagnostics) ++*omitted;
    else out.push_back({filename, 0, 0, node, pointer, message, kind});
  };
  const int n = static_cast<int>(g.nodes.size());
  std::unordered_map<std::string, int> index_of;
  index_of.reserve(g.nodes.size());
  std::vector<const NodeDef*> defs(n, nullptr);
  std::vector<std::unique_ptr<NodeDef>> group_defs;  // what inline groups present (group.cpp)
  for (int i = 0; i < n; ++i) {
    const Node& node = g.nodes[i];
    const std::string at = "/nodes/" + std::to_string(i);
    if (!is_identifier_safe(node.id))
      error(K::BadId, node.id, at + "/id",
            "id '" + node.id + "' is not identifier-safe (1-64 letters, digits or _, not starting with a digit)");
    // Unsafe ids are still indexed, so links to them do not add "missing node" noise.
    if (auto [it, fresh] = index_of.emplace(node.id, i); !fresh) {
      error(K::BadId, node.id, at + "/id",
            "duplicate id '" + node.id + "' (first used at /nodes/" + std::to_string(it->second) + ")");
    }
    if (node.code || node.type == kCodeNodeType) {
      defs[i] = resolve_code_def(node, at, error);
      if (!defs[i]) continue;  // reported there
    } else if (node.group || !node.group_hash.empty() || node.type == kInlineGroupType) {
      defs[i] = resolve_node_def(node, at, library, filename, group_defs, error);
      if (!defs[i]) continue;  // reported there
    } else {
      defs[i] = library.find(node.type);
    }
    if (!defs[i]) {
      std::string hint = library.nearest(node.type);
      error(K::UnknownNodeType, node.id, at + "/type",
            "unknown node type '" + node.type + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      continue;
    }
    for (const auto& [name, value] : node.params) {
      const ParamDef* p = defs[i]->find_param(name);
      if (!p) {
        std::vector<std::string> names;
        for (const auto& pd : defs[i]->params) names.push_back(pd.name);
        std::string hint = nearest_name(name, names);
        error(K::UnknownParam, node.id, at + "/params/" + name,
              "unknown param '" + name + "' of node type '" + node.type + "'" +
                  (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                  (names.empty() ? "; it has no params" : "; expected " + join_choices(names)));
        continue;
      }
      std::string problem;
      K kind = K::BadValue;
      if (!json_util::check_value(value, *p, problem, &kind))
        error(kind, node.id, at + "/params/" + name, "param '" + name + "': " + problem);
    }
  }

  // Links: both ends exist, types agree, one link per input.
  std::vector<std::vector<int>> deps(n);
  std::unordered_map<std::string, int> link_into;  // "node.port" -> link index
  for (size_t k = 0; k < g.links.size(); ++k) {
    const Link& l = g.links[k];
    const std::string at = "/links/" + std::to_string(k);
    // The reader reports a malformed end of a file's link and stops there; a graph built in
    // memory gets the same message here.
    bool ends_named = true;
    for (const auto& [end, name] : {std::pair{&l.from, "from"}, std::pair{&l.to, "to"}})
      if (end->node.empty() || end->port.empty()) {
        error(K::Structure, "", at + "/" + name, std::string("\"") + name + "\" must be a string \"node.port\"");
        ends_named = false;
      }
    if (!ends_named) continue;
    auto from_it = index_of.find(l.from.node);
    auto to_it = index_of.find(l.to.node);
    if (from_it == index_of.end()) error(K::BadLink, "", at + "/from", "link from missing node '" + l.from.node + "'");
    if (to_it == index_of.end()) error(K::BadLink, "", at + "/to", "link to missing node '" + l.to.node + "'");
    if (from_it == index_of.end() || to_it == index_of.end()) continue;
    const NodeDef* src = defs[from_it->second];
    const NodeDef* dst = defs[to_it->second];
    if (!src || !dst) continue;  // unknown type, already reported
    if (src->output == PortType::None) {
      error(K::BadLink, l.from.node, at + "/from",
            "node '" + l.from.node + "' (" + src->name + ") is an output node and has no output port");
      continue;
    }
    if (l.from.port != "out") {
      error(K::BadLink, l.from.node, at + "/from",
            "node '" + l.from.node + "' has no output port '" + l.from.port + "' (its output is 'out')");
      continue;
    }
    std::string src_type(port_type_name(src->output));
    if (const PortDef* in = dst->find_input(l.to.port)) {
      if (in->type != src->output) {
        error(K::TypeMismatch, l.to.node, at,
              "cannot link " + l.from.node + ".out (" + src_type + ") to " + l.to.node + "." + l.to.port + " (" +
                  std::string(port_type_name(in->type)) + ")");
        continue;
      }
    } else if (const ParamDef* p = dst->find_param(l.to.port)) {
      bool scalar = p->type == ParamType::Float || p->type == ParamType::Int || p->type == ParamType::Bool;
      bool vector = p->type == ParamType::Vec3 || p->type == ParamType::Color;
      if (!((scalar && src->output == PortType::Float) || (vector && src->output == PortType::Vec3))) {
        error(K::TypeMismatch, l.to.node, at,
              "cannot drive param " + l.to.node + "." + l.to.port + " (" + std::string(param_type_name(p->type)) +
                  ") from " + l.from.node + ".out (" + src_type +
                  "); float params take float nodes, vec3 and colour params take vec3 nodes");
        continue;
      }
    } else {
      std::vector<std::string> names;
      for (const auto& in : dst->inputs) names.push_back(in.name);
      for (const auto& pd : dst->params) names.push_back(pd.name);
      std::string hint = nearest_name(l.to.port, names);
      error(K::BadLink, l.to.node, at + "/to",
            "node type '" + dst->name + "' has no input or param '" + l.to.port + "'" +
                (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      continue;
    }
    auto [it, fresh] = link_into.emplace(l.to.node + "." + l.to.port, static_cast<int>(k));
    if (!fresh) {
      error(K::BadLink, l.to.node, at,
            "input " + l.to.node + "." + l.to.port + " has two links: /links/" + std::to_string(it->second) + " and " +
                at);
      continue;
    }
    deps[to_it->second].push_back(from_it->second);
  }

  // Cycles anywhere in the graph, named by their nodes.
  std::vector<int> cycle;
  std::vector<bool> all(n, true);
  if (topological_order(deps, all, &cycle).size() < static_cast<size_t>(n) && !cycle.empty()) {
    // The one place a cycle is worded: the generator's schedule relies on this check.
    std::string path;
    for (int i : cycle) path += g.nodes[i].id + " -> ";
    path += g.nodes[cycle.front()].id;
    error(K::Cycle, g.nodes[cycle.front()].id, "/nodes/" + std::to_string(cycle.front()), "cycle: " + path);
  }

  // The output node.
  if (!g.output.empty()) {
    auto it = index_of.find(g.output);
    if (it == index_of.end()) error(K::Output, "", "/output", "output node '" + g.output + "' does not exist");
    else if (defs[it->second] && defs[it->second]->output != PortType::None)
      error(K::Output, g.output, "/output",
            "node '" + g.output + "' (" + g.nodes[it->second].type + ") is not an output node; use a 'render' node");
  } else {
    std::vector<std::string> sinks;
    for (int i = 0; i < n; ++i)
      if (defs[i] && defs[i]->output == PortType::None) sinks.push_back(g.nodes[i].id);
    if (sinks.empty()) error(K::Output, "", "/nodes", "no output node: add a 'render' node and link the scene to it");
    else if (sinks.size() > 1)
      error(K::Output, "", "/output",
            "several output nodes (" + join_choices(sinks, " and ") + "); name one in \"output\"");
  }
  validate_animation(g, library, [&](const std::string& node, const std::string& at, const std::string& what) {
    error(K::Animation, node, at, what);
  });
  validate_exposed(g, library, [&](const std::string& node, const std::string& at, const std::string& what) {
    error(K::UnknownParam, node, at, what);
  });
  return out;
}

}  // namespace fx
