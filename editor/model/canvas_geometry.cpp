// SPDX-License-Identifier: MIT
// Canvas geometry: sizes, Bezier hit tests, framing.
#include "model/canvas_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fx/group.h"
#include "model/editor_document.h"

namespace fx::editor {

namespace {
constexpr int kSpans = 48;  // polyline spans for the coarse pass

double dist2(Point a, Point b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

double distance_to_segment(Point m, Point a, Point b) {
  double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? std::clamp(((m.x - a.x) * dx + (m.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::sqrt(dist2(m, {a.x + t * dx, a.y + t * dy}));
}

double cross(Point o, Point a, Point b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

bool segments_cross(Point a, Point b, Point c, Point d) {
  double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}
}  // namespace

std::vector<std::string> node_row_ports(const Node& node, const NodeDef* def, const Graph& graph, bool all_params) {
  std::vector<std::string> rows;
  if (!def) return rows;
  for (const auto& in : def->inputs) rows.push_back(in.name);
  for (const auto& p : def->params) {
    if (!param_port_type(p)) continue;
    const bool linked = std::any_of(graph.links.begin(), graph.links.end(),
                                    [&](const Link& l) { return l.to.node == node.id && l.to.port == p.name; });
    if (linked || all_params) rows.push_back(p.name);
  }
  return rows;
}

double node_height(size_t rows, bool collapsed) {
  return collapsed ? kNodeHeader : kNodeHeader + rows * kNodeRow + 4.0;
}

double node_height(const Node& node, const NodeDef* def, const Graph& graph, bool collapsed) {
  return node_height(node_row_ports(node, def, graph).size(), collapsed);
}

double port_offset_y(const Node& node, const NodeDef* def, const Graph& graph, const std::string& port) {
  const auto rows = node_row_ports(node, def, graph);
  auto it = std::find(rows.begin(), rows.end(), port);
  return it == rows.end() ? -1.0 : kNodeHeader + (double(it - rows.begin()) + 0.5) * kNodeRow;
}

LinkCurve link_curve(Point from, Point to, double zoom) {
  double dx = std::max(40.0 * zoom, std::abs(to.x - from.x) * 0.5);
  return {from, {from.x + dx, from.y}, {to.x - dx, to.y}, to};
}

Point curve_point(const LinkCurve& c, double t) {
  double u = 1 - t, a = u * u * u, b = 3 * u * u * t, d = 3 * u * t * t, e = t * t * t;
  return {c.p0.x * a + c.c1.x * b + c.c2.x * d + c.p3.x * e, c.p0.y * a + c.c1.y * b + c.c2.y * d + c.p3.y * e};
}

double distance_to_curve(const LinkCurve& curve, Point m) {
  int best = 0;
  double best_d = std::numeric_limits<double>::max();
  Point prev = curve.p0;
  for (int i = 1; i <= kSpans; ++i) {
    Point next = curve_point(curve, double(i) / kSpans);
    double d = distance_to_segment(m, prev, next);
    if (d < best_d) best_d = d, best = i;
    prev = next;
  }
  // Golden-section search for the nearest parameter on the two spans around the best one.
  double lo = std::max(0.0, double(best - 2) / kSpans), hi = std::min(1.0, double(best + 1) / kSpans);
  const double g = 0.6180339887498949;
  auto f = [&](double t) { return dist2(curve_point(curve, t), m); };
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo), fa = f(a), fb = f(b);
  for (int i = 0; i < 40; ++i) {
    if (fa < fb) hi = b, b = a, fb = fa, a = hi - g * (hi - lo), fa = f(a);
    else lo = a, a = b, fa = fb, b = lo + g * (hi - lo), fb = f(b);
  }
  return std::min(best_d, std::sqrt(std::min(fa, fb)));
}

bool segment_crosses_curve(const LinkCurve& curve, Point a, Point b) {
  Point prev = curve.p0;
  for (int i = 1; i <= kSpans; ++i) {
    Point next = curve_point(curve, double(i) / kSpans);
    if (segments_cross(a, b, prev, next)) return true;
    prev = next;
  }
  return false;
}

Rect node_rect(const Node& n, const Graph& graph, const NodeLibrary& library, bool collapsed) {
  return {n.position[0], n.position[1], n.position[0] + kNodeWidth,
          n.position[1] + node_height(n, node_def_of(n, library), graph, collapsed)};
}

std::optional<Rect> nodes_bounds(const Graph& graph, const NodeLibrary& library, const std::set<std::string>& ids,
                                 const std::set<std::string>& collapsed) {
  std::optional<Rect> box;
  for (const Node& n : graph.nodes) {
    if (!ids.empty() && !ids.count(n.id)) continue;
    const Rect r = node_rect(n, graph, library, collapsed.count(n.id) > 0);
    if (!box) box = r;
    else box = Rect{std::min(box->x0, r.x0), std::min(box->y0, r.y0), std::max(box->x1, r.x1), std::max(box->y1, r.y1)};
  }
  return box;
}

Point free_place_offset(const Rect& block, const std::vector<Rect>& taken, double step, double gap) {
  const auto free_at = [&](double dx, double dy) {
    for (const Rect& t : taken)
      if (block.x0 + dx < t.x1 + gap && t.x0 < block.x1 + dx + gap && block.y0 + dy < t.y1 + gap &&
          t.y0 < block.y1 + dy + gap)
        return false;
    return true;
  };
  // 40 steps down in each of 20 columns: a place within 800 x 800 canvas units, else the first try.
  for (int column = 0; column < 20; ++column)
    for (int row = 0; row < 40; ++row)
      if (free_at(column * 10.0 * step, row * step)) return {column * 10.0 * step, row * step};
  return {0, 0};
}

CanvasView frame_rect(const Rect& box, Point size, double margin, double min_zoom, double max_zoom) {
  const double w = std::max(1.0, box.x1 - box.x0), h = std::max(1.0, box.y1 - box.y0);
  const double avail_w = std::max(1.0, size.x - 2 * margin), avail_h = std::max(1.0, size.y - 2 * margin);
  CanvasView v;
  v.zoom = std::clamp(std::min(avail_w / w, avail_h / h), min_zoom, max_zoom);
  const double cx = 0.5 * (box.x0 + box.x1), cy = 0.5 * (box.y0 + box.y1);
  v.scroll = {0.5 * size.x - cx * v.zoom, 0.5 * size.y - cy * v.zoom};
  return v;
}

std::optional<Overview> overview(const Rect& nodes, const Rect& view, Point canvas_size, Point max_size,
                                 double margin) {
  if (nodes.x0 >= view.x0 && nodes.y0 >= view.y0 && nodes.x1 <= view.x1 && nodes.y1 <= view.y1) return std::nullopt;
  Overview o;
  o.world = {std::min(nodes.x0, view.x0), std::min(nodes.y0, view.y0), std::max(nodes.x1, view.x1),
             std::max(nodes.y1, view.y1)};
  const double w = std::max(1.0, o.world.x1 - o.world.x0), h = std::max(1.0, o.world.y1 - o.world.y0);
  o.scale = std::min(max_size.x / w, max_size.y / h);
  const double sw = w * o.scale, sh = h * o.scale;
  o.screen = {canvas_size.x - margin - sw, canvas_size.y - margin - sh, canvas_size.x - margin, canvas_size.y - margin};
  return o;
}

Point place_left_of_input(Point port, double gap) { return {port.x - gap - kNodeWidth, port.y - 0.5 * kNodeHeader}; }

}  // namespace fx::editor
