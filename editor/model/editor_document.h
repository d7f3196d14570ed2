// SPDX-License-Identifier: MIT
#pragma once
// The editor's document: a graph, its file, the selection, and every edit as a command with
// undo/redo. No window code: the canvas and the inspector turn user input into commands and the
// document applies them (the imnodes way), so tests drive it directly.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::editor {

// ---- commands: plain data, produced by the UI, applied by EditorDocument::apply.
struct AddNode {
  std::string type;
  std::array<double, 2> position{0.0, 0.0};
  std::string id;                         // "" = a fresh id made from the type
  std::shared_ptr<const NodeDef> code{};  // a code node's definition (type "code", fx/code_node.h)
  bool free_space = false;                // moved on from `position` to where it overlaps no node (the canvas)
};
struct DeleteNodes {
  std::vector<std::string> ids;  // their links go too
};
struct MoveNodes {
  std::vector<std::string> ids;
  std::array<double, 2> delta{0.0, 0.0};
};
struct Connect {
  Endpoint from;  // an output ("node", "out")
  Endpoint to;    // an input port or a param; an existing link into it is replaced
};
struct Disconnect {
  Link link;
};
struct SetParam {
  std::string node;
  std::string param;
  Value value;
};
struct ResetParam {  // back to the node type's default
  std::string node;
  std::string param;
};
struct DuplicateNodes {
  std::vector<std::string> ids;  // links among them are copied; the copies become the selection
  std::array<double, 2> offset{40.0, 40.0};
  bool free_space = false;  // moved on from there to where they overlap no node (the canvas)
};
struct Paste {
  std::string clipboard;  // text from copy_selection()
  std::array<double, 2> offset{40.0, 40.0};
  // The canvas's paste: the block centred here (canvas units; the view's centre), then moved on
  // to where it overlaps no node. Unset: the clipboard's positions plus `offset`, as they are.
  std::optional<std::array<double, 2>> centre_at{};
  bool free_space = false;
};
// The view: the render node's camera_position / camera_target. The viewer sends one when a camera
// gesture (an orbit drag, a fly, wheel steps) ends, with merge, so a burst of moves is one step.
struct SetCamera {
  std::array<double, 3> position{0.0, 0.0, 0.0};
  std::array<double, 3> target{0.0, 0.0, 0.0};
  // Read from the graph's camera_up (graph_camera) for the viewer's orbit and fly; put_camera
  // leaves camera_up as it is: the viewer moves the camera, it never rolls it.
  std::array<double, 3> up{0.0, 1.0, 0.0};
  bool operator==(const SetCamera&) const = default;
};
struct ReplaceGraph {  // hot reload of an external edit, open: undoable like any edit
  Graph graph;
  std::string label = "reload";
  std::string merge_key{};  // edits with the same key merge (a drag inside a group, the keystrokes of one code edit)
};
// A keyframe edit (model/keyframe_edits.h builds them): the graph's animation section after it.
struct SetAnimation {
  std::optional<Animation> animation;
  std::string label = "keys";
  std::string merge_key;  // edits with the same key merge (dragging a key, an animated slider)
};
// The graph's own text: the inspector's title, description and author fields (typing merges into
// one step per field).
struct SetGraphInfo {
  std::string title, description, author;
};
// A node's new id (F2 on the canvas): its links, the output, animation tracks, exposed params and
// the selection follow it. Refused when the id is not identifier-safe, is taken, or would add any
// problem validate_graph reports.
struct RenameNode {
  std::string from, to;
};
using Command = std::variant<AddNode, DeleteNodes, MoveNodes, Connect, Disconnect, SetParam, ResetParam, DuplicateNodes,
                             Paste, SetCamera, ReplaceGraph, SetAnimation, SetGraphInfo, RenameNode>;

std::string command_label(const Command& command);

// What an edit changed, so the viewer does the least work: a param only sets a uniform, a
// topology change regenerates the shader, a layout change redraws the canvas, a camera change
// only moves the view. None: the edit changed nothing and made no undo step.
enum class Change { None = 0, Layout = 1, Params = 2, Topology = 4, Camera = 8 };
inline Change operator|(Change a, Change b) { return Change(int(a) | int(b)); }
inline bool has(Change set, Change bit) { return (int(set) & int(bit)) != 0; }

