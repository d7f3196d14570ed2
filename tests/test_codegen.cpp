// SPDX-License-Identifier: MIT
// The code generator: each pass on its own, then the emitted shader's shape, determinism,
// injection safety and the line -> node map that lets errors name their node.
#include <gtest/gtest.h>

#include <regex>

#include "fx/codegen.h"
#include "fx/codegen_passes.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"

namespace {

// A test-only node whose GLSL has a deliberate type error on its instance's second line.
const char* const kBrokenNode = R"(/* fxnode
{"name": "broken", "category": "test", "output": "sdf", "doc": "Does not compile.",
 "params": [{"name": "size", "type": "float", "default": 1.0}]}
*/
//--- instance
float d = length(p) - $size;
return Sdf(d, vec3(1.0));
)";

// A float value node, to drive params.
const char* const kConstNode = R"(/* fxnode
{"name": "constant", "category": "test", "output": "float", "doc": "A number.",
 "params": [{"name": "value", "type": "float", "default": 2.0}]}
*/
//--- instance
return $value;
)";

class Codegen : public ::testing::Test {
 protected:
  void SetUp() override {
    library = fx::NodeLibrary::builtin();
    library.add(fx::parse_node_file(kBrokenNode, "test/broken.glsl"));
    library.add(fx::parse_node_file(kConstNode, "test/constant.glsl"));
  }

  fx::Graph parse(const std::string& json) { return fx::parse_graph(json, "test.json", library); }

  // sphere -> render, plus whatever extra nodes/links a test adds.
  fx::Graph sphere_graph(const std::string& extra_nodes = "", const std::string& extra_links = "") {
    return parse(R"({"format": "fxplorer-graph", "version": 1, "title": "Sphere",
      "nodes": [{"id": "ball", "type": "sphere", "params": {"radius": 0.5}},
                {"id": "render", "type": "render"})" +
                 extra_nodes + R"(],
      "links": [{"from": "ball.out", "to": "render.scene"})" +
                 extra_links + "]}");
  }

  fx::NodeLibrary library;
};

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST_F(Codegen, ReachableWalksLinksBackwardsAndPrunesTheRest) {
  fx::Graph g = sphere_graph(R"(, {"id": "stray", "type": "sphere"})");
  auto index = fx::passes::index_graph(g, library);
  auto reachable = fx::passes::reachable_from_output(index);
  EXPECT_EQ(reachable, (std::vector<bool>{true, true, false}));
  auto shader = fx::generate_shader(g, library);
  EXPECT_EQ(shader.node_count, 2);
  EXPECT_EQ(shader.source.find("stray"), std::string::npos) << "pruned nodes must not reach the shader";
}

TEST_F(Codegen, TypeCheckNamesEveryUnconnectedRequiredInput) {
  fx::Graph g = sphere_graph(R"(, {"id": "both", "type": "union"})");
  g.links[0].from.node = "both";  // render.scene <- union with neither input connected
  try {
    fx::generate_shader(g, library);
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u);
    EXPECT_EQ(e.diagnostics()[0].to_string(),
              "node 'both' at /nodes/2: required input 'a' (sdf) of node type 'union' is not connected");
  }
}

TEST_F(Codegen, ScheduleOrdersDependenciesFirst) {
  fx::Graph g = parse(R"({"format": "fxplorer-graph", "version": 1,
    "nodes": [{"id": "render", "type": "render"}, {"id": "u", "type": "union"},
              {"id": "b", "type": "sphere"}, {"id": "a", "type": "sphere"}],
    "links": [{"from": "u.out", "to": "render.scene"}, {"from": "a.out", "to": "u.a"}, {"from": "b.out", "to": "u.b"}]})");
  auto index = fx::passes::index_graph(g, library);
  auto order = fx::passes::schedule(index, fx::passes::reachable_from_output(index));
  // Sources first, ties by file order (b before a), then union, then render.
  EXPECT_EQ(order, (std::vector<int>{2, 3, 1, 0}));
}

