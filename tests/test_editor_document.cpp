// SPDX-License-Identifier: MIT
// The editor model without a window: commands, undo/redo, connect rules, clipboard, save.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "fx/graph_validation.h"
#include "model/canvas_geometry.h"
#include "model/editor_document.h"
#include "test_support.h"

namespace {

using namespace fx;
using namespace fx::editor;

const NodeLibrary& library() { return fx::test::builtin_library(); }

Graph mandelbulb() { return load_graph_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", library()); }

bool linked(const Graph& g, const std::string& from, const std::string& to, const std::string& port) {
  for (const auto& l : g.links)
    if (l.from.node == from && l.to.node == to && l.to.port == port) return true;
  return false;
}

TEST(EditorDocument, AddNodeUndoRedo) {
  EditorDocument doc(library(), mandelbulb());
  EXPECT_FALSE(doc.dirty());
  EXPECT_FALSE(doc.can_undo());
  Change c = doc.apply(AddNode{"box_fold", {10, 20}, ""});
  EXPECT_TRUE(has(c, Change::Topology));
  ASSERT_NE(doc.graph().find("box_fold"), nullptr);
  EXPECT_EQ(doc.graph().find("box_fold")->position[1], 20.0);
  EXPECT_EQ(doc.selection, std::set<std::string>{"box_fold"});
  EXPECT_TRUE(doc.dirty());
  doc.apply(AddNode{"box_fold", {0, 0}, ""});
  EXPECT_NE(doc.graph().find("box_fold_2"), nullptr);
  EXPECT_EQ(doc.undo_label(), "add box_fold");
  doc.undo();
  doc.undo();
  EXPECT_EQ(doc.graph().find("box_fold"), nullptr);
  EXPECT_FALSE(doc.dirty()) << "back at the opened state";
  doc.redo();
  EXPECT_NE(doc.graph().find("box_fold"), nullptr);
  EXPECT_TRUE(doc.can_redo());
  doc.apply(AddNode{"sphere_fold", {0, 0}, ""});
  EXPECT_FALSE(doc.can_redo()) << "a new edit drops the redo branch";
}

TEST(EditorDocument, GraphInfoEditsAreOneUndoStepPerFieldAndSaved) {
  EditorDocument doc(library(), mandelbulb());
  const std::string title = doc.graph().title;
  SetGraphInfo info{doc.graph().title, doc.graph().description, doc.graph().author};
  for (const char* typed : {"M", "My", "My box"}) {  // keystrokes merge while the field is edited
    info.title = typed;
    EXPECT_EQ(doc.apply(info, /*merge=*/true), Change::Layout) << "no pixel depends on the title";
  }
  doc.seal();
  info.author = "me";
  doc.apply(info, true);
  EXPECT_EQ(doc.graph().title, "My box");
  EXPECT_EQ(doc.graph().author, "me");
  EXPECT_EQ(doc.apply(info, true), Change::None) << "the same text is no edit";
  doc.undo();
  EXPECT_EQ(doc.graph().author, mandelbulb().author);
  EXPECT_EQ(doc.graph().title, "My box");
  doc.undo();
  EXPECT_EQ(doc.graph().title, title) << "the typed title was one step";
  doc.redo();
  EXPECT_NE(serialize_graph(doc.graph()).find("\"title\": \"My box\""), std::string::npos);
}

// F2's rename: everything that names the node follows it (links, the output, animation tracks,
// exposed params, the selection), one undo step; bad and taken ids are refused.
TEST(EditorDocument, RenameCarriesEveryReferenceAndUndoes) {
  Graph g = mandelbulb();
  g.animation = Animation{};
  g.animation->tracks.push_back({"bulb", "power", {{0.0, 8.0}, {1.0, 9.0}}});
  g.exposed = {"bulb.power", "sun.position"};
  EditorDocument doc(library(), g);
  doc.selection = {"bulb"};
  const Change c = doc.apply(RenameNode{"bulb", "hero"});
  EXPECT_TRUE(has(c, Change::Topology)) << "the uniforms are named after the id";
  EXPECT_EQ(doc.graph().find("bulb"), nullptr);
  ASSERT_NE(doc.graph().find("hero"), nullptr);
  EXPECT_TRUE(linked(doc.graph(), "hero", "render", "scene"));
  EXPECT_EQ(doc.graph().animation->tracks[0].node, "hero");
  EXPECT_EQ(doc.graph().exposed, (std::vector<std::string>{"hero.power", "sun.position"}));
  EXPECT_EQ(doc.selection, std::set<std::string>{"hero"});
  EXPECT_EQ(doc.undo_label(), "rename bulb to hero");
  EXPECT_TRUE(validate_graph(doc.graph(), library()).empty());

  doc.apply(RenameNode{"render", "out"});
  EXPECT_EQ(doc.graph().output, "out") << "the output follows";
  doc.undo();
  doc.undo();
  EXPECT_EQ(serialize_graph(doc.graph()), serialize_graph(g)) << "undo gives the graph back exactly";

  for (const char* bad : {"", "2bulb", "bulb-2", "a b"})
    EXPECT_THROW(doc.apply(RenameNode{"bulb", bad}), std::invalid_argument) << "'" << bad << "'";
  EXPECT_THROW(doc.apply(RenameNode{"bulb", "sun"}), std::invalid_argument) << "taken";
  EXPECT_THROW(doc.apply(RenameNode{"nobody", "x"}), std::invalid_argument);
  EXPECT_EQ(doc.apply(RenameNode{"bulb", "bulb"}), Change::None);
  EXPECT_EQ(serialize_graph(doc.graph()), serialize_graph(g)) << "nothing refused changed anything";
}

TEST(EditorDocument, NodePositionsCarryNoFloatNoise) {
  // The canvas hands over float mouse coordinates: 269.1f is 269.1000061035156 as a double.
  EditorDocument doc(library(), mandelbulb());
  doc.apply(AddNode{"torus", {244.0, static_cast<double>(269.1f)}, "t"});
  EXPECT_EQ(doc.graph().find("t")->position[1], 269.1);
  doc.apply(MoveNodes{{"t"}, {static_cast<double>(0.3f), static_cast<double>(-0.7f)}});
  EXPECT_EQ(doc.graph().find("t")->position[0], 244.3);
  EXPECT_EQ(doc.graph().find("t")->position[1], 268.4);
  EXPECT_NE(serialize_graph(doc.graph()).find("\"position\": [244.3, 268.4]"), std::string::npos)
      << serialize_graph(doc.graph());
}

TEST(EditorDocument, RefusesUnknownTypeAndSecondOutput) {
  EditorDocument doc(library(), mandelbulb());
  EXPECT_THROW(doc.apply(AddNode{"no_such_node", {0, 0}, ""}), std::invalid_argument);
  try {
    doc.apply(AddNode{"render", {0, 0}, ""});
    FAIL() << "a second render node was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("already has an output node"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(doc.can_undo()) << "refused edits leave no undo step";
}

TEST(EditorDocument, ConnectChecksTypesWithReasons) {
  EditorDocument doc(library(), mandelbulb());
  // colour output into the sdf scene input: refused, naming both ends and both types.
  ConnectCheck bad = doc.check_connect({"paint", "out"}, {"render", "scene"});
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.reason.find("color"), std::string::npos) << bad.reason;
  EXPECT_NE(bad.reason.find("sdf"), std::string::npos) << bad.reason;
  EXPECT_THROW(doc.apply(Connect{{"paint", "out"}, {"render", "scene"}}), std::invalid_argument);

  ConnectCheck self = doc.check_connect({"bulb", "out"}, {"bulb", "power"});
  EXPECT_FALSE(self.ok);

  // A compatible link into an occupied input replaces the old one.
  doc.apply(AddNode{"sphere", {0, 0}, ""});
  ConnectCheck ok = doc.check_connect({"sphere", "out"}, {"render", "scene"});
  EXPECT_TRUE(ok.ok) << ok.reason;
  ASSERT_TRUE(ok.replaces.has_value());
  EXPECT_EQ(ok.replaces->from.node, "bulb");
  doc.apply(Connect{{"sphere", "out"}, {"render", "scene"}});
  EXPECT_TRUE(linked(doc.graph(), "sphere", "render", "scene"));
  EXPECT_FALSE(linked(doc.graph(), "bulb", "render", "scene"));
  doc.undo();
  EXPECT_TRUE(linked(doc.graph(), "bulb", "render", "scene"));
  EXPECT_FALSE(linked(doc.graph(), "sphere", "render", "scene"));
}

TEST(EditorDocument, ConnectRefusesCycles) {
  EditorDocument doc(library(), mandelbulb());
  doc.apply(AddNode{"box_fold", {0, 0}, "a"});
  doc.apply(AddNode{"sphere_fold", {0, 0}, "b"});
  doc.apply(Connect{{"a", "out"}, {"b", "prev"}});
  ConnectCheck cycle = doc.check_connect({"b", "out"}, {"a", "prev"});
  EXPECT_FALSE(cycle.ok);
  EXPECT_NE(cycle.reason.find("cycle"), std::string::npos) << cycle.reason;
}

TEST(EditorDocument, ValueNodesDriveParams) {
  EditorDocument doc(library(), mandelbulb());
  doc.apply(AddNode{"float_value", {0, 0}, "k"});
  EXPECT_TRUE(doc.check_connect({"k", "out"}, {"bulb", "power"}).ok);
  EXPECT_FALSE(doc.check_connect({"k", "out"}, {"render", "camera_position"}).ok) << "float into a vec3 param";
  auto types = doc.compatible_node_types(PortType::Fold, /*from_input=*/true);
  ASSERT_FALSE(types.empty());
  for (const NodeDef* def : types) EXPECT_EQ(def->output, PortType::Fold) << def->name;
  auto takers = doc.compatible_node_types(PortType::Fold, /*from_input=*/false);
  EXPECT_TRUE(std::any_of(takers.begin(), takers.end(), [](const NodeDef* d) { return d->name == "iterate"; }));
}

TEST(EditorDocument, DeleteRemovesLinksAndUndoRestores) {
  EditorDocument doc(library(), mandelbulb());
  const size_t links = doc.graph().links.size();
  doc.apply(DeleteNodes{{"paint"}});
  EXPECT_EQ(doc.graph().find("paint"), nullptr);
  EXPECT_EQ(doc.graph().links.size(), links - 1);
  EXPECT_THROW(doc.apply(DeleteNodes{{"render"}}), std::invalid_argument);
  doc.undo();
  EXPECT_NE(doc.graph().find("paint"), nullptr);
  EXPECT_TRUE(linked(doc.graph(), "paint", "render", "color"));
}

TEST(EditorDocument, SliderDragIsOneUndoStep) {
  EditorDocument doc(library(), mandelbulb());
  for (double p = 8.0; p <= 10.0; p += 0.5)
    EXPECT_EQ(doc.apply(SetParam{"bulb", "power", p}, /*merge=*/true), Change::Params);
  doc.seal();
  doc.apply(SetParam{"bulb", "power", 3.0}, true);
  EXPECT_EQ(std::get<double>(doc.graph().find("bulb")->params.at("power")), 3.0);
  doc.undo();
  EXPECT_EQ(std::get<double>(doc.graph().find("bulb")->params.at("power")), 10.0);
  doc.undo();
  EXPECT_EQ(std::get<double>(doc.graph().find("bulb")->params.at("power")), 8.0);
  EXPECT_FALSE(doc.can_undo());
  EXPECT_THROW(doc.apply(SetParam{"bulb", "power", std::string("high")}), std::invalid_argument);
  EXPECT_THROW(doc.apply(SetParam{"bulb", "no_param", 1.0}), std::invalid_argument);
}

TEST(EditorDocument, NodeDragMergesAndPositionsAreSaved) {
  EditorDocument doc(library(), mandelbulb());
  const auto bulb = doc.graph().find("bulb")->position, sky = doc.graph().find("sky")->position;
  for (int i = 0; i < 5; ++i) doc.apply(MoveNodes{{"bulb", "sky"}, {10, -5}}, true);
  doc.seal();
  EXPECT_EQ(doc.graph().find("bulb")->position[0], bulb[0] + 50.0);
  EXPECT_EQ(doc.graph().find("sky")->position[1], sky[1] - 25.0);
  auto dir = std::filesystem::temp_directory_path() / "fx_editor_doc_test";
  std::filesystem::create_directories(dir);
  doc.save(dir / "moved.json");
  EXPECT_FALSE(doc.dirty());
  Graph back = load_graph_file(dir / "moved.json", library());
  EXPECT_EQ(back.find("bulb")->position[0], bulb[0] + 50.0);
  doc.undo();
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.graph().find("bulb")->position[0], bulb[0]);
  std::filesystem::remove_all(dir);
}

TEST(EditorDocument, CopyPasteBetweenGraphsRenamesAndKeepsInnerLinks) {
  EditorDocument a(library(), mandelbulb());
  a.apply(AddNode{"box_fold", {0, 0}, "bf"});
  a.apply(AddNode{"sphere_fold", {0, 0}, "sf"});
  a.apply(Connect{{"bf", "out"}, {"sf", "prev"}});
  a.apply(SetParam{"bf", "limit", 1.5});
  a.selection = {"bf", "sf", "render"};
  std::string clip = a.copy_selection();

  EditorDocument b(library(), mandelbulb());
  b.apply(AddNode{"box_fold", {0, 0}, "bf"});  // forces a rename on paste
  b.apply(Paste{clip, {100, 0}});
  EXPECT_EQ(b.selection.size(), 2u) << "the render node is not pasted into a graph that has one";
  ASSERT_NE(b.graph().find("bf_2"), nullptr);
  ASSERT_NE(b.graph().find("sf"), nullptr);
  EXPECT_TRUE(linked(b.graph(), "bf_2", "sf", "prev"));
  EXPECT_EQ(std::get<double>(b.graph().find("bf_2")->params.at("limit")), 1.5);
  EXPECT_EQ(b.graph().find("bf_2")->position[0], 100.0);
  EXPECT_TRUE(validate_graph(b.graph(), library()).empty());
  EXPECT_THROW(b.apply(Paste{"not json", {0, 0}}), std::invalid_argument);
  b.undo();
  EXPECT_EQ(b.graph().find("sf"), nullptr);
}

TEST(EditorDocument, DuplicateCopiesSelection) {
  EditorDocument doc(library(), mandelbulb());
  const double paint_y = doc.graph().find("paint")->position[1];
  doc.apply(DuplicateNodes{{"bulb", "paint"}, {30, 30}});
  EXPECT_NE(doc.graph().find("bulb_2"), nullptr);
  EXPECT_NE(doc.graph().find("paint_2"), nullptr);
  EXPECT_EQ(doc.selection, (std::set<std::string>{"bulb_2", "paint_2"}));
  EXPECT_EQ(doc.graph().find("paint_2")->position[1], paint_y + 30.0);
}

// The canvas's duplicate and paste (free_space): the new nodes overlap none of the others, and a
// paste is centred on the given point when that is free.
TEST(EditorDocument, CanvasPastesAndDuplicatesLandInFreeSpace) {
  const auto overlaps_any = [](const EditorDocument& d, const std::set<std::string>& ids) {
    const auto mine = nodes_bounds(d.graph(), d.library(), ids);
    for (const Node& n : d.graph().nodes) {
      if (ids.count(n.id)) continue;
      const auto r = nodes_bounds(d.graph(), d.library(), {n.id});
      if (r->x0 < mine->x1 && mine->x0 < r->x1 && r->y0 < mine->y1 && mine->y0 < r->y1) return true;
    }
    return false;
  };
  EditorDocument doc(library(), mandelbulb());
  doc.apply(DuplicateNodes{{"bulb", "paint"}, {30, 30}});
  EXPECT_TRUE(overlaps_any(doc, doc.selection)) << "the plain duplicate lands on its originals (as before)";
  doc.undo();
  doc.apply(DuplicateNodes{{"bulb", "paint"}, {30, 30}, true});
  EXPECT_EQ(doc.selection, (std::set<std::string>{"bulb_2", "paint_2"}));
  EXPECT_FALSE(overlaps_any(doc, doc.selection));
  EXPECT_EQ(doc.graph().find("paint_2")->position[0], doc.graph().find("paint")->position[0] + 30.0)
      << "moved down, not sideways, when a place below is free";

  const std::string clip = doc.copy_selection();
  doc.apply(Paste{clip, {0, 0}, std::array<double, 2>{2000.0, 2000.0}, true});
  const auto far = nodes_bounds(doc.graph(), doc.library(), doc.selection);
  EXPECT_NEAR(0.5 * (far->x0 + far->x1), 2000.0, 0.01) << "centred on the view's centre, which is free";
  EXPECT_NEAR(0.5 * (far->y0 + far->y1), 2000.0, 0.01);
  const auto bulb = nodes_bounds(doc.graph(), doc.library(), {"bulb"});
  doc.apply(Paste{clip, {0, 0}, std::array<double, 2>{0.5 * (bulb->x0 + bulb->x1), 0.5 * (bulb->y0 + bulb->y1)}, true});
  EXPECT_FALSE(overlaps_any(doc, doc.selection)) << "over the bulb: moved on to free space";
  for (const Node& n : doc.graph().nodes)
    EXPECT_EQ(n.position[0], std::round(n.position[0] * 100.0) / 100.0) << n.id << ": to a hundredth";

  // A node from the add menu opened over the bulb: moved on to free space; a plain AddNode stays put.
  const std::array<double, 2> at = doc.graph().find("bulb")->position;
  AddNode add{"sphere", at, "ball"};
  doc.apply(add);
  EXPECT_TRUE(overlaps_any(doc, {"ball"})) << "the plain add lands where it is asked to";
  doc.undo();
  add.free_space = true;
  doc.apply(add);
  EXPECT_FALSE(overlaps_any(doc, {"ball"})) << "the canvas's add moves on to free space";
  EXPECT_EQ(doc.graph().find("ball")->position[0], at[0]) << "below the place asked for, when that is free";
}

TEST(EditorDocument, GroupIsOneStepAndRollsBackOnFailure) {
  EditorDocument doc(library(), mandelbulb());
  doc.apply_group({AddNode{"sphere", {0, 0}, "ball"}, Connect{{"ball", "out"}, {"render", "scene"}}}, "add sphere");
  EXPECT_TRUE(linked(doc.graph(), "ball", "render", "scene"));
  doc.undo();
  EXPECT_EQ(doc.graph().find("ball"), nullptr);
  EXPECT_TRUE(linked(doc.graph(), "bulb", "render", "scene"));
  EXPECT_THROW(doc.apply_group({AddNode{"sphere", {0, 0}, "ball"}, Connect{{"ball", "out"}, {"render", "color"}}}, "x"),
               std::invalid_argument);
  EXPECT_EQ(doc.graph().find("ball"), nullptr) << "a failed group leaves nothing behind";
}

TEST(EditorDocument, ReloadIsUndoable) {
  EditorDocument doc(library(), mandelbulb());
  Graph edited = doc.graph();
  edited.find("bulb")->params["power"] = 3.0;
  doc.apply(ReplaceGraph{edited, "reload"});
  EXPECT_EQ(std::get<double>(doc.graph().find("bulb")->params.at("power")), 3.0);
  doc.undo();
  EXPECT_EQ(std::get<double>(doc.graph().find("bulb")->params.at("power")), 8.0);
}

// Builds the composed Mandelbox from folds through commands only, and checks it generates.
TEST(EditorDocument, ComposedMandelboxByCommands) {
  EditorDocument doc(library(), mandelbulb());
  doc.apply(AddNode{"box_fold", {0, 0}, "box"});
  doc.apply(AddNode{"sphere_fold", {0, 0}, "ball"});
  doc.apply(AddNode{"scale_offset", {0, 0}, "scale"});
  doc.apply(AddNode{"iterate", {0, 0}, "loop"});
  doc.apply(Connect{{"box", "out"}, {"ball", "prev"}});
  doc.apply(Connect{{"ball", "out"}, {"scale", "prev"}});
  doc.apply(Connect{{"scale", "out"}, {"loop", "steps"}});
  doc.apply(Connect{{"loop", "out"}, {"render", "scene"}});
  doc.apply(DeleteNodes{{"bulb"}});
  EXPECT_TRUE(validate_graph(doc.graph(), library()).empty());
  GeneratedShader shader = generate_shader(doc.graph(), library());
  EXPECT_NE(shader.source.find("[loop] iterate"), std::string::npos);
}

}  // namespace

