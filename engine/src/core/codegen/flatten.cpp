// SPDX-License-Identifier: MIT
// The flatten pass: every group node (inline or a library group) replaced by its inner nodes,
// before the other passes (docs/architecture.md, "The passes"). Inner nodes take their path as
// id ("hybrid/fold1"), so later passes' diagnostics and the shader's line map name the path and
// assign_names makes `n_hybrid_fold1` of it.
#include <map>
#include <set>
#include <unordered_map>

#include "fx/codegen_passes.h"
#include "fx/group.h"

namespace fx::passes {

namespace {

// One graph level flattened: its groups' ports (and exposed params) as the flat ends they stand
// for, and each group's output as the flat node that makes it.
struct Level {
  Graph graph;
  std::vector<std::string> pointers;
  std::map<std::string, std::map<std::string, std::vector<Endpoint>>> ports;
  std::map<std::string, std::set<std::string>> params;  // group id -> its exposed param names
  std::map<std::string, std::string> outputs;
};

std::vector<Endpoint> targets(const Level& level, const Endpoint& e) {
  auto group = level.ports.find(e.node);
  if (group == level.ports.end()) return {e};
  auto port = group->second.find(e.port);
  return port == group->second.end() ? std::vector<Endpoint>{} : port->second;
}

std::string source(const Level& level, const std::string& id) {
  auto it = level.outputs.find(id);
  return it == level.outputs.end() ? id : it->second;
}

// The inner level of `group` (the node `node` of this level) merged into `level`:
// its nodes and links prefixed with the node's id, its exposed params set, its ports and output
// recorded for the links of this level.
void merge_group(Level& level, Level inner, const Node& node, const Group& group) {
  std::unordered_map<std::string, size_t> at;
  for (size_t k = 0; k < inner.graph.nodes.size(); ++k) at.emplace(inner.graph.nodes[k].id, k);
  const std::string prefix = node.id + "/";
  auto prefixed = [&](std::vector<Endpoint> ends) {
    for (Endpoint& e : ends) e.node = prefix + e.node;
    return ends;
  };
  for (const GroupParam& gp : group.params) {
    std::vector<Endpoint> ends = targets(inner, gp.to);
    const Value* value = nullptr;
    if (auto it = node.params.find(gp.name); it != node.params.end()) value = &it->second;
    else if (gp.default_value) value = &*gp.default_value;
    if (value)
      for (const Endpoint& e : ends)
        if (auto k = at.find(e.node); k != at.end()) inner.graph.nodes[k->second].params[e.port] = *value;
    level.ports[node.id][gp.name] = prefixed(std::move(ends));
    level.params[node.id].insert(gp.name);
  }
  for (const GroupInput& in : group.inputs) {
    std::vector<Endpoint> ends;
    for (const Endpoint& t : in.to)
      for (const Endpoint& e : targets(inner, t)) ends.push_back(e);
    level.ports[node.id][in.name] = prefixed(std::move(ends));
  }
  level.outputs[node.id] = prefix + source(inner, group.graph.output);
  for (size_t k = 0; k < inner.graph.nodes.size(); ++k) {
    Node n = std::move(inner.graph.nodes[k]);
    n.id = prefix + n.id;
    level.graph.nodes.push_back(std::move(n));
    level.pointers.push_back(std::move(inner.pointers[k]));
  }
  for (Link l : inner.graph.links) {
    l.from.node = prefix + l.from.node;
    l.to.node = prefix + l.to.node;
    level.graph.links.push_back(std::move(l));
  }
}

// One graph level being flattened. `base`: the JSON pointer of this graph's root in the file
// ("" at the top, "/nodes/3/group" inside an inline group); `fixed`: inside a library group, the
// pointer of the group node that stands in the file for everything in it; `library_type`: the
// library group this level expands ("" for the top and inline groups), for the cycle check.
struct Frame {
  const Graph* graph;
  std::string base, fixed, library_type;
  Level level;
  size_t next = 0;  // the node of `graph` to place next (a group: its inner level is above)
};

std::string pointer_of(const Frame& f, size_t i) {
  return f.fixed.empty() ? f.base + "/nodes/" + std::to_string(i) : f.fixed;
}

// What the nesting looks like where it went wrong: the node types on the way (library groups by
// type, inline ones by id; the last is the group being entered), the middle elided past a few.
std::string nesting_path(const std::vector<Frame>& stack) {
  std::vector<std::string> names;
  for (const Frame& f : stack) {
    const Node& n = f.graph->nodes[f.next];
    names.push_back(n.group ? n.id : n.type);
  }
  std::string out;
  for (size_t k = 0; k < names.size(); ++k) {
    if (names.size() > 8 && k == 3) {
      out += " > ... (" + std::to_string(names.size() - 6) + " more)";
      k = names.size() - 4;
      continue;
    }
    out += (k ? " > " : "") + names[k];
  }
  return out;
}

// Every level flattened with an explicit stack (no recursion: a chain of group files as deep as
// kMaxGroupDepth costs no stack), the inner level of a group merged into its parent when done.
Level flatten_all(const Graph& top, const NodeLibrary& library) {
  std::vector<Frame> stack;
  stack.push_back({&top, "", "", "", {}, 0});
  auto start_level = [](Frame& f) {
    f.level.graph.title = f.graph->title;
    f.level.graph.description = f.graph->description;
    f.level.graph.author = f.graph->author;
    f.level.graph.output = f.graph->output;
  };
  start_level(stack.back());
  for (;;) {
    Frame& f = stack.back();
    if (f.next == f.graph->nodes.size()) {
      for (const Link& l : f.graph->links)
        for (const Endpoint& to : targets(f.level, l.to))
          f.level.graph.links.push_back({{source(f.level, l.from.node), l.from.port}, to});
      if (stack.size() == 1) return std::move(f.level);
      Level inner = std::move(f.level);
      stack.pop_back();
      Frame& parent = stack.back();
      const Node& node = parent.graph->nodes[parent.next];
      merge_group(parent.level, std::move(inner), node, *group_of(node, library));
      ++parent.next;
      continue;
    }
    const Node& node = f.graph->nodes[f.next];
    const std::string pointer = pointer_of(f, f.next);
    const Group* group = group_of(node, library);
    if (!group) {
      f.level.graph.nodes.push_back(node);
      f.level.pointers.push_back(pointer);
      ++f.next;
      continue;
    }
    // Where it goes wrong, the diagnostic names the top-level node and its place in the file.
    const Node& top_node = stack.front().graph->nodes[stack.front().next];
    const std::string top_pointer = pointer_of(stack.front(), stack.front().next);
    if (!node.group) {
      for (const Frame& outer : stack)
        if (outer.library_type == node.type) {
          const NodeDef* def = library.find(node.type);
          throw InputError({{"", 0, 0, top_node.id, top_pointer,
                             "group '" + node.type + "' contains itself (" + nesting_path(stack) + ")" +
                                 (def && !def->source_path.empty() ? ": see " + def->source_path : ""),
                             DiagnosticKind::Cycle}});
        }
    }
    if (stack.size() > static_cast<size_t>(kMaxGroupDepth)) {
      throw InputError(
          {{"", 0, 0, top_node.id, top_pointer,
            "groups nest more than " + std::to_string(kMaxGroupDepth) + " levels deep here (" + nesting_path(stack) +
                "); a graph may nest groups " + std::to_string(kMaxGroupDepth) + " levels at most",
            DiagnosticKind::Structure}});
    }
    Frame inner{&group->graph,
                node.group ? pointer + "/group" : "",
                node.group ? f.fixed : pointer,
                node.group ? "" : node.type,
                {},
                0};
    stack.push_back(std::move(inner));  // `f` and `node` are not used past this point
    start_level(stack.back());
  }
}

}  // namespace

bool has_groups(const Graph& graph, const NodeLibrary& library) {
  for (const Node& n : graph.nodes)
    if (group_of(n, library)) return true;
  return false;
}

FlatGraph flatten_groups(const Graph& graph, const NodeLibrary& library) {
  Level level = flatten_all(graph, library);
  FlatGraph flat;
  flat.pointers = std::move(level.pointers);
  for (const auto& [group, names] : level.params)
    for (const std::string& name : names)
      for (const Endpoint& e : level.ports[group][name]) flat.exposed[{e.node, e.port}] = {group, name};
  if (graph.animation) {
    // A track on a group's exposed param animates the inner param it stands for.
    Animation animation = *graph.animation;
    animation.tracks.clear();
    for (const AnimationTrack& track : graph.animation->tracks)
      for (const Endpoint& e : targets(level, {track.node, track.param})) {
        AnimationTrack t = track;
        t.node = e.node;
        t.param = e.port;
        animation.tracks.push_back(std::move(t));
      }
    level.graph.animation = std::move(animation);
  }
  flat.graph = std::move(level.graph);
  return flat;
}

}  // namespace fx::passes
