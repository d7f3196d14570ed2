// SPDX-License-Identifier: MIT
// Node groups in the core: the format (read, validated, written, versioned), the flatten pass
// (names, exposed params, nesting, diagnostics by path), group files as library nodes, and
// group/ungroup on a graph. Rendered pictures of grouped graphs: tests/test_groups_render.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "fx/group.h"

namespace {

namespace fs = std::filesystem;

const fx::NodeLibrary& library() {
  static const fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  return lib;
}

fx::Graph composed(const std::string& name) {
  return fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "graphs/composed" / name, library());
}

const std::vector<std::string> kBoxChain{"boxfold", "spherefold", "scaleadd"};

// The Mandelbox from folds with its fold chain as group 'box', its scale exposed.
fx::Graph grouped_mandelbox() {
  return fx::group_nodes(composed("mandelbox-from-folds.json"), kBoxChain, "box", {{"scaleadd", "scale"}});
}

std::vector<fx::Diagnostic> problems_of(const std::string& json) {
  try {
    fx::parse_graph(json, "g.json", library());
  } catch (const fx::InputError& e) {
    return e.diagnostics();
  }
  return {};
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::vector<std::string> sorted_links(const fx::Graph& g) {
  std::vector<std::string> out;
  for (const auto& l : g.links) out.push_back(l.from.node + "." + l.from.port + ">" + l.to.node + "." + l.to.port);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Groups, GroupingMakesOnePortedNodeThatSavesAndLoadsAsTheSameBytes) {
  const fx::Graph g = grouped_mandelbox();
  const fx::Node* box = g.find("box");
  ASSERT_NE(box, nullptr);
  ASSERT_TRUE(box->group);
  EXPECT_EQ(box->type, "group");
  EXPECT_EQ(box->group->graph.output, "scaleadd");
  EXPECT_EQ(box->group->graph.nodes.size(), 3u);
  EXPECT_EQ(box->group->graph.links.size(), 2u);
  ASSERT_EQ(box->group->params.size(), 1u);
  EXPECT_EQ(box->group->params[0].name, "scale");
  EXPECT_EQ(std::get<double>(*box->group->params[0].default_value), 2.0);
  EXPECT_EQ(g.find("boxfold"), nullptr);
  EXPECT_NE(std::find(sorted_links(g).begin(), sorted_links(g).end(), "box.out>fractal.steps"), sorted_links(g).end());

  const std::string text = fx::serialize_graph(g);
  EXPECT_NE(text.find("\"version\": 3"), std::string::npos);
  const fx::Graph again = fx::parse_graph(text, "g.json", library());
  EXPECT_EQ(fx::serialize_graph(again), text);
  // Nothing grouped: still version 1, readable by older builds.
  EXPECT_NE(fx::serialize_graph(composed("mandelbox-from-folds.json")).find("\"version\": 1"), std::string::npos);
}

TEST(Groups, TheDocumentedExampleLoadsAndSetsItsExposedValue) {
  const fx::Graph g = fx::load_graph_file(fs::path(FX_TEST_DATA_DIR) / "groups" / "mandelbox-grouped.json", library());
  const fx::GeneratedShader shader = fx::generate_shader(g, library());
  ASSERT_NE(shader.find_param("box", "scale"), nullptr);
  EXPECT_EQ(shader.find_param("box", "scale")->value, std::vector<double>{2.2});
}

TEST(Groups, UngroupGivesTheGraphBack) {
  const fx::Graph original = composed("mandelbox-from-folds.json");
  const fx::Graph back = fx::ungroup_node(grouped_mandelbox(), "box", library());
  ASSERT_EQ(back.nodes.size(), original.nodes.size());
  fx::Graph same_order = back;
  same_order.links = original.links;  // only the link order may differ
  EXPECT_EQ(sorted_links(back), sorted_links(original));
  EXPECT_EQ(fx::serialize_graph(same_order), fx::serialize_graph(original));
}

TEST(Groups, FlattenedShaderHasReadablePathNamesAndTheSameCode) {
  const fx::GeneratedShader flat = fx::generate_shader(composed("mandelbox-from-folds.json"), library());
  const fx::GeneratedShader grouped = fx::generate_shader(grouped_mandelbox(), library());
  // Paths "box/boxfold" become n_box_boxfold (GLSL reserves "__"); the heading names the path.
  EXPECT_NE(grouped.source.find("n_box_boxfold("), std::string::npos);
  EXPECT_NE(grouped.source.find("// [box/spherefold] sphere_fold"), std::string::npos);
  EXPECT_NE(grouped.source.find("u_box_scaleadd_scale"), std::string::npos);
  EXPECT_EQ(grouped.source.find("__"), std::string::npos);
  EXPECT_EQ(grouped.node_count, flat.node_count);
  // Up to the names, the same shader.
  std::string renamed = grouped.source;
  for (const std::string& id : kBoxChain)
    for (std::string from : {"_box_" + id, "[box/" + id + "]"}) {
      const std::string to = from[0] == '[' ? "[" + id + "]" : "_" + id;
      for (size_t at; (at = renamed.find(from)) != std::string::npos;) renamed.replace(at, from.size(), to);
    }
  EXPECT_EQ(renamed, flat.source);
}

TEST(Groups, ExposedParamsReachTheShaderAsTheInnerParam) {
  fx::Graph g = grouped_mandelbox();
  g.find("box")->params["scale"] = 2.5;
  const fx::GeneratedShader shader = fx::generate_shader(g, library());
  // The uniform is the inner param's, set through the group's param (as the inspector shows it).
  const fx::ParamSlot* slot = shader.find_param("box", "scale");
  ASSERT_NE(slot, nullptr);
  EXPECT_EQ(slot->uniform, "u_box_scaleadd_scale");
  EXPECT_EQ(slot->value, std::vector<double>{2.5});
  EXPECT_NE(shader.source.find("uniform float u_box_scaleadd_scale = 2.5;"), std::string::npos);
  // Not exposed: the inner node's own uniform, under its path.
  ASSERT_NE(shader.find_param("box/boxfold", "limit"), nullptr);
  // Baked, the value is a constant.
  const fx::GeneratedShader baked = fx::generate_shader(g, library(), {fx::Target::Glsl, true});
  EXPECT_NE(baked.source.find("const float u_box_scaleadd_scale = 2.5;"), std::string::npos);
  // Out of the exposed range: refused at the group node's param.
  g.find("box")->params["scale"] = 9.0;
  try {
    fx::generate_shader(g, library());
    FAIL() << "expected a range error";
  } catch (const fx::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].node_id, "box");
    EXPECT_EQ(e.diagnostics()[0].kind, fx::DiagnosticKind::Range);
  }
}

