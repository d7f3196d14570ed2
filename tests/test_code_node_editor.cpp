// SPDX-License-Identifier: MIT
// The editor's code-node edits without a window (model/code_commands.h): the add menu's entries
// add a working code node, a burst of body edits is one undo step, float params are added and
// removed (refused while the body uses them), a bad edit is refused with the reason. The
// viewer's editor (glslang off the UI thread) is driven through the real UI in
// tests/test_editor_viewer.cpp (ViewerWindow.ReplayCodeNodeTypedCheckedFixedAndSaved).
#include <gtest/gtest.h>

#include "fx/code_node.h"
#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "model/code_commands.h"
#include "render_test_support.h"

namespace {

using fx::editor::EditorDocument;
using fx::test::builtin_library;

// connect.json's sphere with a "Code (colour)" node from the add menu linked into render.color.
EditorDocument with_code_colour() {
  EditorDocument doc(builtin_library(),
                     fx::load_graph_file(FX_SOURCE_DIR "/tests/viewer/connect.json", builtin_library()));
  const auto& entries = fx::editor::code_menu_entries();
  EXPECT_EQ(entries.size(), 3u);
  fx::editor::AddNode add{entries[2].name, {0, 300}, ""};
  EXPECT_TRUE(fx::editor::make_code_add(entries[2], doc, add));
  doc.apply_group({add, fx::editor::Connect{{add.id, "out"}, {"render", "color"}}}, "add code");
  return doc;
}

TEST(CodeNodeEditor, TheAddMenuEntriesAddWorkingCodeNodes) {
  EditorDocument doc = with_code_colour();
  const fx::Node* code = doc.graph().find("code");
  ASSERT_NE(code, nullptr);
  EXPECT_EQ(code->type, "code");
  ASSERT_NE(code->code, nullptr);
  EXPECT_EQ(code->code->output, fx::PortType::Color);
  EXPECT_EQ(doc.selection, std::set<std::string>{"code"});
  // An ordinary library name is no code entry.
  fx::editor::AddNode plain{"sphere", {0, 0}, ""};
  EXPECT_FALSE(fx::editor::make_code_add(*builtin_library().find("sphere"), doc, plain));
  EXPECT_EQ(plain.type, "sphere");
  for (const fx::NodeDef& entry : fx::editor::code_menu_entries()) {
    fx::editor::AddNode add{entry.name, {0, 0}, ""};
    ASSERT_TRUE(fx::editor::make_code_add(entry, doc, add));
    EXPECT_EQ(add.code->output, entry.output);
  }
  EXPECT_NO_THROW(fx::generate_shader(doc.graph(), builtin_library()));
}

TEST(CodeNodeEditor, ABurstOfBodyEditsIsOneUndoStep) {
  EditorDocument doc = with_code_colour();
  const std::string original = doc.graph().find("code")->code->instance_glsl;
  std::string problem;
  for (const char* body :
       {"return vec3(1.0);", "return vec3(1.0, 0.0, 0.0);", "return vec3(1.0, 0.1, 0.1) * $amount;"}) {
    auto command = fx::editor::set_code_body(doc, "code", body, problem);
    ASSERT_TRUE(command) << problem;
    doc.apply(*command, true);
  }
  doc.seal();
  EXPECT_EQ(doc.graph().find("code")->code->instance_glsl, "return vec3(1.0, 0.1, 0.1) * $amount;");
  doc.undo();
  EXPECT_EQ(doc.graph().find("code")->code->instance_glsl, original) << "one step back: the body before the burst";
  EXPECT_NE(doc.graph().find("code"), nullptr) << "and the node is still there";
  // A body naming a param the node does not declare is refused with the reason.
  EXPECT_FALSE(fx::editor::set_code_body(doc, "code", "return vec3($amont);", problem));
  EXPECT_NE(problem.find("'$amont' is not a param"), std::string::npos) << problem;
}

TEST(CodeNodeEditor, FloatParamsAreAddedAndRemoved) {
  EditorDocument doc = with_code_colour();
  std::string problem;
  fx::ParamDef gain;
  gain.name = "gain";
  gain.type = fx::ParamType::Float;
  gain.default_value = 2.0;
  gain.min = 0.0;
  gain.max = 4.0;
  gain.has_range = true;
  auto added = fx::editor::add_code_param(doc, "code", gain, problem);
  ASSERT_TRUE(added) << problem;
  doc.apply(*added);
  auto body = fx::editor::set_code_body(doc, "code", "return vec3(0.2) * $gain * $amount;", problem);
  ASSERT_TRUE(body) << problem;
  doc.apply(*body);
  const fx::GeneratedShader shader = fx::generate_shader(doc.graph(), builtin_library());
  const fx::ParamSlot* slot = shader.find_param("code", "gain");
  ASSERT_NE(slot, nullptr) << "the new param is a uniform";
  EXPECT_EQ(slot->value, std::vector<double>{2.0});
  // Taken names and removing a param the body uses are refused; unused, it goes.
  EXPECT_FALSE(fx::editor::add_code_param(doc, "code", gain, problem));
  EXPECT_NE(problem.find("declared twice"), std::string::npos) << problem;
  EXPECT_FALSE(fx::editor::remove_code_param(doc, "code", "gain", problem));
  EXPECT_NE(problem.find("'$gain' is not a param"), std::string::npos) << problem;
  doc.apply(*fx::editor::set_code_body(doc, "code", "return vec3(0.2) * $amount;", problem));
  auto removed = fx::editor::remove_code_param(doc, "code", "gain", problem);
  ASSERT_TRUE(removed) << problem;
  doc.apply(*removed);
  EXPECT_EQ(doc.graph().find("code")->code->find_param("gain"), nullptr);
  // Saved and loaded, the declarations are the same.
  const fx::Graph back = fx::parse_graph(fx::serialize_graph(doc.graph()), "g.json", builtin_library());
  EXPECT_EQ(fx::serialize_graph(back), fx::serialize_graph(doc.graph()));
}

}  // namespace
