// SPDX-License-Identifier: MIT
// The canvas's window-free logic: link hit tests, framing nodes, placing new nodes, tidy layout,
// and the file browser's listing.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fx/graph_io.h"
#include "model/auto_layout.h"
#include "model/canvas_geometry.h"
#include "model/editor_document.h"
#include "model/file_listing.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

using namespace fx;
using namespace fx::editor;

const NodeLibrary& library() { return fx::test::builtin_library(); }
Graph load(const std::string& relative) {
  return load_graph_file(std::string(FX_SOURCE_DIR "/") + relative, library());
}

TEST(CanvasGeometry, PointsOnALongLinkAreOnIt) {
  // 1200 px long: 24 samples would lie 50 px apart, missing the curve between them.
  LinkCurve c = link_curve({0, 0}, {1200, 300}, 1.0);
  for (double t = 0.0; t <= 1.0; t += 0.013) {
    Point p = curve_point(c, t);
    EXPECT_LT(distance_to_curve(c, p), 0.05) << "t = " << t;
  }
}

TEST(CanvasGeometry, DistanceToTheCurveIsTheOffset) {
  LinkCurve c = link_curve({0, 0}, {800, 0}, 1.0);  // a straight horizontal link
  EXPECT_NEAR(distance_to_curve(c, {400, 5}), 5.0, 1e-3);
  EXPECT_NEAR(distance_to_curve(c, {123, -9}), 9.0, 1e-3);
  EXPECT_NEAR(distance_to_curve(c, {-30, 40}), 50.0, 1e-3) << "beyond the end: distance to the end point";
  LinkCurve s = link_curve({0, 0}, {300, 400}, 1.0);
  Point mid = curve_point(s, 0.5), a = curve_point(s, 0.49), b = curve_point(s, 0.51);
  double tx = b.x - a.x, ty = b.y - a.y, l = std::hypot(tx, ty);
  Point off{mid.x - ty / l * 7.0, mid.y + tx / l * 7.0};  // 7 px along the normal
  EXPECT_NEAR(distance_to_curve(s, off), 7.0, 0.05);
}

TEST(CanvasGeometry, ACutStrokeAcrossALinkCrossesIt) {
  LinkCurve c = link_curve({0, 0}, {400, 200}, 1.0);
  Point mid = curve_point(c, 0.5);
  EXPECT_TRUE(segment_crosses_curve(c, {mid.x - 30, mid.y - 40}, {mid.x + 30, mid.y + 40}));
  EXPECT_FALSE(segment_crosses_curve(c, {mid.x + 100, mid.y - 200}, {mid.x + 120, mid.y - 150}));
}

TEST(CanvasGeometry, FrameRectShowsTheBoxCentred) {
  Rect box{-100, 50, 900, 450};
  CanvasView v = frame_rect(box, {1000, 400}, 20, 0.2, 2.0);
  auto screen = [&](double x, double y) { return Point{v.scroll.x + x * v.zoom, v.scroll.y + y * v.zoom}; };
  Point a = screen(box.x0, box.y0), b = screen(box.x1, box.y1);
  EXPECT_GE(a.x, 19.9);
  EXPECT_GE(a.y, 19.9);
  EXPECT_LE(b.x, 980.1);
  EXPECT_LE(b.y, 380.1);
  EXPECT_NEAR(a.y, 20.0, 0.1) << "the tighter direction touches the margin";
  EXPECT_NEAR((a.x + b.x) / 2, 500.0, 1e-6);
  EXPECT_DOUBLE_EQ(frame_rect({0, 0, 10, 10}, {1000, 400}, 20, 0.2, 2.0).zoom, 2.0) << "clamped";
}

TEST(CanvasGeometry, BoundsOfSelectedNodes) {
  Graph g = load("graphs/examples/mandelbulb.json");
  auto all = nodes_bounds(g, library());
  auto render = nodes_bounds(g, library(), {"render"});
  ASSERT_TRUE(all && render);
  EXPECT_DOUBLE_EQ(render->x0, g.find("render")->position[0]);
  EXPECT_DOUBLE_EQ(render->x1 - render->x0, kNodeWidth);
  EXPECT_DOUBLE_EQ(render->y1 - render->y0, node_height(6)) << "render's six inputs; its unlinked params stay hidden";
  EXPECT_GT(node_row_ports(*g.find("render"), library().find("render"), g, true).size(), 10u)
      << "all shown while a value link is dragged";
  EXPECT_LE(all->x0, render->x0);
  EXPECT_GE(all->x1, render->x1);
  auto collapsed = nodes_bounds(g, library(), {"render"}, {"render"});
  EXPECT_DOUBLE_EQ(collapsed->y1 - collapsed->y0, kNodeHeader);
  EXPECT_FALSE(nodes_bounds(g, library(), {"no_such_node"}).has_value());
}

TEST(CanvasGeometry, NewNodeGoesLeftOfTheInputItFeeds) {
  Point port{500, 300};
  Point p = place_left_of_input(port);
  EXPECT_LT(p.x + kNodeWidth, port.x) << "its output (right edge) is left of the input: the link runs forwards";
  EXPECT_NEAR(p.y + 0.5 * kNodeHeader, port.y, 1e-9) << "its output port is level with the input";
}