TEST(Groups, NestedGroupsFlattenWithTheirWholePath) {
  // 'box' is fed by a rotate step; 'hybrid' holds both, exposing box's scale again.
  fx::Graph g = composed("mandelbox-from-folds.json");
  g.nodes.push_back({"twist", "rotate_fold", {{"angle", 10.0}}, {0, 0}});
  g.links.push_back({{"twist", "out"}, {"boxfold", "prev"}});
  g = fx::group_nodes(g, kBoxChain, "box", {{"scaleadd", "scale"}});
  ASSERT_EQ(g.find("box")->group->inputs.size(), 1u);
  EXPECT_EQ(g.find("box")->group->inputs[0].name, "prev");
  g = fx::group_nodes(g, {"twist", "box"}, "hybrid", {{"box", "scale"}, {"twist", "angle"}});
  g.find("hybrid")->params["scale"] = 1.5;
  const std::string text = fx::serialize_graph(g);
  const fx::Graph loaded = fx::parse_graph(text, "g.json", library());
  EXPECT_EQ(fx::serialize_graph(loaded), text);
  const fx::GeneratedShader shader = fx::generate_shader(loaded, library());
  EXPECT_NE(shader.source.find("n_hybrid_box_spherefold("), std::string::npos);
  EXPECT_NE(shader.source.find("// [hybrid/twist] rotate_fold"), std::string::npos);
  const fx::ParamSlot* scale = shader.find_param("hybrid", "scale");
  ASSERT_NE(scale, nullptr);
  EXPECT_EQ(scale->uniform, "u_hybrid_box_scaleadd_scale");
  EXPECT_EQ(scale->value, std::vector<double>{1.5});
  // The twist feeds the box chain's first fold through two levels of ports.
  EXPECT_NE(shader.source.find("n_hybrid_twist(s);"), std::string::npos) << shader.source;
  // Ungrouping the outer level gives back the one-level graph.
  const fx::Graph one = fx::ungroup_node(loaded, "hybrid", library());
  ASSERT_NE(one.find("box"), nullptr);
  EXPECT_TRUE(one.find("box")->group);
  EXPECT_EQ(std::get<double>(one.find("box")->params.at("scale")), 1.5);
}

