// SPDX-License-Identifier: MIT
#pragma once
// The editor's group edits (Ctrl+G, Ctrl+Alt+G, exposing params, Tab into a group, "save group as
// node"), each one ReplaceGraph command: one undo step like any edit, no window code. The graph
// work is the engine's (fx/group.h: group_nodes, ungroup_node).
#include <filesystem>
#include <memory>
#include <set>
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
// for a name that cannot be a node type or is taken (a library type, an existing file: a saved
// group is never overwritten, graphs record its hash), std::runtime_error (filesystem_error
// included) when the file cannot be written.
ReplaceGraph save_group_as_node(const EditorDocument& doc, const std::string& id, const std::string& name,
                                const std::filesystem::path& folder, const GroupPath& path = {},
                                std::filesystem::path* written = nullptr);

// The inspector's fields of an exposed param: param `name` of group `id` (at `path`) renamed,
// re-ranged or re-documented as `updated` (its target stays). The group node's value follows a
// rename. Throws std::invalid_argument for a name that is taken or cannot be a param name.
ReplaceGraph edit_exposed(const EditorDocument& doc, const std::string& id, const std::string& name,
                          const GroupParam& updated, const GroupPath& path = {});

// Where the canvas and the inspector are in the group hierarchy (Tab enters a group, Tab / Esc /
// the breadcrumb leave it). Inside a group they work on a document over the inner graph, with
// its own selection; what they do there is applied to it and leaves as ONE ReplaceGraph on the
// top document (with_graph_at), so every edit inside is one undo step of the file's document
// and undo / redo work as anywhere.
class GroupScope {
 public:
  const GroupPath& path() const { return path_; }
  bool inside() const { return !path_.empty(); }
  // Enters inline group `id` of the graph now shown; false (and nothing changes) when `id` is
  // not an inline group there (a library group is edited by ungrouping it).
  bool enter(EditorDocument& top, const std::string& id);
  // Up to `depth` groups deep (0: the graph); the group left there becomes the selection.
  void leave(EditorDocument& top, size_t depth);
  // The document over the graph at path() (its selection and focused param carried from the
  // last frame), or null at the top. A path that no longer exists (undo of the group, ungroup)
  // goes up to the deepest part that does.
  std::unique_ptr<EditorDocument> open(const EditorDocument& top);
  // After a frame: keeps `inner`'s selection and applies `commands` to it (one step, or merged,
  // or all as one step when `label` is set: the canvas's result), returning the top document's
  // command (nullopt when nothing changed). Throws std::invalid_argument (the inner document's
  // refusal, or an edit that would delete the group's output node).
  std::optional<ReplaceGraph> lift(const EditorDocument& top, EditorDocument& inner,
                                   const std::vector<Command>& commands, bool merge, const std::string& label = "");
  // A problem's node path ("hybrid/fold1"): enters the groups on the way and selects the node
  // inside. Returns the inner id, or "" when the path does not name a node.
  std::string show(EditorDocument& top, const std::string& node_path);
  // The inner selection (what open() gives the inner document).
  std::set<std::string> selection;

 private:
  GroupPath path_;
};

}  // namespace fx::editor