TEST_F(Codegen, GenerateReportsACycleInAnInMemoryGraphThroughValidation) {
  // Built in memory (as the editor would), so no loader ran: generate_shader's own validation
  // (index_graph) reports the cycle, as a Cycle diagnostic. schedule never sees one
  // (test_diagnostics.cpp: Schedule).
  fx::Graph g;
  g.output = "render";
  g.nodes = {{"render", "render", {}, {}}, {"t1", "translate", {}, {}}, {"t2", "translate", {}, {}}};
  g.links = {{{"t1", "out"}, {"render", "scene"}}, {{"t2", "out"}, {"t1", "in"}}, {{"t1", "out"}, {"t2", "in"}}};
  try {
    fx::generate_shader(g, library);
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].kind, fx::DiagnosticKind::Cycle);
    EXPECT_EQ(e.diagnostics()[0].to_string(), "node 't1' at /nodes/1: cycle: t1 -> t2 -> t1");
  }
}

TEST_F(Codegen, NamesCollapseUnderscoreRunsAndStayUnique) {
  fx::Graph g = parse(R"({"format": "fxplorer-graph", "version": 1,
    "nodes": [{"id": "my__ball", "type": "sphere"}, {"id": "my_ball", "type": "sphere"},
              {"id": "_x_", "type": "sphere"}, {"id": "u", "type": "union"}, {"id": "u2", "type": "union"},
              {"id": "render", "type": "render"}],
    "links": [{"from": "u2.out", "to": "render.scene"}, {"from": "u.out", "to": "u2.a"}, {"from": "_x_.out", "to": "u2.b"},
              {"from": "my__ball.out", "to": "u.a"}, {"from": "my_ball.out", "to": "u.b"}]})");
  auto index = fx::passes::index_graph(g, library);
  auto order = fx::passes::schedule(index, fx::passes::reachable_from_output(index));
  auto names = fx::passes::assign_names(index, order);
  EXPECT_EQ(names[0], "my_ball");
  EXPECT_EQ(names[1], "my_ball_2");
  EXPECT_EQ(names[2], "x");
  auto shader = fx::generate_shader(g, library);
  std::smatch reserved;
  const std::string code = std::regex_replace(shader.source, std::regex("//[^\n]*"), "");  // ids may stay in comments
  EXPECT_FALSE(std::regex_search(code, reserved, std::regex(R"(\b[A-Za-z0-9_]*__[A-Za-z0-9_]*)")))
      << "GLSL reserves identifiers containing '__': " << reserved.str();
  EXPECT_TRUE(fx::validate_generated(shader, fx::GlslDialect::Desktop450).ok);
}

TEST_F(Codegen, EmitsSectionsInTheDocumentedOrder) {
  auto shader = fx::generate_shader(sphere_graph(), library);
  const std::string& s = shader.source;
  EXPECT_EQ(s.rfind("#version 450 core\n", 0), 0u);
  size_t header = s.find("// Generated by fxplorer-codegen 1 from \"Sphere\" (2 nodes)");
  size_t uniforms = s.find("uniform float u_ball_radius = 0.5;");
  size_t prelude = s.find("struct Sdf");
  size_t ball = s.find("// [ball] sphere\nSdf n_ball(vec3 p) {");
  size_t render = s.find("// [render] render");
  size_t entry = s.find("void main()");
  for (size_t at : {header, uniforms, prelude, ball, render, entry}) ASSERT_NE(at, std::string::npos) << s;
  EXPECT_LT(header, uniforms);
  EXPECT_LT(uniforms, prelude);
  EXPECT_LT(prelude, ball);
  EXPECT_LT(ball, render);
  EXPECT_LT(render, entry);
}