#include "model/camera.h"
#include "model/input_replay.h"

namespace {

TEST(EditorCamera, OrbitKeepsDistanceAndZoomApproaches) {
  fx::editor::Camera cam;
  cam.set({0, 0, -3}, {0, 0, 0});
  cam.orbit(100, 30);
  EXPECT_NEAR(cam.distance(), 3.0, 1e-9);
  EXPECT_GT(std::abs(cam.position()[0]), 0.1);
  cam.zoom(2);
  EXPECT_NEAR(cam.distance(), 3.0 * 0.85 * 0.85, 1e-9);
}

TEST(EditorCamera, FlySpeedFollowsSurfaceDistanceAndTime) {
  fx::editor::Camera cam;
  cam.set({0, 0, -3}, {0, 0, 0});
  fx::editor::FlyKeys keys;
  keys.forward = true;
  cam.fly(keys, 0.5, 0.2);  // half a second at 0.2 units/s
  EXPECT_NEAR(cam.position()[2], -3.0 + 0.1, 1e-9);
  EXPECT_NEAR(cam.distance(), 3.0, 1e-9) << "the target moves along";
  fx::editor::Camera twice = cam;
  cam.fly(keys, 0.1, 0.2);
  cam.fly(keys, 0.1, 0.2);
  twice.fly(keys, 0.2, 0.2);
  EXPECT_NEAR(cam.position()[2], twice.position()[2], 1e-9) << "frame-rate independent";
  cam.look(50, 0);
  EXPECT_NEAR(cam.distance(), 3.0, 1e-9);
}

// A camera whose up is z (an imported Mandelbulber2 scene) orbits about z and moves up along z,
// as the same camera turned from y up would: the moves are the y-up ones in its frame.
TEST(EditorCamera, OrbitAndFlyTurnAboutTheCamerasUp) {
  fx::editor::Camera z_up;
  z_up.set({0, -3, 0}, {0, 0, 0}, {0, 0, 2});
  EXPECT_NEAR(z_up.up()[2], 1.0, 1e-12) << "normalised";
  z_up.orbit(100, 0);
  EXPECT_NEAR(z_up.position()[2], 0.0, 1e-9) << "a horizontal drag keeps the height along up";
  EXPECT_NEAR(z_up.distance(), 3.0, 1e-9);
  EXPECT_GT(std::abs(z_up.position()[0]), 0.5) << "it went round";
  z_up.orbit(0, 40);
  EXPECT_GT(std::abs(z_up.position()[2]), 0.3) << "a vertical drag climbs along up";
  fx::editor::Camera flyer;
  flyer.set({0, -3, 0}, {0, 0, 0}, {0, 0, 1});
  fx::editor::FlyKeys keys;
  keys.up = true;
  flyer.fly(keys, 1.0, 0.5);
  EXPECT_NEAR(flyer.position()[2], 0.5, 1e-9) << "E moves along up";
  EXPECT_NEAR(flyer.position()[1], -3.0, 1e-9);
  // Y up: the frame is the identity, so the moves are what they were before cameras had an up.
  fx::editor::Camera plain, explicit_y;
  plain.set({0, 0, -3}, {0, 0, 0});
  explicit_y.set({0, 0, -3}, {0, 0, 0}, {0, 1, 0});
  plain.orbit(70, 20);
  explicit_y.orbit(70, 20);
  for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(plain.position()[c], explicit_y.position()[c]);
}

TEST(EditorReplay, ParsesCommandsIntoFrames) {
  auto frames = fx::editor::parse_replay(
      "# a test\nmove 10 20\ndrag 10 20 30 40 2\nkey z ctrl\nwait 3\nscreenshot a.png\n", "t.replay");
  // move(1) + drag(1 + 1 + 2 + 1) + key(2) + wait(3) + screenshot(1)
  ASSERT_EQ(frames.size(), 12u);
  EXPECT_EQ(frames[0].mouse_x, 10);
  EXPECT_TRUE(frames[2].buttons[0]);
  EXPECT_EQ(frames[4].mouse_y, 40);
  EXPECT_FALSE(frames[5].buttons[0]);
  EXPECT_TRUE(frames[6].keys.count("z") && frames[6].ctrl);
  EXPECT_TRUE(frames[7].keys.empty());
  EXPECT_EQ(frames[11].screenshot, "a.png");
  EXPECT_THROW(fx::editor::parse_replay("jump 1\n", "t.replay"), std::invalid_argument);
  // clipboard: the rest of the line, spaces and all, set on one frame only.
  auto clip = fx::editor::parse_replay("clipboard {\"nodes\": [1]}\nwait 1\n", "t.replay");
  ASSERT_EQ(clip.size(), 2u);
  EXPECT_TRUE(clip[0].set_clipboard);
  EXPECT_EQ(clip[0].clipboard, "{\"nodes\": [1]}");
  EXPECT_FALSE(clip[1].set_clipboard);
  EXPECT_EQ(fx::editor::parse_replay("throw boom now\n", "t.replay")[0].throw_message, "boom now");
  EXPECT_EQ(fx::editor::parse_replay("drop a.json\n", "t.replay")[0].dropped, "a.json");
}

}  // namespace

