// SPDX-License-Identifier: MIT
// Making and undoing groups on a graph (fx/group.h): what the editor's Ctrl+G and Ctrl+Alt+G do,
// kept in the core so that tests and tools group graphs the same way.
#include <algorithm>
#include <map>
#include <set>
#include <unordered_set>

#include "fx/group.h"

namespace fx {

namespace {

[[noreturn]] void refuse(const std::string& node, const std::string& message) {
  throw InputError({{"", 0, 0, node, "", message, DiagnosticKind::Structure}});
}

// `base`, or base_2, base_3, ... : the first not in `taken` (which then holds it).
std::string fresh_name(const std::string& base, std::set<std::string>& taken) {
  std::string name = base;
  for (int k = 2; taken.count(name); ++k) name = base + "_" + std::to_string(k);
  taken.insert(name);
  return name;
}

}  // namespace

Graph group_nodes(const Graph& graph, const std::vector<std::string>& ids, const std::string& group_id,
                  const std::vector<Endpoint>& expose) {
  const std::set<std::string> inside(ids.begin(), ids.end());
  if (inside.empty()) refuse("", "select the nodes to group");
  if (graph.find(group_id) && !inside.count(group_id)) refuse(group_id, "id '" + group_id + "' is taken");
  if (inside.count(graph.output)) refuse(graph.output, "the output node cannot go into a group");
  for (const std::string& id : inside)
    if (!graph.find(id)) refuse(id, "no node '" + id + "' to group");
  auto group = std::make_shared<Group>();
  Node node;
  node.id = group_id;
  node.type = kInlineGroupType;
  Graph out;
  out.title = graph.title;
  out.description = graph.description;
  out.author = graph.author;
  out.output = graph.output;
  std::array<double, 2> mean{0, 0};
  for (const Node& n : graph.nodes) {
    if (!inside.count(n.id)) {
      out.nodes.push_back(n);
      continue;
    }
    if (group->graph.nodes.empty()) out.nodes.push_back({});  // the group's place: the first grouped node's
    group->graph.nodes.push_back(n);
    mean[0] += n.position[0] / static_cast<double>(inside.size());
    mean[1] += n.position[1] / static_cast<double>(inside.size());
  }
  node.position = mean;
  // The one inner node whose out leaves the group is its output (or the one whose out nothing
  // inside uses, when nothing leaves).
  std::set<std::string> leaving, used_inside;
  for (const Link& l : graph.links) {
    if (inside.count(l.from.node) && !inside.count(l.to.node)) leaving.insert(l.from.node);
    if (inside.count(l.from.node) && inside.count(l.to.node)) used_inside.insert(l.from.node);
  }
  if (leaving.empty())
    for (const std::string& id : inside)
      if (!used_inside.count(id)) leaving.insert(id);
  if (leaving.size() != 1)
    refuse(group_id, "a group has one output, and " + std::to_string(leaving.size()) +
                         " of the selected nodes feed nodes outside it: group a chain that ends in one node");
  group->graph.output = *leaving.begin();
  std::set<std::string> names{"out"};
  std::map<std::string, size_t> port_of_source;  // outside node -> its input port
  for (const Link& l : graph.links) {
    const bool from_in = inside.count(l.from.node), to_in = inside.count(l.to.node);
    if (from_in && to_in) {
      group->graph.links.push_back(l);
    } else if (to_in) {  // a crossing link in: one port per outside source
      auto [it, fresh] = port_of_source.try_emplace(l.from.node, group->inputs.size());
      if (fresh) {
        group->inputs.push_back({fresh_name(l.to.port, names), {}, ""});
        out.links.push_back({l.from, {group_id, group->inputs.back().name}});
      }
      group->inputs[it->second].to.push_back(l.to);
    } else if (from_in) {
      out.links.push_back({{group_id, "out"}, l.to});
    } else {
      out.links.push_back(l);
    }
  }
  // Exposed params, and every animated param of a grouped node (its track moves to the group).
  std::vector<Endpoint> exposed = expose;
  if (graph.animation)
    for (const AnimationTrack& t : graph.animation->tracks)
      if (inside.count(t.node) && std::find(exposed.begin(), exposed.end(), Endpoint{t.node, t.param}) == exposed.end())
        exposed.push_back({t.node, t.param});
  std::map<std::pair<std::string, std::string>, std::string> exposed_as;
  for (const Endpoint& e : exposed) {
    if (!inside.count(e.node)) refuse(e.node, "cannot expose '" + e.node + "." + e.port + "': not in the group");
    GroupParam p{names.count(e.port) ? fresh_name(e.node + "_" + e.port, names) : fresh_name(e.port, names), e, "",
                 std::nullopt, std::nullopt};
    const Node* inner = group->graph.find(e.node);
    if (auto it = inner->params.find(e.port); it != inner->params.end()) p.default_value = it->second;
    exposed_as[{e.node, e.port}] = p.name;
    group->params.push_back(std::move(p));
  }
  if (graph.animation) {
    out.animation = *graph.animation;
    for (AnimationTrack& t : out.animation->tracks)
      if (auto it = exposed_as.find({t.node, t.param}); it != exposed_as.end()) {
        t.node = group_id;
        t.param = it->second;
      }
  }
  node.group = std::move(group);
  for (Node& n : out.nodes)
    if (n.id.empty()) n = std::move(node);
  return out;
}

Graph ungroup_node(const Graph& graph, const std::string& group_id, const NodeLibrary& library) {
  const Node* gnode = graph.find(group_id);
  if (!gnode) refuse(group_id, "no node '" + group_id + "'");
  const Group* group = group_of(*gnode, library);
  if (!group) refuse(group_id, "node '" + group_id + "' is not a group");
  // Inner ids stay as they are where the outer graph leaves them free, else group_inner.
  std::set<std::string> taken;
  for (const Node& n : graph.nodes)
    if (n.id != group_id) taken.insert(n.id);
  std::map<std::string, std::string> id_of;
  for (const Node& n : group->graph.nodes)
    id_of[n.id] = taken.count(n.id) ? fresh_name(group_id + "_" + n.id, taken) : fresh_name(n.id, taken);
  std::array<double, 2> mean{0, 0};
  for (const Node& n : group->graph.nodes)
    for (int k = 0; k < 2; ++k) mean[k] += n.position[k] / static_cast<double>(group->graph.nodes.size());
  Graph out = graph;
  out.nodes.clear();
  out.links.clear();
  for (const Node& n : graph.nodes) {
    if (n.id != group_id) {
      out.nodes.push_back(n);
      continue;
    }
    for (Node inner : group->graph.nodes) {
      inner.id = id_of[inner.id];
      for (int k = 0; k < 2; ++k) inner.position[k] += gnode->position[k] - mean[k];
      out.nodes.push_back(std::move(inner));
    }
  }
  for (const GroupParam& p : group->params) {
    const Value* value = nullptr;
    if (auto it = gnode->params.find(p.name); it != gnode->params.end()) value = &it->second;
    else if (p.default_value) value = &*p.default_value;
    if (value) out.find(id_of[p.to.node])->params[p.to.port] = *value;
  }
  auto inner_end = [&](const Endpoint& e) { return Endpoint{id_of[e.node], e.port}; };
  for (const Link& l : graph.links) {
    Endpoint from = l.from.node == group_id ? Endpoint{id_of[group->graph.output], "out"} : l.from;
    if (l.to.node != group_id) {
      out.links.push_back({from, l.to});
      continue;
    }
    for (const GroupInput& in : group->inputs)
      if (in.name == l.to.port)
        for (const Endpoint& t : in.to) out.links.push_back({from, inner_end(t)});
    for (const GroupParam& p : group->params)
      if (p.name == l.to.port) out.links.push_back({from, inner_end(p.to)});
  }
  for (const Link& l : group->graph.links) out.links.push_back({inner_end(l.from), inner_end(l.to)});
  if (out.animation)
    for (AnimationTrack& t : out.animation->tracks)
      if (t.node == group_id)
        for (const GroupParam& p : group->params)
          if (p.name == t.param) {
            t.node = id_of[p.to.node];
            t.param = p.to.port;
          }
  return out;
}

}  // namespace fx
