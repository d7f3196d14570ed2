// The editor's group edits as ReplaceGraph commands (group_commands.h).
#include "model/group_commands.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace fx::editor {

namespace {

const Group& inline_group(const Graph& g, const std::string& id) {
  const Node* n = g.find(id);
  if (!n || !n->group) throw std::invalid_argument("'" + id + "' is not a group made in this graph");
  return *n->group;
}

const Graph& graph_or_throw(const Graph& top, const GroupPath& path) {
  const Graph* g = graph_at(top, path);
  if (!g) throw std::invalid_argument("the group " + breadcrumb(path) + " no longer exists");
  return *g;
}

// Runs an engine group edit, its InputError worded for the status line.
template <typename F>
Graph engine_edit(F&& edit) {
  try {
    return edit();
  } catch (const InputError& e) {
    throw std::invalid_argument(e.diagnostics().empty() ? "cannot group" : e.diagnostics().front().message);
  }
}

}  // namespace

const Graph* graph_at(const Graph& top, const GroupPath& path) {
  const Graph* g = &top;
  for (const std::string& id : path) {
    const Node* n = g->find(id);
    if (!n || !n->group) return nullptr;
    g = &n->group->graph;
  }
  return g;
}

Graph with_graph_at(const Graph& top, const GroupPath& path, Graph inner) {
  if (path.empty()) return inner;
  Graph parent = graph_or_throw(top, {path.begin(), path.end() - 1});
  Node* n = parent.find(path.back());
  auto group = std::make_shared<Group>(*n->group);
  group->graph = std::move(inner);
  n->group = std::move(group);
  return with_graph_at(top, {path.begin(), path.end() - 1}, std::move(parent));
}

std::string breadcrumb(const GroupPath& path) {
  std::string out = "graph";
  for (const std::string& id : path) out += " > " + id;
  return out;
}

ReplaceGraph group_selection(const EditorDocument& doc, const GroupPath& path) {
  const Graph& g = graph_or_throw(doc.graph(), path);
  std::vector<std::string> ids;
  for (const Node& n : g.nodes)
    if (doc.selection.count(n.id)) ids.push_back(n.id);
  std::string id = "group";
  for (int k = 2; g.find(id); ++k) id = "group_" + std::to_string(k);
  Graph grouped = engine_edit([&] { return group_nodes(g, ids, id); });
  return {with_graph_at(doc.graph(), path, std::move(grouped)), "group " + std::to_string(ids.size()) + " nodes"};
}

ReplaceGraph ungroup(const EditorDocument& doc, const std::string& id, const GroupPath& path) {
  const Graph& g = graph_or_throw(doc.graph(), path);
  Graph flat = engine_edit([&] { return ungroup_node(g, id, doc.library()); });
  return {with_graph_at(doc.graph(), path, std::move(flat)), "ungroup " + id};
}

ReplaceGraph set_exposed(const EditorDocument& doc, const std::string& id, const Endpoint& param, bool exposed,
                         const GroupPath& path) {
  Graph g = graph_or_throw(doc.graph(), path);
  auto group = std::make_shared<Group>(inline_group(g, id));
  Node& node = *g.find(id);
  auto it =
      std::find_if(group->params.begin(), group->params.end(), [&](const GroupParam& p) { return p.to == param; });
  if (exposed && it == group->params.end()) {
    const Node* inner = group->graph.find(param.node);
    if (!inner) throw std::invalid_argument("no node '" + param.node + "' in group '" + id + "'");
    std::set<std::string> names{"out"};
    for (const auto& in : group->inputs) names.insert(in.name);
    for (const auto& p : group->params) names.insert(p.name);
    std::string name = names.count(param.port) ? param.node + "_" + param.port : param.port;
    for (int k = 2; names.count(name); ++k) name = param.port + "_" + std::to_string(k);
    GroupParam p{name, param, "", std::nullopt, std::nullopt};
    if (auto v = inner->params.find(param.port); v != inner->params.end()) p.default_value = v->second;
    group->params.push_back(std::move(p));
  } else if (!exposed && it != group->params.end()) {
    // The group node's value goes back into the inner node, so the picture does not change.
    if (auto v = node.params.find(it->name); v != node.params.end()) {
      group->graph.find(param.node)->params[param.port] = v->second;
      node.params.erase(v);
    } else if (it->default_value) {
      group->graph.find(param.node)->params[param.port] = *it->default_value;
    }
    group->params.erase(it);
  }
  node.group = std::move(group);
  return {with_graph_at(doc.graph(), path, std::move(g)),
          std::string(exposed ? "expose " : "hide ") + param.node + "." + param.port};
}

ReplaceGraph save_group_as_node(const EditorDocument& doc, const std::string& id, const std::string& name,
                                const std::filesystem::path& folder, const GroupPath& path,
                                std::filesystem::path* written) {
  if (!is_identifier_safe(name) || name == kInlineGroupType)
    throw std::invalid_argument("'" + name + "' cannot be a node type: 1-64 letters, digits or _, not \"group\"");
  Graph g = graph_or_throw(doc.graph(), path);
  Group group = inline_group(g, id);
  group.name = name;
  if (group.category.empty()) group.category = "group";
  std::filesystem::create_directories(folder);
  const std::filesystem::path file = folder / (name + ".json");
  save_group_file(group, file);
  if (written) *written = file;
  Node& node = *g.find(id);
  node.group.reset();
  node.type = name;
  node.group_hash = group_hash(group);
  return {with_graph_at(doc.graph(), path, std::move(g)), "use group file " + name};
}

}  // namespace fx::editor