// Why a link may not be made (empty reason = allowed). Uses the engine's validate_graph, so the
// editor refuses exactly what the loader and the code generator would refuse.
struct ConnectCheck {
  bool ok = false;
  std::string reason;
  std::optional<Link> replaces;  // the link now into `to`, which the connect would remove
};

class EditorDocument {
 public:
  explicit EditorDocument(const NodeLibrary& library, Graph graph = {}, std::filesystem::path path = {});

  const Graph& graph() const { return graph_; }
  const NodeLibrary& library() const { return *library_; }
  const std::filesystem::path& path() const { return path_; }
  void set_path(std::filesystem::path path) { path_ = std::move(path); }

  // Applies one edit as one undo step. Throws std::invalid_argument with a message for the user
  // (unknown node, refused link, bad clipboard) and leaves the graph unchanged. `merge` folds the
  // edit into the previous step when both have the same target (a slider or node drag in progress,
  // camera moves). Paste refuses anything that would add a problem validate_graph reports.
  Change apply(const Command& command, bool merge = false);
  // Several edits as ONE undo step (drop a link on empty space: add node + connect).
  Change apply_group(const std::vector<Command>& commands, const std::string& label);

  bool can_undo() const { return cursor_ > 0; }
  bool can_redo() const { return cursor_ < history_.size(); }
  std::string undo_label() const;
  std::string redo_label() const;
  Change undo();
  Change redo();
  // Ends merging: the next slider drag starts a new undo step.
  void seal() { sealed_ = true; }

  // Unsaved changes since open/save.
  bool dirty() const { return revision_ != saved_revision_; }
  // Names the current state: equal revisions, equal graphs (the autosave writes each once).
  long revision() const { return revision_; }
  void mark_saved() { saved_revision_ = revision_; }
  // Writes the file atomically; a new path becomes the document's path (Save As).
  // `generator` ("fxplorer 0.1.0"), when given, becomes the graph's generator field first.
  void save(const std::filesystem::path& path = {}, const std::string& generator = {});

  ConnectCheck check_connect(const Endpoint& from, const Endpoint& to) const;
  // Node types with a port that could link to an output of type `type` (dragging from an output:
  // node has a matching input or param) or, when `from_input`, whose output matches.
  std::vector<const NodeDef*> compatible_node_types(PortType type, bool from_input) const;

  // Selection (not part of undo).
  std::set<std::string> selection;
  // A param the inspector should focus once (a problem about it was clicked); the viewer clears it.
  std::string focused_param;
  void select_only(const std::string& id);
  std::string copy_selection() const;  // clipboard text (JSON): the nodes and the links among them

  // The render node's camera (its params or their defaults); nullopt when the output node has none.
  std::optional<SetCamera> camera() const;

  // A fresh id from a type name: "box_fold", "box_fold_2", ...
  std::string fresh_id(const std::string& base) const;

 private:
  struct Step {
    std::string label;
    std::string merge_key;
    Graph before, after;
    Change change = Change::None;
    std::set<std::string> selection_after;
    long revision = 0;
  };
  const NodeLibrary* library_;
  Graph graph_;
  std::filesystem::path path_;
  std::vector<Step> history_;
  size_t cursor_ = 0;                                           // history_[0, cursor_) applied
  long revision_ = 0, saved_revision_ = 0, next_revision_ = 1;  // revision_ names the current state
  bool sealed_ = true;

  Change apply_one(Graph& g, const Command& command);
  Change paste_into(Graph& g, const Paste& paste);
  Change rename_node(Graph& g, const RenameNode& rename);
  void place_pasted(Graph& g, const std::set<std::string>& pasted,
                    const std::optional<std::array<double, 2>>& centre) const;
  void push(Step step, bool merge);
};

// The value-port type that can drive a param (float for scalars, vec3 for vec3 and colour).
std::optional<PortType> param_port_type(const ParamDef& def);
// The first input port or drivable param of `def` that takes a link of type `type` ("" = none).
std::string first_input_for(const NodeDef& def, PortType type);

// The camera in the output node of `graph` (params or defaults); nullopt when it has none.
std::optional<SetCamera> graph_camera(const Graph& graph, const NodeLibrary& library);
// Writes `camera` into the output node's params (no checks: for a graph about to be applied).
void put_camera(Graph& graph, const SetCamera& camera);

// Param value helpers for the inspector.
Value param_value(const Node& node, const ParamDef& def);  // the node's value or the default

}  // namespace fx::editor
