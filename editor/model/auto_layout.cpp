// SPDX-License-Identifier: MIT
// Layers by longest path, barycentre ordering sweeps, then top-down placement.
#include "model/auto_layout.h"

#include <algorithm>
#include <cmath>

#include "fx/group.h"
#include "model/canvas_geometry.h"

namespace fx::editor {

namespace {
constexpr double kColumnGap = 90.0, kRowGap = 28.0;

struct Placed {
  double x, y;
};

bool cross(Placed a, Placed b, Placed c, Placed d) {
  auto side = [](Placed o, Placed p, Placed q) { return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x); };
  double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}
}  // namespace

std::map<std::string, std::array<double, 2>> tidy_layout(const Graph& graph, const NodeLibrary& library) {
  const size_t n = graph.nodes.size();
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < n; ++i) index[graph.nodes[i].id] = i;
  struct Edge {
    size_t from, to;
    double port_y;  // offset of the input port below the consumer's top
  };
  std::vector<Edge> edges;
  for (const Link& l : graph.links) {
    auto a = index.find(l.from.node), b = index.find(l.to.node);
    if (a == index.end() || b == index.end() || a->second == b->second) continue;
    const Node& to = graph.nodes[b->second];
    double y = port_offset_y(to, node_def_of(to, library), graph, l.to.port);
    edges.push_back({a->second, b->second, y < 0 ? kNodeHeader : y});
  }
  // Column = longest path to a sink; relaxing n times also ends on (invalid) cyclic graphs.
  std::vector<int> layer(n, 0);
  for (size_t pass = 0; pass < n; ++pass) {
    bool changed = false;
    for (const Edge& e : edges)
      if (layer[e.from] < layer[e.to] + 1 && layer[e.to] + 1 <= static_cast<int>(n))
        layer[e.from] = layer[e.to] + 1, changed = true;
    if (!changed) break;
  }
  const int layers = n ? *std::max_element(layer.begin(), layer.end()) + 1 : 0;
  std::vector<std::vector<size_t>> columns(layers);
  for (size_t i = 0; i < n; ++i) columns[layer[i]].push_back(i);
  // Start from the user's vertical order, then barycentre sweeps away from and back to the output.
  std::vector<double> order(n);
  for (auto& column : columns) {
    std::stable_sort(column.begin(), column.end(),
                     [&](size_t a, size_t b) { return graph.nodes[a].position[1] < graph.nodes[b].position[1]; });
    for (size_t k = 0; k < column.size(); ++k) order[column[k]] = static_cast<double>(k);
  }
  auto sweep = [&](int c, bool towards_inputs) {
    std::vector<double> key(n, 0.0);
    for (size_t i : columns[c]) {
      double sum = 0;
      int count = 0;
      for (const Edge& e : edges) {
        if (towards_inputs && e.from == i) sum += order[e.to] + e.port_y / 1000.0, ++count;
        if (!towards_inputs && e.to == i) sum += order[e.from], ++count;
      }
      key[i] = count ? sum / count : order[i];
    }
    std::stable_sort(columns[c].begin(), columns[c].end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
    for (size_t k = 0; k < columns[c].size(); ++k) order[columns[c][k]] = static_cast<double>(k);
  };
  for (int round = 0; round < 4; ++round) {
    for (int c = 1; c < layers; ++c) sweep(c, true);
    for (int c = layers - 2; c >= 0; --c) sweep(c, false);
  }
  for (int c = 1; c < layers; ++c) sweep(c, true);
  // Place column by column from the output: each node level with the port it feeds, no overlaps.
  std::vector<Placed> at(n, {0, 0});
  for (int c = 0; c < layers; ++c) {
    double next_free = -1e18;
    for (size_t i : columns[c]) {
      double want = 0;
      int count = 0;
      for (const Edge& e : edges)
        if (e.from == i && layer[e.to] < c) want += at[e.to].y + e.port_y - 0.5 * kNodeHeader, ++count;
      double y = count ? want / count : (next_free > -1e17 ? next_free : 0.0);
      y = std::max(y, next_free);
      at[i] = {-c * (kNodeWidth + kColumnGap), y};
      next_free = y + node_height(graph.nodes[i], node_def_of(graph.nodes[i], library), graph) + kRowGap;
    }
  }
  // Anchor on the output node (or the first node) so the canvas does not jump.
  size_t anchor = index.count(graph.output) ? index[graph.output] : 0;
  std::map<std::string, std::array<double, 2>> out;
  if (n == 0) return out;
  const double dx = graph.nodes[anchor].position[0] - at[anchor].x, dy = graph.nodes[anchor].position[1] - at[anchor].y;
  for (size_t i = 0; i < n; ++i) out[graph.nodes[i].id] = {std::round(at[i].x + dx), std::round(at[i].y + dy)};
  return out;
}

std::vector<Command> tidy_layout_commands(const Graph& graph, const NodeLibrary& library) {
  std::vector<Command> commands;
  for (const auto& [id, p] : tidy_layout(graph, library)) {
    const Node* node = graph.find(id);
    if (!node || (node->position[0] == p[0] && node->position[1] == p[1])) continue;
    commands.push_back(MoveNodes{{id}, {p[0] - node->position[0], p[1] - node->position[1]}});
  }
  return commands;
}

int count_link_crossings(const Graph& graph, const NodeLibrary& library) {
  std::vector<std::pair<Placed, Placed>> segments;
  std::vector<std::pair<std::string, std::string>> ends;
  for (const Link& l : graph.links) {
    const Node* a = graph.find(l.from.node);
    const Node* b = graph.find(l.to.node);
    if (!a || !b) continue;
    double y = port_offset_y(*b, node_def_of(*b, library), graph, l.to.port);
    segments.push_back({{a->position[0] + kNodeWidth, a->position[1] + 0.5 * kNodeHeader},
                        {b->position[0], b->position[1] + (y < 0 ? 0 : y)}});
    ends.push_back({l.from.node, l.to.node});
  }
  int crossings = 0;
  for (size_t i = 0; i < segments.size(); ++i)
    for (size_t j = i + 1; j < segments.size(); ++j) {
      if (ends[i].first == ends[j].first || ends[i].second == ends[j].second)
        continue;  // sharing an end is not a crossing
      crossings += cross(segments[i].first, segments[i].second, segments[j].first, segments[j].second);
    }
  return crossings;
}

}  // namespace fx::editor
