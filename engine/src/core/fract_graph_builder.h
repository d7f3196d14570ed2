// SPDX-License-Identifier: MIT
#pragma once
// The graph the Mandelbulber2 importer builds (fract_import.cpp, fract_primitives.cpp): nodes get
// ids from their types, unique in the graph; a formula's params that are Mandelbulber2 keys
// unchanged become those keys' animation targets.
#include <algorithm>
#include <array>
#include <map>
#include <string>

#include "fract_animation.h"
#include "fract_formulas.h"
#include "fx/graph.h"

namespace fx {

class GraphBuilder {
 public:
  explicit GraphBuilder(Graph& g) : g_(g) {}
  std::string add(const std::string& id_hint, const std::string& type, std::map<std::string, Value> params,
                  std::array<double, 2> at) {
    std::string id = id_hint;
    for (int n = 2; taken(id); ++n) id = id_hint + "_" + std::to_string(n);
    g_.nodes.push_back(Node{id, type, std::move(params), at});
    return id;
  }
  // A formula's node: its params whose values are Mandelbulber2 keys unchanged become the keys'
  // animation targets.
  std::string add(const std::string& id_hint, const ImportedNode& node, const std::string& section,
                  std::array<double, 2> at) {
    const std::string id = add(id_hint, node.type, node.params, at);
    for (const auto& [param, key] : node.keys) targets[section + "/" + key] = {id, node.type, param};
    return id;
  }
  void link(const std::string& from, const std::string& to_node, const std::string& to_port) {
    g_.links.push_back({{from, "out"}, {to_node, to_port}});
  }

  AnimationTargets targets;

 private:
  bool taken(const std::string& id) const {
    return std::any_of(g_.nodes.begin(), g_.nodes.end(), [&](const Node& n) { return n.id == id; });
  }
  Graph& g_;
};

}  // namespace fx
