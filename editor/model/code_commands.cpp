// SPDX-License-Identifier: MIT
// Code-node edits as commands (model/code_commands.h).
#include "model/code_commands.h"

#include <algorithm>

#include "fx/graph_validation.h"

namespace fx::editor {

namespace {

NodeDef menu_entry(const char* name, PortType output, const char* doc) {
  NodeDef def;
  def.name = name;
  def.category = kCodeNodeType;
  def.output = output;
  def.doc = doc;
  return def;
}

// The first problem validate_graph finds in `g` that names node `id` (or any, if none does).
std::string first_problem(const Graph& g, const NodeLibrary& library, const std::string& id) {
  const auto problems = validate_graph(g, library);
  for (const Diagnostic& d : problems)
    if (d.node_id == id) return d.message;
  return problems.empty() ? "" : problems.front().to_string();
}

}  // namespace

const std::vector<NodeDef>& code_menu_entries() {
  static const std::vector<NodeDef> entries{
      menu_entry("Code (sdf)", PortType::Sdf, "A distance function written in GLSL in the inspector."),
      menu_entry("Code (fold)", PortType::Fold, "A fold step written in GLSL in the inspector."),
      menu_entry("Code (colour)", PortType::Color, "A surface colour written in GLSL in the inspector."),
  };
  return entries;
}

bool make_code_add(const NodeDef& entry, const EditorDocument& doc, AddNode& add) {
  const auto& entries = code_menu_entries();
  if (std::none_of(entries.begin(), entries.end(), [&](const NodeDef& e) { return &e == &entry; })) return false;
  add.type = kCodeNodeType;
  add.code = default_code_def(entry.output);
  add.id = doc.fresh_id(kCodeNodeType);
  return true;
}

const NodeDef* code_def_of(const EditorDocument& doc, const std::string& id) {
  const Node* n = doc.graph().find(id);
  return n && n->code ? n->code.get() : nullptr;
}

std::optional<ReplaceGraph> set_code_def(const EditorDocument& doc, const std::string& id, const NodeDef& def,
                                         const std::string& label, std::string& problem) {
  Graph g = doc.graph();
  Node* n = g.find(id);
  if (!n || !n->code) {
    problem = "no code node '" + id + "'";
    return std::nullopt;
  }
  n->code = std::make_shared<const NodeDef>(def);
  // Values and links of params the node no longer declares go, as a deleted port's links do.
  std::erase_if(n->params, [&](const auto& kv) { return !def.find_param(kv.first); });
  std::erase_if(g.links, [&](const Link& l) {
    return l.to.node == id && !def.find_param(l.to.port) && !def.find_input(l.to.port);
  });
  problem = first_problem(g, doc.library(), id);
  if (!problem.empty()) return std::nullopt;
  return ReplaceGraph{std::move(g), label + " " + id, "code:" + id};
}

namespace {

// Node `id`'s definition changed by `change` (a copy), as set_code_def's command; `merged`: the
// command merges with the next one for the node (a burst of typing), else it is its own step.
template <class Change>
std::optional<ReplaceGraph> edit_code_def(const EditorDocument& doc, const std::string& id, const std::string& label,
                                          bool merged, std::string& problem, Change change) {
  const NodeDef* def = code_def_of(doc, id);
  if (!def) {
    problem = "no code node '" + id + "'";
    return std::nullopt;
  }
  NodeDef next = *def;
  change(next);
  auto command = set_code_def(doc, id, next, label, problem);
  if (command && !merged) command->merge_key.clear();
  return command;
}

}  // namespace

std::optional<ReplaceGraph> set_code_body(const EditorDocument& doc, const std::string& id, const std::string& body,
                                          std::string& problem) {
  return edit_code_def(doc, id, "edit code", true, problem, [&](NodeDef& def) { def.instance_glsl = body; });
}

std::optional<ReplaceGraph> add_code_param(const EditorDocument& doc, const std::string& id, const ParamDef& param,
                                           std::string& problem) {
  return edit_code_def(doc, id, "add param " + param.name + " to", false, problem,
                       [&](NodeDef& def) { def.params.push_back(param); });
}

std::optional<ReplaceGraph> remove_code_param(const EditorDocument& doc, const std::string& id, const std::string& name,
                                              std::string& problem) {
  return edit_code_def(doc, id, "remove param " + name + " from", false, problem, [&](NodeDef& def) {
    std::erase_if(def.params, [&](const ParamDef& p) { return p.name == name; });
  });
}

}  // namespace fx::editor
