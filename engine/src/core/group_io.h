// SPDX-License-Identifier: MIT
#pragma once
// The JSON side of node groups (fx/group.h), kept apart from the graph reader, writer and
// validation, which call these as hooks.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fx/group.h"

namespace fx {

// What the group reader borrows from the graph reader: its node and link readers (which report
// at the pointer they are given) and its error sink (node id or "", JSON pointer, message).
struct GroupReadHooks {
  std::function<Node(const nlohmann::json&, const std::string&)> read_node;
  std::function<Link(const nlohmann::json&, const std::string&)> read_link;
  std::function<void(const std::string&, const std::string&, const std::string&)> error;
};

// The "group" object of a node, or a whole group file (`file`: format and version expected).
std::shared_ptr<Group> read_group(const nlohmann::json& j, const std::string& at, const GroupReadHooks& hooks,
                                  bool file);
// The canonical object (without format/version): name, category, doc, output, inputs, params,
// nodes, links. Nodes are written by the graph writer's node_json.
nlohmann::ordered_json group_to_json(const Group& group);
nlohmann::ordered_json node_json(const Node& node);  // graph_writer.cpp

// validate_graph's hook: the definition a node stands on. Library nodes come from the library
// (a library group's recorded hash checked); an inline group's subgraph is validated here, its
// problems named by path ("hybrid/fold1") and pointer (/nodes/3/group/nodes/0/...), and its
// definition kept in `storage`. Null when there is none (the problem reported).
const NodeDef* resolve_node_def(
    const Node& node, const std::string& at, const NodeLibrary& library, const std::string& filename,
    std::vector<std::unique_ptr<NodeDef>>& storage,
    const std::function<void(DiagnosticKind, const std::string&, const std::string&, const std::string&)>& error);

}  // namespace fx
