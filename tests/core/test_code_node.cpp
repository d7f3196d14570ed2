// SPDX-License-Identifier: MIT
// The code node in the core (docs/code-node.md): its format (read, validated at JSON pointers,
// written canonically, bounded, versioned) and its codegen (a library node's treatment: uniforms,
// baking, `// [id] code`). glslang errors at their body line and pictures:
// tests/test_code_node_render.cpp.
#include <gtest/gtest.h>

#include "../code_node_scene.h"
#include "fx/code_node.h"
#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "fx/graph_validation.h"

namespace {

using fx::test::kBuiltinSphere;
using fx::test::kCodeSphere;
using fx::test::replace;
using fx::test::scene;

const fx::NodeLibrary& builtin_library() {
  static const fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  return lib;
}

std::vector<fx::Diagnostic> problems_of(const std::string& json) {
  try {
    fx::parse_graph(json, "g.json", builtin_library());
  } catch (const fx::InputError& e) {
    return e.diagnostics();
  }
  return {};
}

std::vector<std::string> lines_of(const std::vector<fx::Diagnostic>& ds) {
  std::vector<std::string> out;
  for (const auto& d : ds) out.push_back(d.to_string());
  return out;
}

TEST(CodeNode, ReadsWritesCanonicallyAndAsVersion4) {
  const fx::Graph g = fx::parse_graph(scene(kCodeSphere), "g.json", builtin_library());
  const fx::Node* ball = g.find("ball");
  ASSERT_NE(ball, nullptr);
  ASSERT_NE(ball->code, nullptr);
  EXPECT_EQ(ball->code->output, fx::PortType::Sdf);
  ASSERT_EQ(ball->code->params.size(), 1u);
  EXPECT_EQ(ball->code->params[0].name, "radius");
  EXPECT_EQ(ball->code->params[0].max, 100.0);
  EXPECT_EQ(fx::definition_of(*ball, builtin_library()), ball->code.get());

  const std::string text = fx::serialize_graph(g);
  EXPECT_NE(text.find("\"version\": 4"), std::string::npos);
  EXPECT_NE(text.find("\"body\": \"return Sdf(length(p) - $radius"), std::string::npos);
  const fx::Graph again = fx::parse_graph(text, "g.json", builtin_library());
  EXPECT_EQ(fx::serialize_graph(again), text) << "load -> save -> load is the identity";

  // Without a code node the graph stays at the version it needs; an older build refuses a
  // version 4 file by name ("written by a newer fxplorer").
  const fx::Graph plain = fx::parse_graph(scene(kBuiltinSphere), "g.json", builtin_library());
  EXPECT_NE(fx::serialize_graph(plain).find("\"version\": 1"), std::string::npos);
  EXPECT_EQ(lines_of(problems_of(replace(scene(kCodeSphere), "\"version\": 4", "\"version\": 5"))),
            std::vector<std::string>{"g.json: at /version: written by a newer fxplorer (format version 5); this "
                                     "build reads versions up to 4"});
}

TEST(CodeNode, EveryProblemAtItsPointerWithNodeAndField) {
  struct Case {
    std::string from, to, expected;
  };
  const std::vector<Case> cases{
      {R"("output": "sdf")", R"("output": "sfd")",
       "g.json: node 'ball' at /nodes/0/code/output: a code node's output is sdf, fold, color, light, effect, float "
       "or vec3, not 'sfd' (did you mean 'sdf'?)"},
      {R"("doc": "A sphere.")", R"("doc": "A sphere.", "libary": "")",
       "g.json: node 'ball' at /nodes/0/code/libary: unknown field 'libary' in a code node; expected output, doc, "
       "inputs, params, bound or body"},
      {R"("default": 1, "min")", R"("default": 500, "min")",
       "g.json: node 'ball' at /nodes/0/code/params/0/default: default of param 'radius': 500.0 is out of range "
       "[0.001, 100.0]"},
      {R"("type": "float")", R"("type": "flaot")",
       "g.json: node 'ball' at /nodes/0/code/params/0/type: unknown param type 'flaot' (did you mean 'float'?) "
       "(expected float, int, bool, vec2, vec3, vec4, color or enum)"},
      {R"("body": "return)", R"("body": 7, "x": "return)", ""},
      {R"("type": "code", "params")", R"("type": "sphere", "params")",
       "g.json: node 'ball' at /nodes/0/type: a node with a \"code\" object has type \"code\", not 'sphere'"},
      {R"(fx_trap_init(), p));\n")", R"(fx_trap_init(), p));\n$radiuss;\n")",
       "g.json: node 'ball' at /nodes/0/code/body: body line 2: '$radiuss' is not a param of node type 'code' (did "
       "you mean 'radius'?)"},
  };
  for (const Case& c : cases) {
    const auto found = lines_of(problems_of(replace(scene(kCodeSphere), c.from, c.to)));
    ASSERT_FALSE(found.empty()) << c.to;
    if (!c.expected.empty()) {
      EXPECT_EQ(found.front(), c.expected);
    }
    for (const std::string& line : found) EXPECT_NE(line.find("node 'ball' at /nodes/0/"), std::string::npos) << line;
  }
  // A code node without its object, and the bounds: body size and declarations.
  EXPECT_EQ(lines_of(problems_of(scene(R"({"id": "ball", "type": "code"})"))),
            std::vector<std::string>{"g.json: node 'ball' at /nodes/0: a code node (type \"code\") needs its "
                                     "\"code\" object"});
  const std::string huge = replace(scene(kCodeSphere), "p));\\n\"", "p));\\n" + std::string(70 * 1024, ' ') + "\"");
  EXPECT_EQ(lines_of(problems_of(huge)),
            std::vector<std::string>{"g.json: node 'ball' at /nodes/0/code/body: the body is 70 KiB; a code node's "
                                     "body is limited to 64 KiB"});
  std::string many = "[";
  for (int i = 0; i < 65; ++i)
    many += std::string(i ? ", " : "") + R"({"name": "p)" + std::to_string(i) + R"(", "type": "float", "default": 0})";
  many += "]";
  const auto too_many = lines_of(problems_of(replace(
      scene(kCodeSphere),
      R"([{"name": "radius", "type": "float", "default": 1, "min": 0.001, "max": 100, "doc": "Radius."}])", many)));
  EXPECT_EQ(too_many, std::vector<std::string>{"g.json: node 'ball' at /nodes/0/code/params: a code node declares "
                                               "at most 64 params, not 65"});
}

