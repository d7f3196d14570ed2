#pragma once
// The editor's group edits (Ctrl+G, Ctrl+Alt+G, exposing params, Tab into a group, "save group as
// node"), each one ReplaceGraph command: one undo step like any edit, no window code. The graph
// work is the engine's (fx/group.h: group_nodes, ungroup_node).
#include <filesystem>
#include <string>
#include <vector>

#include "fx/group.h"
#include "model/editor_document.h"

namespace fx::editor {

// A place in the group hierarchy: the ids of the groups entered, outermost first ({} = the graph).
using GroupPath = std::vector<std::string>;

// The graph shown at `path` (the inner graph of each inline group in turn); null if the path no
// longer names inline groups (a group was ungrouped or deleted: the canvas goes back up).
const Graph* graph_at(const Graph& top, const GroupPath& path);
// `top` with the inner graph at `path` replaced by `inner` (the groups on the way copied, never
// changed in place: undo steps share them).
Graph with_graph_at(const Graph& top, const GroupPath& path, Graph inner);
// "graph > hybrid > box": the canvas's breadcrumb.
std::string breadcrumb(const GroupPath& path);

// Ctrl+G: the selection (in the graph at `path`) as one group with a fresh id ("group", ...).
// Throws std::invalid_argument with the reason (the output node, several outputs, nothing).
ReplaceGraph group_selection(const EditorDocument& doc, const GroupPath& path = {});
// Ctrl+Alt+G: group `id` (in the graph at `path`) back into its nodes.
ReplaceGraph ungroup(const EditorDocument& doc, const std::string& id, const GroupPath& path = {});
// The inspector's "expose" checkbox: inner `param` of group `id` exposed (default its current
// value) or not. The group node keeps its other values.
ReplaceGraph set_exposed(const EditorDocument& doc, const std::string& id, const Endpoint& param, bool exposed,
                         const GroupPath& path = {});

// "Save group as node": writes group `id` (at `path`) as `<folder>/<name>.json`, a group file the
// library reads as node type `name`, and returns the command that makes the node use it by name
// (with the file's hash recorded) once the library has been reloaded. Throws std::invalid_argument
// for a name that cannot be a node type, std::runtime_error when the file cannot be written.
ReplaceGraph save_group_as_node(const EditorDocument& doc, const std::string& id, const std::string& name,
                                const std::filesystem::path& folder, const GroupPath& path = {},
                                std::filesystem::path* written = nullptr);

}  // namespace fx::editor
