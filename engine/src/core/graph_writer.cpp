// SPDX-License-Identifier: MIT
// Graph -> canonical JSON, saved atomically.
#include "fx/graph_io.h"

#include <algorithm>

#include "animation_io.h"
#include "code_node_io.h"
#include "exposed_params.h"
#include "fx/atomic_write.h"
#include "group_io.h"
#include "json_util.h"

namespace fx {

using ojson = nlohmann::ordered_json;

ojson node_json(const Node& n) {
  ojson node;
  node["id"] = n.id;
  node["type"] = n.type;
  node["position"] = json_util::value_to_json(std::vector<double>{n.position[0], n.position[1]});
  ojson params = ojson::object();
  for (const auto& [name, value] : n.params) params[name] = json_util::value_to_json(value);  // std::map: sorted
  node["params"] = std::move(params);
  if (!n.group_hash.empty()) node["group_hash"] = n.group_hash;
  if (n.group) node["group"] = group_to_json(*n.group);
  if (n.code) node["code"] = code_to_json(*n.code);
  return node;
}

namespace {

ojson graph_json(const Graph& g) {
  ojson root;
  root["format"] = "fxplorer-graph";
  const bool groups =
      std::any_of(g.nodes.begin(), g.nodes.end(), [](const Node& n) { return n.group || !n.group_hash.empty(); });
  root["version"] = has_code_node(g) ? 4 : groups ? 3 : g.animation ? 2 : 1;
  root["title"] = g.title;
  root["description"] = g.description;
  root["author"] = g.author;
  if (!g.generator.empty()) root["generator"] = g.generator;
  root["output"] = g.output;
  ojson nodes = ojson::array();
  for (const auto& n : g.nodes) nodes.push_back(node_json(n));
  root["nodes"] = std::move(nodes);
  ojson links = ojson::array();
  for (const auto& l : g.links) {
    ojson link;
    link["from"] = l.from.node + "." + l.from.port;
    link["to"] = l.to.node + "." + l.to.port;
    links.push_back(std::move(link));
  }
  root["links"] = std::move(links);
  if (g.animation) root["animation"] = animation_to_json(*g.animation);
  if (!g.exposed.empty()) root["exposed"] = exposed_to_json(g.exposed);
  return root;
}

}  // namespace

std::string serialize_graph(const Graph& g) {
  // Text edited in memory may hold invalid UTF-8 (file text never does: the reader checks it);
  // it is written as U+FFFD rather than failing the save.
  return json_util::dump_readable(graph_json(g)) + "\n";
}

std::string serialize_graph_compact(const Graph& g) {
  // No indentation: a graph of long arrays (tracks, many nodes) is several times its size
  // pretty-printed, and every frame of a sequence carries it.
  return graph_json(g).dump(-1, ' ', false, ojson::error_handler_t::replace) + "\n";
}

void save_graph_file(const Graph& graph, const std::filesystem::path& path) {
  write_file_atomically(path, serialize_graph(graph));
}

}  // namespace fx
