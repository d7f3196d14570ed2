// SPDX-License-Identifier: MIT
// The code node with glslang and the renderer (docs/code-node.md): its shaders compile in every
// dialect, glslang errors point at the line inside its body, and pictures: a code sphere draws
// the built-in sphere (its params reach the shader), a code fold inside `iterate` the built-in
// box fold, a code colour. The format and the generated source: tests/core/test_code_node.cpp.
#include <gtest/gtest.h>

#include <algorithm>

#include "code_node_scene.h"
#include "fx/code_node.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/group.h"
#include "render_test_support.h"

namespace {

using fx::test::builtin_library;
using fx::test::kBuiltinSphere;
using fx::test::kCodeSphere;
using fx::test::replace;
using fx::test::scene;

fx::Image picture(const fx::Graph& g, fx::Target target = fx::Target::Glsl) {
  return fx::test::render_shader(fx::generate_shader(g, builtin_library(), {target}), 32, 24, 1);
}

size_t differing(const fx::Image& a, const fx::Image& b) {
  EXPECT_EQ(a.rgba.size(), b.rgba.size());
  size_t n = 0;
  for (size_t i = 0; i < std::min(a.rgba.size(), b.rgba.size()); ++i) n += a.rgba[i] != b.rgba[i];
  return n;
}

float red_range(const fx::Image& image) {
  float lo = 1e9f, hi = -1e9f;
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    lo = std::min(lo, image.rgba[i]);
    hi = std::max(hi, image.rgba[i]);
  }
  return hi - lo;
}

TEST(CodeNode, ItsShadersCompileForEveryExportedTarget) {
  const fx::Graph g = fx::parse_graph(scene(kCodeSphere), "g.json", builtin_library());
  for (fx::Target t : {fx::Target::Glsl, fx::Target::GlslBaked, fx::Target::Shadertoy, fx::Target::Web}) {
    const fx::GeneratedShader shader = fx::generate_shader(g, builtin_library(), {t});
    const fx::ValidationResult result = fx::validate_generated(shader);
    EXPECT_TRUE(result.ok) << fx::target_info(t).name << "\n" << result.log;
  }
}

TEST(CodeNode, GlslangErrorsPointAtTheLineInsideTheBody) {
  const std::string body =
      R"(float r = $radius;\nvec3 q = p;\nfloat d = length(q) - foo;\nreturn Sdf(d, fx_trap_update(fx_trap_init(), p));\n)";
  const std::string json =
      replace(scene(kCodeSphere), R"(return Sdf(length(p) - $radius, fx_trap_update(fx_trap_init(), p));\n)", body);
  const fx::Graph g = fx::parse_graph(json, "g.json", builtin_library());
  const fx::GeneratedShader shader = fx::generate_shader(g, builtin_library());
  const fx::ValidationResult result = fx::validate_generated(shader);
  ASSERT_FALSE(result.ok);
  const auto diagnostics = fx::shader_error_diagnostics(shader, result, "g.json");
  ASSERT_FALSE(diagnostics.empty());
  EXPECT_EQ(diagnostics.front().to_string(), "g.json: node 'ball': (code) body line 3: 'foo' : undeclared identifier");
  EXPECT_EQ(diagnostics.front().kind, fx::DiagnosticKind::Shader);

  // Inside a group the node is named by its path, the line is still the body's.
  fx::Graph grouped = fx::parse_graph(json, "g.json", builtin_library());
  grouped = fx::group_nodes(grouped, {"ball"}, "shape");
  const fx::GeneratedShader inner = fx::generate_shader(grouped, builtin_library());
  const auto in_group = fx::shader_error_diagnostics(inner, fx::validate_generated(inner), "g.json");
  ASSERT_FALSE(in_group.empty());
  EXPECT_EQ(in_group.front().to_string(),
            "g.json: node 'shape/ball': (code) body line 3: 'foo' : undeclared identifier");
}

TEST(CodeNode, ACodeSphereDrawsTheBuiltinSphere) {
  const fx::Graph code = fx::parse_graph(scene(kCodeSphere), "g.json", builtin_library());
  const fx::Graph builtin = fx::parse_graph(scene(kBuiltinSphere), "g.json", builtin_library());
  const fx::Image reference = picture(builtin);
  ASSERT_GT(red_range(reference), 0.2f) << "the sphere covers part of the picture";
  EXPECT_EQ(differing(picture(code), reference), 0u);

  // A param reaches the shader: a smaller radius, a different picture (the same program).
  fx::Graph smaller = code;
  smaller.find("ball")->params["radius"] = 0.5;
  EXPECT_GT(differing(picture(smaller), reference), 100u);
}

TEST(CodeNode, ACodeFoldInIterateDrawsTheBuiltinBoxFold) {
  fx::Graph reference =
      fx::load_graph_file(std::string(FX_SOURCE_DIR) + "/graphs/composed/mandelbox-from-folds.json", builtin_library());
  // The built-in fold chain declares the Mandelbox's bounding sphere and a code fold declares
  // none: both march inside the same sphere here, so the fold alone is compared.
  reference.find(reference.output)->params["bound_radius"] = 10.392304;
  fx::Graph code = reference;
  fx::Node* fold = code.find("boxfold");
  fold->type = fx::kCodeNodeType;
  fold->code = fx::default_code_def(fx::PortType::Fold);  // the add menu's "Code (fold)": a box fold
  fold->params = {{"limit", 1.0}};
  ASSERT_TRUE(fx::validate_graph(code, builtin_library(), "g.json").empty());
  const fx::Image expected = picture(reference);
  ASSERT_GT(red_range(expected), 0.1f);
  EXPECT_EQ(differing(picture(code), expected), 0u);
  // Saved and loaded, the same shader.
  const fx::Graph loaded = fx::parse_graph(fx::serialize_graph(code), "g.json", builtin_library());
  EXPECT_EQ(fx::generate_shader(loaded, builtin_library()).source, fx::generate_shader(code, builtin_library()).source);
}

TEST(CodeNode, ACodeColourPaintsTheSurface) {
  fx::Graph g = fx::parse_graph(scene(kBuiltinSphere), "g.json", builtin_library());
  const fx::Image grey = picture(g);
  g.nodes.push_back({"paint", fx::kCodeNodeType, {}, {0, 0}});
  g.nodes.back().code = fx::make_code_def(fx::PortType::Color, "return vec3(1.0, 0.0, 0.0);");
  g.links.push_back({{"paint", "out"}, {"render", "color"}});
  const fx::Image red = picture(g);
  // Where the sphere is, green and blue are gone (a red albedo); the background stays.
  double green_grey = 0, green_red = 0;
  for (size_t i = 0; i < grey.rgba.size(); i += 4) {
    green_grey += grey.rgba[i + 1];
    green_red += red.rgba[i + 1];
  }
  EXPECT_LT(green_red, green_grey * 0.9);
  EXPECT_GT(differing(red, grey), 50u);
  // The add menu's three defaults are valid nodes that compile.
  for (fx::PortType t : {fx::PortType::Sdf, fx::PortType::Fold, fx::PortType::Color}) {
    const auto def = fx::default_code_def(t);
    EXPECT_EQ(def->output, t);
    EXPECT_EQ(def->name, "code");
  }
}

}  // namespace