bool overlap(const Graph& g, const Node& a, const Node& b) {
  double ha = node_height(a, library().find(a.type), g), hb = node_height(b, library().find(b.type), g);
  return a.position[0] < b.position[0] + kNodeWidth && b.position[0] < a.position[0] + kNodeWidth &&
         a.position[1] < b.position[1] + hb && b.position[1] < a.position[1] + ha;
}

void expect_tidy(const Graph& g, const std::string& name) {
  for (size_t i = 0; i < g.nodes.size(); ++i)
    for (size_t j = i + 1; j < g.nodes.size(); ++j)
      EXPECT_FALSE(overlap(g, g.nodes[i], g.nodes[j]))
          << name << ": " << g.nodes[i].id << " overlaps " << g.nodes[j].id;
  for (const Link& l : g.links)
    EXPECT_LT(g.find(l.from.node)->position[0] + kNodeWidth, g.find(l.to.node)->position[0])
        << name << ": the link " << l.from.node << " -> " << l.to.node << " runs backwards";
}

TEST(AutoLayout, TidyGraphHasNoOverlapsAndForwardLinksAndIsOneUndoStep) {
  Graph g = load("graphs/composed/mandelbox-from-folds.json");
  // Scramble: every node on one spot.
  for (auto& n : g.nodes) n.position = {0, 0};
  g.find("render")->position = {900, 200};
  EditorDocument doc(library(), g);
  auto commands = tidy_layout_commands(doc.graph(), library());
  ASSERT_FALSE(commands.empty());
  doc.apply_group(commands, "tidy layout");
  expect_tidy(doc.graph(), "tidied");
  EXPECT_EQ(doc.graph().find("render")->position, (std::array<double, 2>{900, 200})) << "the output stays put";
  EXPECT_EQ(count_link_crossings(doc.graph(), library()), 0);
  EXPECT_LT(doc.graph().find("boxfold")->position[0], doc.graph().find("spherefold")->position[0])
      << "the chain reads left to right";
  EXPECT_TRUE(tidy_layout_commands(doc.graph(), library()).empty()) << "tidying a tidy layout changes nothing";
  EXPECT_EQ(doc.undo_label(), "tidy layout");
  doc.undo();
  EXPECT_EQ(doc.graph().find("boxfold")->position, (std::array<double, 2>{0, 0}));
  EXPECT_FALSE(doc.can_undo()) << "one step";
}

TEST(AutoLayout, ShippedGraphsAreTidy) {
  // The shipped graphs are laid out by `fxplorer tidy` (nodes that do not overlap, links that run
  // forwards); a hand edit that breaks that shows here.
  const auto files = fx::test::example_graph_files();
  ASSERT_GT(files.size(), 20u);
  for (const auto& file : files) expect_tidy(load_graph_file(file, library()), file.filename().string());
}

}  // namespace

namespace {

TEST(FileListing, FoldersFirstThenGraphsAndPngsSorted) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("fx_listing_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "zeta");
  fs::create_directories(dir / "alpha");
  fs::create_directories(dir / ".hidden");
  for (const char* f : {"b.json", "a.PNG", "notes.txt", "c.json", ".secret.json"}) std::ofstream(dir / f) << "x";
  fx::editor::Listing l = fx::editor::list_folder(dir / "alpha" / "..");
  EXPECT_EQ(l.folder, dir);
  std::vector<std::string> names;
  for (const auto& e : l.entries) names.push_back(e.name + (e.folder ? "/" : ""));
  EXPECT_EQ(names, (std::vector<std::string>{"alpha/", "zeta/", "a.PNG", "b.json", "c.json"}));
  fx::editor::Listing missing = fx::editor::list_folder(dir / "no_such_folder");
  EXPECT_TRUE(missing.entries.empty());
  EXPECT_NE(missing.error.find("no_such_folder"), std::string::npos) << missing.error;
  fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(CanvasGeometry, OverviewShowsNodesAndViewWhenZoomedIn) {
  using namespace fx::editor;
  Rect nodes{-500, 0, 900, 400};
  EXPECT_FALSE(overview(nodes, {-600, -50, 1000, 500}, {800, 300}, {180, 120}).has_value())
      << "all in view: no overview";
  Rect view{100, 100, 300, 175};  // zoomed in on a corner of the graph
  auto o = overview(nodes, view, {800, 300}, {180, 120});
  ASSERT_TRUE(o.has_value());
  EXPECT_LE(o->screen.x1 - o->screen.x0, 180.0 + 1e-9);
  EXPECT_LE(o->screen.y1 - o->screen.y0, 120.0 + 1e-9);
  EXPECT_NEAR(o->screen.x1, 792.0, 1e-9) << "in the bottom-right corner";
  EXPECT_NEAR(o->screen.y1, 292.0, 1e-9);
  Point a = o->to_screen({nodes.x0, nodes.y0}), b = o->to_screen({nodes.x1, nodes.y1});
  EXPECT_NEAR(a.x, o->screen.x0, 1e-9);
  EXPECT_NEAR(b.x, o->screen.x1, 1e-9);
  Point back = o->to_canvas(o->to_screen({123, 45}));
  EXPECT_NEAR(back.x, 123, 1e-9);
  EXPECT_NEAR(back.y, 45, 1e-9);
}

}  // namespace