TEST(Groups, DiagnosticsInsideGroupsNameThePathAndPointer) {
  const std::string text = fx::serialize_graph(grouped_mandelbox());
  // A bad value of an inner param.
  auto found = problems_of(replace(text, "\"limit\": 1", "\"limit\": 99"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].node_id, "box/boxfold");
  EXPECT_EQ(found[0].pointer, "/nodes/0/group/nodes/0/params/limit");
  EXPECT_NE(found[0].to_string().find("node 'box/boxfold'"), std::string::npos) << found[0].to_string();
  // An unknown inner type, and an unknown field in an inner node.
  found = problems_of(replace(text, "\"type\": \"sphere_fold\"", "\"type\": \"sphere_fodl\""));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].node_id, "box/spherefold");
  EXPECT_EQ(found[0].kind, fx::DiagnosticKind::UnknownNodeType);
  found = problems_of(replace(text, "\"id\": \"spherefold\",", "\"id\": \"spherefold\", \"colour\": 1,"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].node_id, "box/spherefold");
  EXPECT_EQ(found[0].pointer, "/nodes/0/group/nodes/1/colour");
  // A port that names no inner input.
  found = problems_of(replace(text, "\"inputs\": []", "\"inputs\": [{\"name\": \"p\", \"to\": [\"boxfold.perv\"]}]"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].node_id, "box");
  EXPECT_EQ(found[0].pointer, "/nodes/0/group/inputs/0/to/0");
  // A required input inside a group left unconnected: found by a later pass, named by path.
  fx::Graph g = fx::parse_graph(text, "g.json", library());
  auto inner = std::make_shared<fx::Group>(*g.find("box")->group);
  inner->graph.nodes.push_back({"cut", "intersection", {}, {0, 0}});
  inner->graph.nodes.push_back({"ball", "sphere", {}, {0, 0}});
  inner->graph.output = "cut";
  inner->graph.links.push_back({{"ball", "out"}, {"cut", "a"}});
  g.find("box")->group = inner;
  g.links.clear();
  g.links.push_back({{"box", "out"}, {"render", "scene"}});
  try {
    fx::generate_shader(g, library());
    FAIL() << "expected a missing input";
  } catch (const fx::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].node_id, "box/cut");
    EXPECT_EQ(e.diagnostics()[0].kind, fx::DiagnosticKind::MissingInput);
    EXPECT_EQ(e.diagnostics()[0].pointer, "/nodes/0/group/nodes/3");
  }
}

