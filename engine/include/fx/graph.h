// SPDX-License-Identifier: MIT
#pragma once
// The graph model: nodes with typed params, links between ports, one output node.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fx/animation.h"
#include "fx/value.h"

namespace fx {

struct Group;    // fx/group.h
struct NodeDef;  // fx/node_library.h

struct Node {
  std::string id;                            // unique, identifier-safe: [A-Za-z_][A-Za-z0-9_]*
  std::string type;                          // a node library name
  std::map<std::string, Value> params;       // only the params the file sets; others take defaults
  std::array<double, 2> position{0.0, 0.0};  // editor canvas position
  // Groups (fx/group.h): the subgraph of an inline group (type "group"), shared between copies
  // and never changed in place; and for a library group's node, the content hash it was saved
  // with ("" = take the library's group as it is).
  std::shared_ptr<const Group> group{};
  std::string group_hash{};
  // A code node (type "code", fx/code_node.h): the definition it carries, shared between copies
  // and never changed in place (an edit makes a new one).
  std::shared_ptr<const NodeDef> code{};
};

struct Endpoint {
  std::string node;
  std::string port;
  bool operator==(const Endpoint&) const = default;
};

struct Link {
  Endpoint from;  // an output port ("out")
  Endpoint to;    // an input port, or a param name (a value link that drives the param)
  bool operator==(const Link&) const = default;
};

// Version 2 added "animation", version 3 node groups, version 4 code nodes; a graph is written
// with the lowest version that holds what it uses, so files that need nothing new stay readable
// by older builds (and one with a code node is refused by them as "written by a newer fxplorer").
inline constexpr int kGraphFormatVersion = 4;

struct Graph {
  std::string title;
  std::string description;
  std::string author;
  std::string generator;  // the program that last saved it ("fxplorer 0.1.0"); informational
  std::string output;     // id of the output node that roots the scene
  std::vector<Node> nodes;
  std::vector<Link> links;
  std::optional<Animation> animation;  // keyframe tracks (fx/animation.h), version 2
  std::vector<std::string> exposed;    // "node.param": the sliders of the exported web page

  const Node* find(std::string_view id) const;
  Node* find(std::string_view id);
};

bool is_identifier_safe(std::string_view id);

}  // namespace fx
