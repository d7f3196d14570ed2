// SPDX-License-Identifier: MIT
// The editor's group edits without a window (editor/model/group_commands.h): Ctrl+G on the
// composed Mandelbox's fold chain, exposing a param, editing inside the group (Tab), undo and
// redo, Ctrl+Alt+G, and "save group as node" used from a new graph.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "model/group_commands.h"

namespace {

using namespace fx;
using namespace fx::editor;
namespace fs = std::filesystem;

const NodeLibrary& library() {
  static const NodeLibrary lib = NodeLibrary::builtin();
  return lib;
}

Graph mandelbox() { return load_graph_file(FX_SOURCE_DIR "/graphs/composed/mandelbox-from-folds.json", library()); }

std::vector<std::string> sorted_links(const Graph& g) {
  std::vector<std::string> out;
  for (const auto& l : g.links) out.push_back(l.from.node + "." + l.from.port + ">" + l.to.node + "." + l.to.port);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(EditorGroups, GroupExposeEditInsideUngroupAllUndoable) {
  EditorDocument doc(library(), mandelbox());
  const std::string original = serialize_graph(doc.graph());
  doc.selection = {"boxfold", "spherefold", "scaleadd"};
  doc.apply(group_selection(doc));
  ASSERT_NE(doc.graph().find("group"), nullptr);
  EXPECT_EQ(doc.graph().find("boxfold"), nullptr);
  EXPECT_EQ(doc.undo_label(), "group 3 nodes");
  generate_shader(doc.graph(), library());  // still a whole graph

  // The inspector exposes the scale; the group node's param then drives the shader's uniform.
  doc.apply(set_exposed(doc, "group", {"scaleadd", "scale"}, true));
  doc.apply(SetParam{"group", "scale", 2.5});
  const GeneratedShader shader = generate_shader(doc.graph(), library());
  ASSERT_NE(shader.find_param("group", "scale"), nullptr);
  EXPECT_EQ(shader.find_param("group", "scale")->value, std::vector<double>{2.5});

  // Tab: the canvas shows the inner graph; an edit there is an edit of the whole graph.
  const GroupPath inside{"group"};
  EXPECT_EQ(breadcrumb(inside), "graph > group");
  const Graph* inner = graph_at(doc.graph(), inside);
  ASSERT_NE(inner, nullptr);
  EXPECT_EQ(inner->nodes.size(), 3u);
  Graph moved = *inner;
  moved.find("boxfold")->params["limit"] = 1.5;
  const Graph before_inner_edit = doc.graph();
  doc.apply(ReplaceGraph{with_graph_at(doc.graph(), inside, moved), "edit inside"});
  EXPECT_EQ(std::get<double>(graph_at(doc.graph(), inside)->find("boxfold")->params.at("limit")), 1.5);
  // Copy on write: the undo step's graph kept its own group.
  EXPECT_EQ(std::get<double>(graph_at(before_inner_edit, inside)->find("boxfold")->params.at("limit")), 1.0);
  doc.undo();
  EXPECT_EQ(std::get<double>(graph_at(doc.graph(), inside)->find("boxfold")->params.at("limit")), 1.0);

  // Hiding the param again keeps the value, inside.
  doc.apply(set_exposed(doc, "group", {"scaleadd", "scale"}, false));
  EXPECT_EQ(std::get<double>(graph_at(doc.graph(), inside)->find("scaleadd")->params.at("scale")), 2.5);
  doc.undo();

  // Ctrl+Alt+G: the nodes come back with the group's value; undoing everything gives the file back.
  doc.apply(ungroup(doc, "group"));
  EXPECT_EQ(std::get<double>(doc.graph().find("scaleadd")->params.at("scale")), 2.5);
  EXPECT_EQ(doc.graph().find("group"), nullptr);
  while (doc.can_undo()) doc.undo();
  EXPECT_EQ(serialize_graph(doc.graph()), original);
  doc.redo();
  EXPECT_NE(doc.graph().find("group"), nullptr);

  // Refused: the output node in the selection.
  EditorDocument other(library(), mandelbox());
  other.selection = {"scaleadd", "render"};
  EXPECT_THROW(other.apply(group_selection(other)), std::invalid_argument);
  EXPECT_FALSE(other.can_undo());
}

TEST(EditorGroups, GroupUngroupRoundTripLeavesTheGraph) {
  EditorDocument doc(library(), mandelbox());
  const Graph original = doc.graph();
  doc.selection = {"boxfold", "spherefold", "scaleadd"};
  doc.apply(group_selection(doc));
  doc.apply(ungroup(doc, "group"));
  EXPECT_EQ(sorted_links(doc.graph()), sorted_links(original));
  Graph same = doc.graph();
  same.links = original.links;
  EXPECT_EQ(serialize_graph(same), serialize_graph(original));
}

TEST(EditorGroups, SavedGroupIsANodeOfANewGraph) {
  const fs::path folder = fs::temp_directory_path() / ("fx_editor_groups_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  EditorDocument doc(library(), mandelbox());
  doc.selection = {"boxfold", "spherefold", "scaleadd"};
  doc.apply(group_selection(doc));
  doc.apply(set_exposed(doc, "group", {"scaleadd", "scale"}, true));
  EXPECT_THROW(save_group_as_node(doc, "group", "group", folder), std::invalid_argument);
  fs::path written;
  const ReplaceGraph use = save_group_as_node(doc, "group", "my_box_step", folder, {}, &written);
  EXPECT_EQ(written, folder / "my_box_step.json");
  ASSERT_TRUE(fs::exists(written));

  // The library reloaded with the folder has the node; the document then uses it by name.
  NodeLibrary lib = NodeLibrary::builtin();
  std::vector<Diagnostic> problems;
  lib.add_directory(folder, problems);
  ASSERT_TRUE(problems.empty()) << problems[0].to_string();
  const NodeDef* def = lib.find("my_box_step");
  ASSERT_NE(def, nullptr);
  ASSERT_NE(def->find_param("scale"), nullptr);
  EditorDocument same(lib, doc.graph());
  same.apply(use);
  EXPECT_EQ(same.graph().find("group")->type, "my_box_step");
  EXPECT_EQ(same.graph().find("group")->group_hash, def->group_hash);
  const std::string saved = serialize_graph(same.graph());
  generate_shader(parse_graph(saved, "g.json", lib), lib);

  // A new graph: render + iterate + the saved step, added like any node.
  Graph fresh;
  fresh.nodes.push_back({"render", "render", {}, {400, 0}});
  fresh.nodes.push_back({"fractal", "iterate", {}, {200, 0}});
  EditorDocument doc2(lib, fresh);
  doc2.apply(AddNode{"my_box_step", {0, 0}, ""});
  ASSERT_NE(doc2.graph().find("my_box_step"), nullptr);
  EXPECT_EQ(doc2.graph().find("my_box_step")->group_hash, def->group_hash);  // versioned from the start
  doc2.apply(Connect{{"my_box_step", "out"}, {"fractal", "steps"}});
  doc2.apply(Connect{{"fractal", "out"}, {"render", "scene"}});
  doc2.apply(SetParam{"my_box_step", "scale", 2.2});
  const GeneratedShader shader = generate_shader(doc2.graph(), lib);
  EXPECT_NE(shader.source.find("// [my_box_step/boxfold] box_fold"), std::string::npos);
  EXPECT_EQ(shader.find_param("my_box_step", "scale")->value, std::vector<double>{2.2});
  fs::remove_all(folder);
}

}  // namespace
