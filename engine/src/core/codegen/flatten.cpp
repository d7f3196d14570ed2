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

// `base`: the JSON pointer of this graph's root in the file ("" at the top, "/nodes/3/group"
// inside an inline group); `fixed`: inside a library group, the pointer of the group node that
// stands in the file for everything in it.
Level flatten_level(const Graph& g, const NodeLibrary& library, const std::string& base, const std::string& fixed) {
  Level level;
  level.graph.title = g.title;
  level.graph.description = g.description;
  level.graph.author = g.author;
  level.graph.output = g.output;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& node = g.nodes[i];
    const std::string pointer = fixed.empty() ? base + "/nodes/" + std::to_string(i) : fixed;
    const Group* group = group_of(node, library);
    if (!group) {
      level.graph.nodes.push_back(node);
      level.pointers.push_back(pointer);
      continue;
    }
    Level inner =
        flatten_level(group->graph, library, node.group ? pointer + "/group" : "", node.group ? fixed : pointer);
    std::unordered_map<std::string, size_t> at;
    for (size_t k = 0; k < inner.graph.nodes.size(); ++k) at.emplace(inner.graph.nodes[k].id, k);
    const std::string prefix = node.id + "/";
    auto prefixed = [&](std::vector<Endpoint> ends) {
      for (Endpoint& e : ends) e.node = prefix + e.node;
      return ends;
    };
    for (const GroupParam& gp : group->params) {
      std::vector<Endpoint> ends = targets(inner, gp.to);
      const Value* value = nullptr;
      if (auto it = node.params.find(gp.name); it != node.params.end()) value = &it->second;
      else if (gp.default_value) value = &*gp.default_value;
      if (value)
        for (const Endpoint& e : ends) inner.graph.nodes[at.at(e.node)].params[e.port] = *value;
      level.ports[node.id][gp.name] = prefixed(std::move(ends));
      level.params[node.id].insert(gp.name);
    }
    for (const GroupInput& in : group->inputs) {
      std::vector<Endpoint> ends;
      for (const Endpoint& t : in.to)
        for (const Endpoint& e : targets(inner, t)) ends.push_back(e);
      level.ports[node.id][in.name] = prefixed(std::move(ends));
    }
    level.outputs[node.id] = prefix + source(inner, group->graph.output);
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
  for (const Link& l : g.links)
    for (const Endpoint& to : targets(level, l.to))
      level.graph.links.push_back({{source(level, l.from.node), l.from.port}, to});
  return level;
}

}  // namespace

bool has_groups(const Graph& graph, const NodeLibrary& library) {
  for (const Node& n : graph.nodes)
    if (group_of(n, library)) return true;
  return false;
}

FlatGraph flatten_groups(const Graph& graph, const NodeLibrary& library) {
  Level level = flatten_level(graph, library, "", "");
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
