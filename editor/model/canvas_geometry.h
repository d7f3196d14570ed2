// SPDX-License-Identifier: MIT
#pragma once
// The node canvas's geometry without a window: node box sizes, link curves and their hit tests,
// and the zoom and scroll that frame a set of nodes. The canvas (editor/viewer/node_canvas.cpp)
// draws with these; the auto-layout sizes nodes with them.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::editor {

struct Point {
  double x = 0, y = 0;
};

// Node box metrics at zoom 1 (canvas units).
constexpr double kNodeWidth = 190.0, kNodeHeader = 22.0, kNodeRow = 17.0;
// The ports shown as rows below a node's title, in order: its inputs, then the params a link
// drives. Unlinked drivable params (the render node has 18) are shown only with `all_params` (the
// canvas does that while a float or vec3 link is dragged), which keeps nodes small enough to read.
std::vector<std::string> node_row_ports(const Node& node, const NodeDef* def, const Graph& graph,
                                        bool all_params = false);
// A collapsed node is its title bar only.
double node_height(size_t rows, bool collapsed = false);
double node_height(const Node& node, const NodeDef* def, const Graph& graph, bool collapsed = false);
// The y of a row port's centre below its node's top, at zoom 1; -1 when it is not shown.
double port_offset_y(const Node& node, const NodeDef* def, const Graph& graph, const std::string& port);

// A link leaves an output to the right and enters an input from the left (a cubic Bezier).
struct LinkCurve {
  Point p0, c1, c2, p3;
};
LinkCurve link_curve(Point from, Point to, double zoom);
Point curve_point(const LinkCurve& curve, double t);
// Distance from m to the curve (coarse polyline, then refined on the nearest span).
double distance_to_curve(const LinkCurve& curve, Point m);
// Whether the segment a-b crosses the curve (a cut stroke across a link).
bool segment_crosses_curve(const LinkCurve& curve, Point a, Point b);

struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
// One node's canvas-unit box (expanded unless `collapsed`).
Rect node_rect(const Node& node, const Graph& graph, const NodeLibrary& library, bool collapsed = false);
// The canvas-unit box around the nodes `ids` (all nodes when empty); empty when none match.
std::optional<Rect> nodes_bounds(const Graph& graph, const NodeLibrary& library, const std::set<std::string>& ids = {},
                                 const std::set<std::string>& collapsed = {});

// The offset that moves `block` to the nearest place, searched downwards then in columns to the
// right in steps of `step` canvas units, where it overlaps none of `taken` (with `gap` between);
// {0, 0} when it is free already. Pasted and duplicated nodes land there, not on other nodes.
Point free_place_offset(const Rect& block, const std::vector<Rect>& taken, double step = 20.0, double gap = 10.0);

struct CanvasView {
  double zoom = 1;
  Point scroll;  // screen offset of canvas point (0, 0) from the canvas's top left
};
// Zoom and scroll showing `box` whole and centred in a canvas of `size` pixels, with `margin` pixels
// each side, zoom clamped to [min_zoom, max_zoom].
CanvasView frame_rect(const Rect& box, Point size, double margin, double min_zoom, double max_zoom);

// The overview (minimap) in the canvas's bottom-right corner while zoomed in: the nodes and the
// visible area together, scaled to fit `max_size` pixels. None when every node is in view.
struct Overview {
  Rect world;        // canvas units covered
  Rect screen;       // pixels, relative to the canvas's top left
  double scale = 1;  // pixels per canvas unit
  Point to_screen(Point p) const {
    return {screen.x0 + (p.x - world.x0) * scale, screen.y0 + (p.y - world.y0) * scale};
  }
  Point to_canvas(Point s) const {
    return {world.x0 + (s.x - screen.x0) / scale, world.y0 + (s.y - screen.y0) / scale};
  }
};
std::optional<Overview> overview(const Rect& nodes, const Rect& view, Point canvas_size, Point max_size,
                                 double margin = 8.0);

// Where a new node goes when a link dragged from an input port is dropped: to the LEFT of that
// port (its output, on the right edge, level with the port), so the new link runs forwards.
Point place_left_of_input(Point input_port_canvas, double gap = 60.0);

}  // namespace fx::editor