TEST_F(Codegen, ParamTableListsEveryUniform) {
  auto shader = fx::generate_shader(sphere_graph(), library);
  const fx::ParamSlot* radius = shader.find_param("ball", "radius");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->uniform, "u_ball_radius");
  EXPECT_EQ(radius->value, std::vector<double>{0.5});
  EXPECT_TRUE(radius->has_range);
  const fx::ParamSlot* threshold = shader.find_param("render", "threshold");
  ASSERT_NE(threshold, nullptr);
  EXPECT_EQ(threshold->type, fx::ParamType::Enum);
  EXPECT_EQ(threshold->value, std::vector<double>{1.0}) << "enum values are option indices";
  for (const auto& p : shader.params)
    EXPECT_NE(shader.source.find(" " + p.uniform + " = "), std::string::npos) << p.uniform;
  EXPECT_EQ(count(shader.source, "uniform "), shader.params.size() + 8) << "plus the 8 renderer-interface uniforms";
}

TEST_F(Codegen, LibraryCodeIsEmittedOncePerNodeType) {
  fx::Graph g = parse(R"({"format": "fxplorer-graph", "version": 1,
    "nodes": [{"id": "a", "type": "mandelbulb"}, {"id": "b", "type": "mandelbulb"}, {"id": "u", "type": "union"},
              {"id": "render", "type": "render"}],
    "links": [{"from": "u.out", "to": "render.scene"}, {"from": "a.out", "to": "u.a"}, {"from": "b.out", "to": "u.b"}]})");
  auto shader = fx::generate_shader(g, library);
  EXPECT_EQ(count(shader.source, "Sdf fx_mandelbulb("), 1u);
  EXPECT_EQ(count(shader.source, "Sdf n_a(vec3 p)"), 1u);
  EXPECT_EQ(count(shader.source, "Sdf n_b(vec3 p)"), 1u);
}

TEST_F(Codegen, BakeTurnsParamsIntoConstants) {
  auto shader = fx::generate_shader(sphere_graph(), library, {fx::Target::Glsl, true});
  EXPECT_NE(shader.source.find("const float u_ball_radius = 0.5;"), std::string::npos);
  EXPECT_EQ(shader.source.find("uniform float u_"), std::string::npos);
  EXPECT_TRUE(shader.params.empty());
  EXPECT_TRUE(fx::validate_generated(shader, fx::GlslDialect::Desktop450).ok);
}

TEST_F(Codegen, ShadertoyTargetIsAMainImageWithOnlyShadertoyInputs) {
  auto shader = fx::generate_shader(sphere_graph(), library, {fx::Target::Shadertoy, false});
  EXPECT_EQ(shader.source.find("#version"), std::string::npos);
  EXPECT_EQ(shader.source.find("uniform "), std::string::npos) << "everything baked";
  EXPECT_NE(shader.source.find("void mainImage(out vec4 fragColor, in vec2 fragCoord)"), std::string::npos);
  EXPECT_EQ(shader.source.find("void main()"), std::string::npos);
  auto result = fx::validate_generated(shader, fx::GlslDialect::ShadertoyEs300);
  EXPECT_TRUE(result.ok) << result.log;
}

TEST_F(Codegen, SameGraphGivesSameBytes) {
  fx::Graph g = fx::load_graph_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", library);
  for (auto target : {fx::Target::Glsl, fx::Target::Shadertoy}) {
    auto first = fx::generate_shader(g, library, {target, false});
    auto second =
        fx::generate_shader(fx::parse_graph(fx::serialize_graph(g), "copy.json", library), library, {target, false});
    EXPECT_EQ(first.source, second.source);
    EXPECT_EQ(first.hash, second.hash);
  }
  fx::Graph changed = g;
  changed.find("bulb")->params["power"] = 9.0;
  EXPECT_EQ(fx::generate_shader(g, library).hash, fx::generate_shader(changed, library).hash)
      << "a param value is a uniform: changing it must not change the source";
}

