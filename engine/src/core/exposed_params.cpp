// SPDX-License-Identifier: MIT
// The "exposed" section of a graph file (exposed_params.h).
#include "exposed_params.h"

#include "fx/code_node.h"

#include <unordered_map>

#include "text_util.h"

namespace fx {

std::vector<std::string> read_exposed(const nlohmann::json& j, const ExposedError& error) {
  std::vector<std::string> out;
  if (!j.is_array()) {
    error("", "/exposed", "\"exposed\" must be an array of \"node.param\" names, e.g. [\"bulb.power\"]");
    return out;
  }
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string at = "/exposed/" + std::to_string(i);
    if (!j[i].is_string()) {
      error("", at, "an exposed param is a string \"node.param\", e.g. \"bulb.power\"");
      continue;
    }
    const std::string name = j[i].get<std::string>();
    const size_t dot = name.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == name.size() || name.find('.', dot + 1) != name.npos) {
      error("", at, "'" + shorten(name, 96) + "' is not \"node.param\" (one dot between a node id and a param name)");
      continue;
    }
    out.push_back(name);
  }
  return out;
}

nlohmann::ordered_json exposed_to_json(const std::vector<std::string>& exposed) {
  return nlohmann::ordered_json(exposed);
}

void validate_exposed(const Graph& g, const NodeLibrary& library, const ExposedError& error) {
  std::unordered_map<std::string, size_t> first;
  for (size_t i = 0; i < g.exposed.size(); ++i) {
    const std::string& name = g.exposed[i];
    const std::string at = "/exposed/" + std::to_string(i);
    const std::string node_id = name.substr(0, name.find('.'));
    const std::string param = name.substr(node_id.size() + 1);
    const Node* node = g.find(node_id);
    if (!node) {
      std::vector<std::string> ids;
      for (const Node& n : g.nodes) ids.push_back(n.id);
      const std::string hint = nearest_name(node_id, ids);
      error(node_id, at,
            "exposes a param of missing node '" + node_id + "'" +
                (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      continue;
    }
    const NodeDef* def = definition_of(*node, library);
    if (!def) continue;  // unknown type: reported at the node
    if (!def->find_param(param)) {
      std::vector<std::string> names;
      for (const ParamDef& p : def->params) names.push_back(p.name);
      const std::string hint = nearest_name(param, names);
      error(node_id, at,
            "node type '" + def->name + "' has no param '" + param + "'" +
                (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                (names.empty() ? "; it has no params" : "; params: " + join_choices(names)));
      continue;
    }
    if (auto [prev, fresh] = first.emplace(name, i); !fresh)
      error(node_id, at, name + " is exposed twice (first at /exposed/" + std::to_string(prev->second) + ")");
  }
}

}  // namespace fx