TEST(CodeNode, GeneratesLikeALibraryNodeWithParamsAsUniforms) {
  fx::Graph g = fx::parse_graph(scene(kCodeSphere), "g.json", builtin_library());
  const fx::GeneratedShader shader = fx::generate_shader(g, builtin_library());
  EXPECT_NE(shader.source.find("// [ball] code\n"), std::string::npos);
  EXPECT_NE(shader.source.find("uniform float u_ball_radius = 1.1;  // 0.001 .. 100"), std::string::npos);
  EXPECT_NE(shader.source.find("Sdf n_ball(vec3 p) { return Sdf(length(p) - u_ball_radius"), std::string::npos);
  EXPECT_NE(shader.source.find("vec4 nb_ball()"), std::string::npos) << "its bound is emitted";
  const fx::ParamSlot* slot = shader.find_param("ball", "radius");
  ASSERT_NE(slot, nullptr);
  EXPECT_EQ(slot->value, std::vector<double>{1.1});

  // A new value is a new uniform value, not a new program.
  g.find("ball")->params["radius"] = 0.6;
  const fx::GeneratedShader changed = fx::generate_shader(g, builtin_library());
  EXPECT_EQ(changed.hash, shader.hash);
  EXPECT_EQ(changed.find_param("ball", "radius")->value, std::vector<double>{0.6});
  // Baked for Shadertoy and the viewer's baked program.
  const auto baked = fx::generate_shader(g, builtin_library(), {fx::Target::GlslBaked});
  EXPECT_NE(baked.source.find("const float u_ball_radius = 0.6;"), std::string::npos);
  const auto toy = fx::generate_shader(g, builtin_library(), {fx::Target::Shadertoy});
  EXPECT_NE(toy.source.find("const float u_ball_radius = 0.6;"), std::string::npos);
}

}  // namespace
