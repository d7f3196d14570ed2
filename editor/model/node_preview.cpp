// SPDX-License-Identifier: MIT
#include "model/node_preview.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "fx/graph_io.h"

namespace fx::editor {
namespace {

// Ids of the nodes added around the subgraph; a suffix keeps them clear of the graph's own ids.
std::string fresh_id(const Graph& graph, const std::string& base) {
  std::string id = base;
  for (int n = 2; graph.find(id); ++n) id = base + "_" + std::to_string(n);
  return id;
}

std::set<std::string> upstream(const Graph& graph, const std::string& root) {
  std::set<std::string> seen{root};
  std::vector<std::string> todo{root};
  while (!todo.empty()) {
    const std::string at = todo.back();
    todo.pop_back();
    for (const Link& l : graph.links)
      if (l.to.node == at && graph.find(l.from.node) && seen.insert(l.from.node).second) todo.push_back(l.from.node);
  }
  return seen;
}

// The iterate the fold chain through `step` ends in, so the preview runs the chain as the graph
// does (its iterations, estimate and bailout); null when the chain ends nowhere.
const Node* downstream_iterate(const Graph& graph, const NodeLibrary& library, const std::string& step) {
  std::set<std::string> seen{step};
  std::vector<std::string> todo{step};
  while (!todo.empty()) {
    const std::string at = todo.back();
    todo.pop_back();
    for (const Link& l : graph.links) {
      if (l.from.node != at) continue;
      const Node* to = graph.find(l.to.node);
      if (!to) continue;
      if (to->type == "iterate") return to;
      const NodeDef* def = library.find(to->type);
      if (def && def->output == PortType::Fold && seen.insert(to->id).second) todo.push_back(to->id);
    }
  }
  return nullptr;
}

// How far the preview camera stands: far enough for a unit-sized scene, and as far as the
// document's own camera from its target when that is further (a Mandelbox ~6 across is viewed
// from ~16). Rounded up to steps of sqrt(2), so zooming the main view re-renders thumbnails only
// when it crosses a step, and orbiting never does.
double camera_distance(const Graph& graph, const NodeLibrary& library) {
  constexpr double kNearest = 2.9;
  const Node* render = graph.find(graph.output);
  const NodeDef* def = render ? library.find(render->type) : nullptr;
  if (!def) return kNearest;
  auto vec = [&](const char* name) {
    auto it = render->params.find(name);
    const ParamDef* p = def->find_param(name);
    std::vector<double> v = it != render->params.end() ? value_components(it->second)
                            : p                        ? value_components(p->default_value)
                                                       : std::vector<double>{};
    v.resize(3, 0.0);
    return v;
  };
  const auto from = vec("camera_position"), to = vec("camera_target");
  const double d = std::sqrt((from[0] - to[0]) * (from[0] - to[0]) + (from[1] - to[1]) * (from[1] - to[1]) +
                             (from[2] - to[2]) * (from[2] - to[2]));
  if (!(d > kNearest)) return kNearest;
  return kNearest * std::pow(std::sqrt(2.0), std::ceil(std::log(d / kNearest) / std::log(std::sqrt(2.0))));
}

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

std::optional<NodePreview> build_node_preview(const Graph& graph, const NodeLibrary& library,
                                              const std::string& node_id) {
  const Node* node = graph.find(node_id);
  const NodeDef* def = node ? library.find(node->type) : nullptr;
  if (!def || (def->output != PortType::Sdf && def->output != PortType::Color && def->output != PortType::Fold))
    return std::nullopt;

  NodePreview preview;
  Graph& g = preview.graph;
  const std::set<std::string> keep = upstream(graph, node_id);
  // The graph's order, not the set's, so the bytes follow the document; positions are dropped
  // so that moving a node on the canvas keeps its thumbnail.
  for (const Node& n : graph.nodes) {
    if (!keep.count(n.id)) continue;
    Node copy = n;
    copy.position = {0.0, 0.0};
    g.nodes.push_back(std::move(copy));
  }
  for (const Link& l : graph.links)
    if (keep.count(l.to.node) && keep.count(l.from.node)) g.links.push_back(l);

  std::string scene = node_id;
  if (def->output == PortType::Fold) {
    Node iterate{fresh_id(graph, "preview_iterate"), "iterate", {}, {0.0, 0.0}};
    if (const Node* through = downstream_iterate(graph, library, node_id)) iterate.params = through->params;
    g.links.push_back({{node_id, "out"}, {iterate.id, "steps"}});
    scene = iterate.id;
    g.nodes.push_back(std::move(iterate));
  } else if (def->output == PortType::Color) {
    Node sphere{fresh_id(graph, "preview_sphere"), "sphere", {{"radius", 1.0}}, {0.0, 0.0}};
    scene = sphere.id;
    g.nodes.push_back(std::move(sphere));
  }
  Node light{fresh_id(graph, "preview_light"),
             "directional_light",
             {{"direction", std::vector<double>{0.5, 0.8, -0.6}}, {"shadows", std::string("none")}},
             {0.0, 0.0}};
  Node background{fresh_id(graph, "preview_background"),
                  "background_solid",
                  {{"color", std::vector<double>{0.16, 0.17, 0.2}}},
                  {0.0, 0.0}};
  // One viewing direction for every thumbnail, at the origin the examples centre their scenes on;
  // a colour's sphere at the nearest distance, and a step budget a thumbnail can afford.
  const double distance =
      def->output == PortType::Color ? camera_distance({}, library) : camera_distance(graph, library);
  const double unit = distance / std::sqrt(1.7 * 1.7 + 1.1 * 1.1 + 2.2 * 2.2);
  Node render{fresh_id(graph, "preview_render"),
              "render",
              {{"camera_position", std::vector<double>{1.7 * unit, 1.1 * unit, -2.2 * unit}},
               {"camera_target", std::vector<double>{0.0, 0.0, 0.0}},
               {"fov", 55.0},
               {"max_steps", 96.0},
               {"max_distance", distance * 3.0 + 10.0}},
              {0.0, 0.0}};
  g.links.push_back({{scene, "out"}, {render.id, "scene"}});
  if (def->output == PortType::Color) g.links.push_back({{node_id, "out"}, {render.id, "color"}});
  g.links.push_back({{light.id, "out"}, {render.id, "light"}});
  g.links.push_back({{background.id, "out"}, {render.id, "background"}});
  g.output = render.id;
  g.title = "preview of " + node_id;
  g.nodes.push_back(std::move(light));
  g.nodes.push_back(std::move(background));
  g.nodes.push_back(std::move(render));
  preview.hash = fnv1a(serialize_graph(g));
  return preview;
}

}  // namespace fx::editor
