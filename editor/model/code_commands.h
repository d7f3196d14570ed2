// SPDX-License-Identifier: MIT
#pragma once
// The editor's code-node edits (fx/code_node.h), no window code: the add menu's three code
// entries, a new body (one undo step per editing burst: ReplaceGraph commands merge by node),
// and adding, changing or removing a float param. Each edit is checked with validate_graph
// before it is offered, so a command never makes the graph invalid.
#include <optional>
#include <string>
#include <vector>

#include "fx/code_node.h"
#include "model/editor_document.h"

namespace fx::editor {

// "Code (sdf)", "Code (fold)", "Code (colour)": pseudo node types (category "code") the add
// menu lists beside the library's; their output type is the port type they fit.
const std::vector<NodeDef>& code_menu_entries();
// If `entry` is one of them: `add` becomes the AddNode of a code node with its default body
// (type "code", a fresh id "code", "code_2", ...). Returns whether it was.
bool make_code_add(const NodeDef& entry, const EditorDocument& doc, AddNode& add);

// The node `id` (at the graph's top level) as a code node, or null.
const NodeDef* code_def_of(const EditorDocument& doc, const std::string& id);

// The graph with node `id`'s code definition replaced by `def`, checked with validate_graph;
// nullopt with `problem` set when the result would be invalid (a $param the body no longer
// declares, a default outside its range, ...). `merge_key` "code:<id>" merges a burst.
std::optional<ReplaceGraph> set_code_def(const EditorDocument& doc, const std::string& id, const NodeDef& def,
                                         const std::string& label, std::string& problem);
std::optional<ReplaceGraph> set_code_body(const EditorDocument& doc, const std::string& id, const std::string& body,
                                          std::string& problem);
// A float param: added (name, default, min, max), or removed (its value and any link into it
// go with it, like a deleted port's).
std::optional<ReplaceGraph> add_code_param(const EditorDocument& doc, const std::string& id, const ParamDef& param,
                                           std::string& problem);
std::optional<ReplaceGraph> remove_code_param(const EditorDocument& doc, const std::string& id, const std::string& name,
                                              std::string& problem);

}  // namespace fx::editor