namespace {

using Vec3 = std::array<double, 3>;

Vec3 saved_camera_position(const std::filesystem::path& file) {
  Graph g = load_graph_file(file, library());
  auto v = value_components(g.find(g.output)->params.at("camera_position"));
  return {v.at(0), v.at(1), v.at(2)};
}

TEST(EditorDocument, CameraMovesAreUndoableMergedAndDirty) {
  EditorDocument doc(library(), mandelbulb());
  const auto start = doc.camera();
  ASSERT_TRUE(start.has_value());
  EXPECT_EQ(start->position, (Vec3{2.0, 0.9, -1.1}));
  EXPECT_EQ(doc.apply(SetCamera{start->position, start->target}, true), Change::None) << "no move, no step";
  EXPECT_FALSE(doc.can_undo());
  EXPECT_FALSE(doc.dirty());

  // One orbit gesture: several moves, one undo step.
  EXPECT_EQ(doc.apply(SetCamera{{3, 0, 0}, {0, 0, 0}}, true), Change::Camera);
  EXPECT_TRUE(doc.dirty()) << "a camera move is an unsaved change";
  doc.apply(SetCamera{{4, 0, 0}, {0, 0, 0}}, true);
  doc.apply(SetCamera{{5, 1, 0}, {0, 0, 0}}, true);
  EXPECT_EQ(doc.camera()->position, (Vec3{5, 1, 0}));
  EXPECT_EQ(doc.undo_label(), "camera");

  // A param edit between gestures keeps the camera, and its undo does too.
  doc.apply(SetParam{"bulb", "power", 6.0});
  EXPECT_EQ(doc.camera()->position, (Vec3{5, 1, 0}));
  doc.undo();
  EXPECT_EQ(doc.camera()->position, (Vec3{5, 1, 0}));

  // The next gesture is its own step.
  doc.apply(SetCamera{{6, 0, 0}, {0, 1, 0}}, true);
  doc.undo();
  EXPECT_EQ(doc.camera()->position, (Vec3{5, 1, 0}));
  doc.undo();
  EXPECT_EQ(doc.camera()->position, start->position) << "the whole first gesture was one step";
  EXPECT_FALSE(doc.dirty()) << "back at the file's camera";
  doc.redo();

  auto dir = std::filesystem::temp_directory_path() / ("fx_doc_camera_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  doc.save(dir / "g.json");
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(saved_camera_position(dir / "g.json"), (Vec3{5, 1, 0})) << "the camera is saved into the render node";
  std::filesystem::remove_all(dir);
}

TEST(EditorDocument, PasteRefusesWhatTheLoaderWouldRefuseAndLeavesTheGraph) {
  EditorDocument doc(library(), mandelbulb());
  const std::string before = serialize_graph(doc.graph());
  const std::string long_id(100000, 'a');
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"not json", "does not hold fxplorer nodes"},
      {"{\"nodes\":[1]}", "/nodes/0"},
      {"{\"nodes\":[{\"id\":\"s\",\"type\":\"sphere\",\"position\":[\"left\",0]}]}", "/nodes/0/position"},
      {"{\"nodes\":[{\"id\":\"s\",\"type\":\"sphere\",\"params\":{\"radius\":1e300}}]}", "radius"},
      {"{\"nodes\":[{\"id\":\"s\",\"type\":\"sphere\",\"params\":{\"nope\":1}}]}", "unknown param 'nope'"},
      {"{\"nodes\":[{\"id\":\"s\",\"type\":\"sphere\",\"params\":{\"radius\":[[1]]}}]}", "/nodes/0/params/radius"},
      {"{\"nodes\":[{\"id\":\"s\",\"type\":\"sphere\",\"params\":{\"radius\":{\"x\":[1,2]}}}]}",
       "/nodes/0/params/radius"},
      {"{\"nodes\":[{\"id\":\"it\",\"type\":\"iterate\",\"params\":{\"estimate\":\"cubic\"}}]}", "estimate"},
      {"{\"nodes\":[{\"id\":\"a\",\"type\":\"box_fold\"},{\"id\":\"b\",\"type\":\"sphere_fold\"}],"
       "\"links\":[{\"from\":\"a.out\",\"to\":\"b.nope\"}]}",
       "no input or param 'nope'"},
      {"{\"nodes\":[{\"id\":\"a\",\"type\":\"box_fold\"}],\"links\":[{\"from\":\"a.out\",\"to\":\"bulb.power\"}]}",
       "does not hold"},
      {"{\"nodes\":[{\"id\":\"a\",\"type\":\"box_fold\"},{\"id\":\"a\",\"type\":\"box_fold\"}]}",
       "two clipboard nodes"},
      {"{\"nodes\":[{\"id\":\"" + long_id + "\",\"type\":\"" + long_id + "\"}]}", "unknown node type"},
      {"{\"nodes\":[{\"id\":\"s\",\"type\":\"sphere\",\"params\":{\"radius\":" + deep + "}}]}", "nested more than"},
      {"{\"nodes\":[]}", "nothing to paste"},
  };
  for (const auto& [clipboard, expected] : bad) {
    const std::string shown = clipboard.substr(0, 80);
    try {
      doc.apply(Paste{clipboard});
      ADD_FAILURE() << "pasted: " << shown;
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(expected), std::string::npos) << shown << "\n -> " << message;
      EXPECT_LE(message.size(), 200u) << "messages stay one short line: " << shown;
    }
    EXPECT_EQ(serialize_graph(doc.graph()), before) << shown;
    EXPECT_FALSE(doc.can_undo()) << shown;
  }
  // The same reader takes a fragment without the file header, checked the same way.
  doc.apply(Paste{
      "{\"nodes\":[{\"id\":\"ball\",\"type\":\"sphere\",\"position\":[10,20],\"params\":{\"radius\":0.5}}]}", {5, 5}});
  ASSERT_NE(doc.graph().find("ball"), nullptr);
  EXPECT_EQ(doc.graph().find("ball")->position[0], 15.0);
  EXPECT_TRUE(validate_graph(doc.graph(), library()).empty());
}

TEST(EditorDocument, PastedIdsStayDistinctAcrossManyCopies) {
  EditorDocument doc(library(), mandelbulb());
  const std::string clip = "{\"nodes\":[{\"id\":\"box_fold_2\",\"type\":\"box_fold\"}]}";
  std::set<std::string> ids;
  for (int i = 0; i < 50; ++i) {
    doc.apply(Paste{clip});
    ids.insert(*doc.selection.begin());
  }
  EXPECT_EQ(ids.size(), 50u);
  EXPECT_TRUE(ids.count("box_fold_2") && ids.count("box_fold") && ids.count("box_fold_50"))
      << "suffixes continue from the stem";
  EXPECT_TRUE(validate_graph(doc.graph(), library()).empty());
}

}  // namespace
