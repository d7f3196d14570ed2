// SPDX-License-Identifier: MIT
// Editing inside a group as the canvas and the inspector do (model/group_commands.h, GroupScope):
// each edit on the inner document is one undo step of the top document, a drag merges, nested
// groups, a problem's path enters the groups, and the exposed param's fields.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "fx/codegen.h"
#include "fx/glsl_validator.h"
#include "model/group_commands.h"
#include "render_test_support.h"

namespace {

using namespace fx;
using namespace fx::editor;
namespace fs = std::filesystem;
const NodeLibrary& library() { return test::builtin_library(); }

// The composed Mandelbox with its fold chain grouped as "group".
EditorDocument grouped_mandelbox() {
  EditorDocument doc(library(), load_graph_file(FX_SOURCE_DIR "/graphs/composed/mandelbox-from-folds.json", library()));
  doc.selection = {"boxfold", "spherefold", "scaleadd"};
  doc.apply(group_selection(doc));
  return doc;
}

double inner_param(const EditorDocument& doc, const GroupPath& path, const std::string& node, const std::string& p) {
  return std::get<double>(graph_at(doc.graph(), path)->find(node)->params.at(p));
}

TEST(GroupScope, EditsInsideAreUndoStepsOfTheDocument) {
  EditorDocument doc = grouped_mandelbox();
  GroupScope scope;
  EXPECT_EQ(scope.open(doc), nullptr) << "at the top the canvas draws the document itself";
  EXPECT_FALSE(scope.enter(doc, "render")) << "only an inline group can be entered";
  ASSERT_TRUE(scope.enter(doc, "group"));
  EXPECT_EQ(breadcrumb(scope.path()), "graph > group");

  auto inner = scope.open(doc);
  ASSERT_NE(inner, nullptr);
  EXPECT_EQ(inner->graph().nodes.size(), 3u);
  inner->select_only("boxfold");
  // A slider drag: three merged SetParams, one undo step of the top document.
  const long steps_before = doc.revision();
  for (double v : {1.1, 1.2, 1.3}) {
    auto lifted = scope.lift(doc, *inner, {SetParam{"boxfold", "limit", v}}, /*merge=*/true);
    ASSERT_TRUE(lifted);
    doc.apply(*lifted, true);
    inner = scope.open(doc);
  }
  doc.seal();
  EXPECT_EQ(inner_param(doc, scope.path(), "boxfold", "limit"), 1.3);
  EXPECT_EQ(scope.selection, std::set<std::string>{"boxfold"}) << "the inner selection is kept across frames";
  EXPECT_EQ(doc.undo_label(), "set boxfold.limit in group");
  doc.undo();
  EXPECT_EQ(inner_param(doc, scope.path(), "boxfold", "limit"), 1.0) << "one undo takes back the whole drag";
  EXPECT_EQ(doc.undo_label(), "group 3 nodes");
  doc.redo();
  EXPECT_EQ(inner_param(doc, scope.path(), "boxfold", "limit"), 1.3);
  EXPECT_NE(doc.revision(), steps_before);

  // The group's output node cannot be deleted from inside; nothing changes.
  inner = scope.open(doc);
  EXPECT_THROW(scope.lift(doc, *inner, {DeleteNodes{{"scaleadd"}}}, false), std::invalid_argument);
  ASSERT_NE(graph_at(doc.graph(), scope.path())->find("scaleadd"), nullptr);

  // Undo of the group itself: the path no longer exists and the scope goes up.
  while (doc.can_undo()) doc.undo();
  EXPECT_EQ(scope.open(doc), nullptr);
  EXPECT_FALSE(scope.inside());
}

TEST(GroupScope, NestedGroupsAndProblemPaths) {
  EditorDocument doc = grouped_mandelbox();
  GroupScope scope;
  ASSERT_TRUE(scope.enter(doc, "group"));
  auto inner = scope.open(doc);
  inner->selection = {"boxfold", "spherefold"};
  // Ctrl+G inside: the inner document's command, lifted.
  auto lifted = scope.lift(doc, *inner, {group_selection(*inner)}, false);
  ASSERT_TRUE(lifted);
  doc.apply(*lifted);
  ASSERT_TRUE(scope.enter(doc, "group"));  // the inner group is also called "group"
  EXPECT_EQ(breadcrumb(scope.path()), "graph > group > group");
  inner = scope.open(doc);
  ASSERT_NE(inner, nullptr);
  EXPECT_NE(inner->graph().find("spherefold"), nullptr);
  generate_shader(doc.graph(), library());  // the nested graph is a whole graph

  // Leaving selects the group left, at the level above.
  scope.leave(doc, 1);
  EXPECT_EQ(scope.selection, std::set<std::string>{"group"});
  scope.leave(doc, 0);
  EXPECT_EQ(doc.selection, std::set<std::string>{"group"});

  // A problem's path enters the groups and selects the node inside.
  EXPECT_EQ(scope.show(doc, "group/group/boxfold"), "boxfold");
  EXPECT_EQ(scope.path(), (GroupPath{"group", "group"}));
  EXPECT_EQ(scope.selection, std::set<std::string>{"boxfold"});
  EXPECT_EQ(scope.show(doc, "group/nothing"), "");
  EXPECT_EQ(scope.show(doc, "render"), "render");
  EXPECT_FALSE(scope.inside());
  EXPECT_EQ(doc.selection, std::set<std::string>{"render"});
}

TEST(GroupScope, ExposedParamNameRangeAndDoc) {
  EditorDocument doc = grouped_mandelbox();
  doc.apply(set_exposed(doc, "group", {"scaleadd", "scale"}, true));
  doc.apply(SetParam{"group", "scale", 2.25});
  GroupParam p = doc.graph().find("group")->group->params.at(0);
  p.name = "box_scale";
  p.range = std::array<double, 2>{1.5, 3.0};
  p.doc = "the Mandelbox scale";
  doc.apply(edit_exposed(doc, "group", "scale", p));
  const Node& g = *doc.graph().find("group");
  EXPECT_EQ(g.group->params.at(0).name, "box_scale");
  EXPECT_EQ(std::get<double>(g.params.at("box_scale")), 2.25) << "the value follows the rename";
  EXPECT_EQ(g.params.count("scale"), 0u);
  const NodeDef* def = node_def_of(g, library());
  ASSERT_NE(def, nullptr);
  ASSERT_NE(def->find_param("box_scale"), nullptr);
  EXPECT_EQ(def->find_param("box_scale")->doc, "the Mandelbox scale");
  const GeneratedShader shader = generate_shader(doc.graph(), library());
  ASSERT_NE(shader.find_param("group", "box_scale"), nullptr);
  EXPECT_EQ(shader.find_param("group", "box_scale")->value, std::vector<double>{2.25});
  // Refused: a taken name, an empty range; the document is unchanged.
  doc.apply(set_exposed(doc, "group", {"boxfold", "limit"}, true));
  GroupParam limit = doc.graph().find("group")->group->params.at(1);
  limit.name = "box_scale";
  EXPECT_THROW(edit_exposed(doc, "group", "limit", limit), std::invalid_argument);
  limit.name = "limit";
  limit.range = std::array<double, 2>{2.0, 1.0};
  EXPECT_THROW(edit_exposed(doc, "group", "limit", limit), std::invalid_argument);
}

TEST(GroupScope, SaveRefusesATakenName) {
  EditorDocument doc = grouped_mandelbox();
  const fs::path folder = fs::temp_directory_path() / ("fx_scope_save_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  EXPECT_THROW(save_group_as_node(doc, "group", "box_fold", folder), std::invalid_argument) << "a built-in type";
  save_group_as_node(doc, "group", "my_step", folder);
  EXPECT_THROW(save_group_as_node(doc, "group", "my_step", folder), std::invalid_argument) << "never overwritten";
  fs::remove_all(folder);
}

// The viewer's node-library reload in a development build (the source nodes/ folder read into an
// empty library, plus the per-user folder a saved group went to) gives a library whose shaders
// compile: prelude.glsl is read before the fragments that use it (core/folds.glsl).
TEST(GroupScope, ReloadedSourceLibraryCompilesTheFolds) {
  NodeLibrary fresh;
  std::vector<Diagnostic> problems;
  fresh.add_directory(FX_SOURCE_DIR "/nodes", problems);
  ASSERT_TRUE(problems.empty()) << problems[0].to_string();
  const Graph g = load_graph_file(FX_SOURCE_DIR "/graphs/composed/mandelbox-from-folds.json", fresh);
  const ValidationResult result = validate_generated(generate_shader(g, fresh), GlslDialect::Desktop450);
  EXPECT_TRUE(result.ok) << result.log;
}

}  // namespace
