// SPDX-License-Identifier: MIT
#pragma once
// Node groups (docs/graph-format.md, "Groups"): a subgraph in the graph format that stands as one
// node. Inline in a graph (`"type": "group"` with a `"group"` object) or a group file in the node
// library (nodes/groups/*.json, user node folders), referenced by name like any node type. The
// code generator flattens groups before its passes (codegen/flatten.cpp).
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fx/diagnostics.h"
#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx {

// The node type of an inline group; no library node may take this name.
inline constexpr const char* kInlineGroupType = "group";
inline constexpr const char* kGroupFileFormat = "fxplorer-group";
inline constexpr int kGroupFileVersion = 1;
// How deep groups may nest (a group node inside a group inside ... , inline or library groups):
// flattening refuses a graph that goes deeper (docs/groups.md, "Limits"). A graph file's own
// nesting limit allows about 30 levels of inline groups; this bounds chains of group files.
inline constexpr int kMaxGroupDepth = 64;

// An input port of the group: what it feeds inside (inner input ports, or inner params for a
// float/vec3 value link). Every target has the same type.
struct GroupInput {
  std::string name;
  std::vector<Endpoint> to;
  std::string doc;
};

// An exposed param: a name on the group node standing for one inner node's param (or an inner
// group's exposed param). Its type and options are the inner param's; the range may narrow it.
struct GroupParam {
  std::string name;
  Endpoint to;
  std::string doc;
  std::optional<Value> default_value;  // absent: the inner node's value in the group
  std::optional<std::array<double, 2>> range;
};

struct Group {
  std::string name;      // the library name ("" for an unnamed inline group)
  std::string category;  // library category ("group" when empty)
  std::string doc;
  // nodes and links inside; graph.output names the inner node whose `out` is the group's output.
  Graph graph;
  std::vector<GroupInput> inputs;
  std::vector<GroupParam> params;
};

// The group a node stands for: its inline group, or its library type's group; null otherwise.
const Group* group_of(const Node& node, const NodeLibrary& library);

// The definition a node is drawn and edited with: its library type's, or for an inline group the
// definition it presents (kept per group, which never changes in place); null for an unknown
// type or a broken group. For the editor's canvas and inspector.
const NodeDef* node_def_of(const Node& node, const NodeLibrary& library);

// The node definition a group presents to its graph (ports, exposed params, output type), from
// its inner node types. Problems (a target that does not exist, mismatched port types, ...) go
// to `problems`, named by `path` ("hybrid/"), pointers under `at` ("/nodes/3/group"), with the
// inner graph's own problems (validate_graph) unless `validate_inner` is false.
std::optional<NodeDef> group_node_def(const Group& group, const NodeLibrary& library, const std::string& path,
                                      const std::string& at, const std::string& filename,
                                      std::vector<Diagnostic>& problems, bool validate_inner = true);

// Canonical JSON of a group (inline object or group file) and the content hash a graph records
// for a library group ("group_hash": 16 hex digits, FNV-1a 64 of the canonical text).
std::string serialize_group_file(const Group& group);
std::string group_hash(const Group& group);
// Reads a group file (format "fxplorer-group"): every problem with its pointer. Throws InputError.
Group parse_group_file(std::string_view text, const std::string& filename);
// Writes a group file atomically (write_file_atomically).
void save_group_file(const Group& group, const std::filesystem::path& path);

// Ctrl+G: the nodes `ids` become one inline group node `group_id` at their mean position, in the
// first one's place. Links crossing in become input ports (one per outside source, named after
// the inner port it feeds), the one node feeding outside is the output; `expose` (and every
// animated param inside, its track moved to the group) become exposed params, defaults from the
// current values. Throws InputError: the output node selected, several nodes feeding outside.
Graph group_nodes(const Graph& graph, const std::vector<std::string>& ids, const std::string& group_id,
                  const std::vector<Endpoint>& expose = {});
// Ctrl+Alt+G: the group node replaced by its inner nodes (ids kept where free, else
// <group>_<id>), its exposed values set on them, links rewired. Group then ungroup gives the
// graph back (nodes, params, positions and links; links may come in another order).
Graph ungroup_node(const Graph& graph, const std::string& group_id, const NodeLibrary& library);

// The per-user node folder "save group as node" writes to: $FXPLORER_NODES's first entry if set,
// else $XDG_DATA_HOME/fxplorer/nodes, else ~/.local/share/fxplorer/nodes.
std::filesystem::path user_node_folder();

}  // namespace fx