TEST(Groups, FormatVersionsOlderFilesLoadAndNewerAreRefused) {
  std::string text = fx::serialize_graph(grouped_mandelbox());
  auto found = problems_of(replace(text, "\"version\": 3", "\"version\": 5"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NE(found[0].message.find("reads versions up to 4"), std::string::npos);
  // A version-2 file (an animation, no group) still loads.
  fx::Graph animated = composed("mandelbox-from-folds.json");
  animated.animation = fx::Animation{};
  animated.animation->tracks.push_back({"scaleadd", "scale", {{0.0, 2.0, fx::Interpolation::Linear}}});
  const std::string v2 = fx::serialize_graph(animated);
  EXPECT_NE(v2.find("\"version\": 2"), std::string::npos);
  EXPECT_EQ(fx::serialize_graph(fx::parse_graph(v2, "a.json", library())), v2);
  // Grouping moves the track onto the group's exposed param, and codegen back onto the uniform.
  const fx::Graph g = fx::group_nodes(animated, kBoxChain, "box");
  ASSERT_EQ(g.animation->tracks.size(), 1u);
  EXPECT_EQ(g.animation->tracks[0].node, "box");
  EXPECT_EQ(g.animation->tracks[0].param, "scale");
  const fx::GeneratedShader shader = fx::generate_shader(g, library(), {fx::Target::Shadertoy, true});
  EXPECT_NE(shader.source.find("u_box_scaleadd_scale"), std::string::npos);
}

TEST(Groups, GroupingRefusesWhatAGroupCannotHold) {
  const fx::Graph g = composed("mandelbox-from-folds.json");
  EXPECT_THROW(fx::group_nodes(g, {"scaleadd", "render"}, "x"), fx::InputError);
  EXPECT_THROW(fx::group_nodes(g, {"scaleadd"}, "paint"), fx::InputError);  // id taken
  // Two nodes feeding outside: a group has one output.
  EXPECT_THROW(fx::group_nodes(g, {"fractal", "paint"}, "x"), fx::InputError);
}

TEST(Groups, LibraryGroupsAreNodesUsedByNameWithTheirHashChecked) {
  const fx::NodeDef* def = library().find("mandelbox_step");
  ASSERT_NE(def, nullptr) << "nodes/groups/mandelbox_step.json";
  ASSERT_TRUE(def->group);
  EXPECT_EQ(def->output, fx::PortType::Fold);
  ASSERT_NE(def->find_input("prev"), nullptr);
  ASSERT_NE(def->find_param("scale"), nullptr);
  EXPECT_EQ(def->find_param("scale")->max, 4.0);
  for (const char* name : {"kifs_step", "julia_fold_step", "marble_marcher_step"})
    EXPECT_NE(library().find(name), nullptr) << name;
  EXPECT_TRUE(library().problems().empty()) << library().problems()[0].to_string();

  // The chain replaced by the library's step, used by name.
  fx::Graph g = composed("mandelbox-from-folds.json");
  g = fx::group_nodes(g, kBoxChain, "box");
  fx::Node& box = *g.find("box");
  box.group.reset();
  box.type = "mandelbox_step";
  box.group_hash = def->group_hash;
  const std::string saved = fx::serialize_graph(g);
  EXPECT_NE(saved.find("\"group_hash\": \"" + def->group_hash + "\""), std::string::npos);
  const fx::Graph loaded = fx::parse_graph(saved, "g.json", library());
  const fx::GeneratedShader by_name = fx::generate_shader(loaded, library());
  EXPECT_NE(by_name.source.find("// [box/boxfold] box_fold"), std::string::npos);
  ASSERT_NE(by_name.find_param("box", "scale"), nullptr);
  EXPECT_EQ(by_name.find_param("box", "scale")->uniform, "u_box_scaleadd_scale");

  // A graph saved with another version of the group file is not silently changed.
  auto found = problems_of(replace(saved, def->group_hash, "0123456789abcdef"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].node_id, "box");
  EXPECT_EQ(found[0].pointer, "/nodes/0/group_hash");
  EXPECT_NE(found[0].message.find("has changed since this graph was saved"), std::string::npos);
}

TEST(Groups, SavedGroupFileInAUserFolderBecomesANode) {
  const fs::path dir = fs::temp_directory_path() / ("fx_groups_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fx::Group group = *grouped_mandelbox().find("box")->group;
  group.name = "my_box";
  group.doc = "A Mandelbox step saved from a graph.";
  fx::save_group_file(group, dir / "my_box.json");
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  std::vector<fx::Diagnostic> problems;
  lib.add_directory(dir, problems);
  EXPECT_TRUE(problems.empty()) << problems[0].to_string();
  const fx::NodeDef* def = lib.find("my_box");
  ASSERT_NE(def, nullptr);
  EXPECT_EQ(def->category, "group");
  EXPECT_EQ(def->group_hash, fx::group_hash(group));
  EXPECT_EQ(fx::parse_group_file(fx::serialize_group_file(group), "x.json").name, "my_box");
  // A broken group file is reported with its path and pointer, and the rest loads.
  std::ofstream(dir / "broken.json") << replace(fx::serialize_group_file(group), "\"scaleadd.scale\"",
                                                "\"nope.scale\"");
  fx::NodeLibrary lib2 = fx::NodeLibrary::builtin();
  problems.clear();
  lib2.add_directory(dir, problems);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].file.find("broken.json"), std::string::npos);
  EXPECT_EQ(problems[0].pointer, "/params/0/to");
  fs::remove_all(dir);
}

}  // namespace
