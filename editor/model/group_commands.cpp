// SPDX-License-Identifier: MIT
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
  const std::filesystem::path file = folder / (name + ".json");
  // A saved type is never overwritten from here: graphs record its hash, and a changed file
  // would make them refuse to load.
  if (doc.library().find(name)) throw std::invalid_argument("a node type '" + name + "' exists already");
  if (std::error_code ec; std::filesystem::exists(file, ec))
    throw std::invalid_argument(file.string() + " exists already");
  std::filesystem::create_directories(folder);
  save_group_file(group, file);
  if (written) *written = file;
  Node& node = *g.find(id);
  node.group.reset();
  node.type = name;
  node.group_hash = group_hash(group);
  return {with_graph_at(doc.graph(), path, std::move(g)), "use group file " + name};
}

ReplaceGraph edit_exposed(const EditorDocument& doc, const std::string& id, const std::string& name,
                          const GroupParam& updated, const GroupPath& path) {
  Graph g = graph_or_throw(doc.graph(), path);
  auto group = std::make_shared<Group>(inline_group(g, id));
  auto it =
      std::find_if(group->params.begin(), group->params.end(), [&](const GroupParam& p) { return p.name == name; });
  if (it == group->params.end()) throw std::invalid_argument("group '" + id + "' exposes no param '" + name + "'");
  Node& node = *g.find(id);
  if (updated.name != name) {
    if (!is_identifier_safe(updated.name) || updated.name == "out")
      throw std::invalid_argument("'" + updated.name + "' cannot be a param name: 1-64 letters, digits or _");
    const bool taken = std::any_of(group->params.begin(), group->params.end(),
                                   [&](const GroupParam& p) { return p.name == updated.name; }) ||
                       std::any_of(group->inputs.begin(), group->inputs.end(),
                                   [&](const GroupInput& p) { return p.name == updated.name; });
    if (taken) throw std::invalid_argument("group '" + id + "' already has a port or param '" + updated.name + "'");
    if (auto v = node.params.find(name); v != node.params.end()) {
      node.params[updated.name] = v->second;
      node.params.erase(name);
    }
  }
  if (updated.range && (*updated.range)[0] >= (*updated.range)[1])
    throw std::invalid_argument("the range of '" + updated.name + "' needs min < max");
  const Endpoint target = it->to;
  *it = updated;
  it->to = target;
  node.group = std::move(group);
  return {with_graph_at(doc.graph(), path, std::move(g)), "edit exposed " + id + "." + updated.name};
}

bool GroupScope::enter(EditorDocument& top, const std::string& id) {
  const Graph* shown = graph_at(top.graph(), path_);
  const Node* n = shown ? shown->find(id) : nullptr;
  if (!n || !n->group) return false;
  path_.push_back(id);
  selection.clear();
  return true;
}

void GroupScope::leave(EditorDocument& top, size_t depth) {
  if (depth >= path_.size()) return;
  const std::string left = path_[depth];
  path_.resize(depth);
  if (path_.empty()) top.select_only(left);
  else selection = {left};
}

std::unique_ptr<EditorDocument> GroupScope::open(const EditorDocument& top) {
  while (!path_.empty() && !graph_at(top.graph(), path_)) path_.pop_back();
  if (path_.empty()) return nullptr;
  auto inner = std::make_unique<EditorDocument>(top.library(), *graph_at(top.graph(), path_));
  std::erase_if(selection, [&](const std::string& id) { return !inner->graph().find(id); });
  inner->selection = selection;
  return inner;
}

namespace {
// The inner document's merge key for the edits that merge (a node drag, a slider drag), so a
// drag inside a group stays one undo step.
std::string inner_merge_key(const GroupPath& path, const Command& c) {
  std::string key = "group:" + breadcrumb(path) + ":";
  if (auto* s = std::get_if<SetParam>(&c)) return key + "param:" + s->node + "." + s->param;
  if (auto* m = std::get_if<MoveNodes>(&c)) {
    for (const auto& id : m->ids) key += id + ",";
    return key + "move";
  }
  if (auto* a = std::get_if<SetAnimation>(&c)) return a->merge_key.empty() ? "" : key + a->merge_key;
  return "";
}
}  // namespace

std::optional<ReplaceGraph> GroupScope::lift(const EditorDocument& top, EditorDocument& inner,
                                             const std::vector<Command>& commands, bool merge,
                                             const std::string& label) {
  selection = inner.selection;
  if (commands.empty()) return std::nullopt;
  const Graph before = inner.graph();
  const long revision = inner.revision();
  if (!label.empty() && commands.size() > 1) inner.apply_group(commands, label);
  else
    for (const auto& c : commands) inner.apply(c, merge);
  selection = inner.selection;
  if (inner.revision() == revision) return std::nullopt;
  if (!before.output.empty() && !inner.graph().find(before.output))
    throw std::invalid_argument("'" + before.output + "' is the group's output: ungroup (Ctrl+Alt+G) to delete it");
  std::string what = !label.empty() && commands.size() > 1 ? label : command_label(commands.back());
  ReplaceGraph r{with_graph_at(top.graph(), path_, inner.graph()), what + " in " + path_.back(), ""};
  if (merge && commands.size() == 1) r.merge_key = inner_merge_key(path_, commands.front());
  return r;
}

std::string GroupScope::show(EditorDocument& top, const std::string& node_path) {
  GroupPath groups;
  std::string rest = node_path;
  for (size_t at; (at = rest.find('/')) != std::string::npos; rest = rest.substr(at + 1))
    groups.push_back(rest.substr(0, at));
  const Graph* g = graph_at(top.graph(), groups);
  if (!g || !g->find(rest)) return "";
  path_ = groups;
  if (path_.empty()) top.select_only(rest);
  else selection = {rest};
  return rest;
}

}  // namespace fx::editor