TEST_F(Codegen, GraphTextCannotInjectCode) {
  fx::Graph g = sphere_graph();
  g.title = "evil \\\n#define sphere oops */ \r\n void main() {}";
  auto shader = fx::generate_shader(g, library);
  EXPECT_EQ(shader.source.find("#define sphere"), std::string::npos);
  EXPECT_EQ(count(shader.source, "\nvoid main()"), 1u);
  EXPECT_EQ(shader.source.find('\\'), std::string::npos)
      << "a backslash would continue the comment line: " << shader.source.substr(0, 300);
  EXPECT_TRUE(fx::validate_generated(shader, fx::GlslDialect::Desktop450).ok);
  // Ids are the only graph text that becomes identifiers, and the loader refuses unsafe ones.
  EXPECT_THROW(parse(R"({"format": "fxplorer-graph", "version": 1,
    "nodes": [{"id": "x(vec3 p){}//", "type": "sphere"}, {"id": "render", "type": "render"}], "links": []})"),
               fx::InputError);
}

TEST_F(Codegen, ValueNodesDriveParamsWithoutAUniform) {
  fx::Graph g = sphere_graph(R"(, {"id": "k", "type": "constant", "params": {"value": 0.25}})",
                             R"(, {"from": "k.out", "to": "ball.radius"})");
  auto shader = fx::generate_shader(g, library);
  EXPECT_EQ(shader.find_param("ball", "radius"), nullptr);
  EXPECT_NE(shader.find_param("k", "value"), nullptr);
  EXPECT_NE(shader.source.find("length(p) - clamp(n_k(), "), std::string::npos)
      << shader.source;  // within radius's range
  EXPECT_LT(shader.source.find("float n_k()"), shader.source.find("Sdf n_ball(vec3 p)"));
  EXPECT_TRUE(fx::validate_generated(shader, fx::GlslDialect::Desktop450).ok);
}

TEST_F(Codegen, GlslErrorsAreReportedOnTheNodeThatProducedThem) {
  fx::Graph g = parse(R"({"format": "fxplorer-graph", "version": 1,
    "nodes": [{"id": "oops", "type": "broken"}, {"id": "render", "type": "render"}],
    "links": [{"from": "oops.out", "to": "render.scene"}]})");
  auto shader = fx::generate_shader(g, library);
  auto result = fx::validate_generated(shader, fx::GlslDialect::Desktop450);
  ASSERT_FALSE(result.ok);
  ASSERT_FALSE(result.errors.empty());
  EXPECT_EQ(result.errors[0].node_id, "oops") << result.log;
  fx::Diagnostic d = fx::shader_error_diagnostic(shader, result.errors[0].line, result.errors[0].message, "g.json");
  // The instance body starts on line 6 of the node file; the bad constructor is on its line 7.
  EXPECT_NE(d.to_string().find("g.json: node 'oops': GLSL error (test/broken.glsl:7, generated line"),
            std::string::npos)
      << d.to_string();
}

TEST(Glslang, ReportsMissingMainAtLink) {
  auto result = fx::validate_glsl("#version 450 core\nfloat f() { return 1.0; }\n", fx::GlslDialect::Desktop450);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.log.find("entry point"), std::string::npos) << result.log;
}

TEST(Glslang, EsDialectRefusesImplicitIntToFloat) {
  const std::string body = "void mainImage(out vec4 c, in vec2 f) { float x = 1; c = vec4(x); }\n";
  auto es = fx::validate_glsl(body, fx::GlslDialect::ShadertoyEs300);
  EXPECT_FALSE(es.ok);
  ASSERT_FALSE(es.errors.empty());
  EXPECT_EQ(es.errors[0].line, 1) << "lines are counted in the body, not the wrapper";
  auto desktop = fx::validate_glsl("#version 450 core\n" + body + "void main() {}\n", fx::GlslDialect::Desktop450);
  EXPECT_TRUE(desktop.ok) << desktop.log;
}

}  // namespace
