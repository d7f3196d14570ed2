// SPDX-License-Identifier: MIT
// Large graphs write single-use sdf nodes inside their consumer (codegen/inline_nodes.h): a
// chain of 8 000 nodes is a few hundred functions, not 16 000, each inlined line still names its
// node, and every example graph draws the same picture with everything inlined that can be.
// (The times are in docs/PERFORMANCE.md, "Graph size"; no test here times anything.)
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fx/codegen.h"
#include "fx/codegen_targets.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "image_compare.h"
#include "random_graph.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::vector<std::string> ids(int n) {
  std::vector<std::string> out;
  for (int k = 1; k < n; ++k) out.push_back("t" + std::to_string(k));
  return out;
}

// The line (1-based) of the first occurrence of `text`, 0 if none.
int line_of(const std::string& source, const std::string& text) {
  const size_t at = source.find(text);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(source.begin(), source.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

fx::CodegenOptions inline_everything(fx::Target target, bool bake = false) {
  fx::CodegenOptions options(target, bake);
  options.inline_above_nodes = 0;
  return options;
}

TEST(InlineNodes, AnEightThousandNodeChainIsAFewHundredFunctions) {
  const fx::Graph chain = fx::test::translate_chain("sphere", ids(8000));
  const fx::GeneratedShader shader = fx::generate_shader(chain, fx::test::builtin_library(), {fx::Target::Glsl, false});
  const int node_functions = count(shader.source, "\nSdf n_");
  const int bound_functions = count(shader.source, "\nvec4 nb_");
  // One function per kMaxInlineDepth (32) + 1 nodes of the chain, and as many bounds.
  EXPECT_GE(node_functions, 8000 / 33);
  EXPECT_LE(node_functions, 8000 / 32 + 1);
  EXPECT_EQ(bound_functions, node_functions);
  // Every node's code is still there, under its heading.
  EXPECT_EQ(count(shader.source, "] translate\n"), 7999);
  EXPECT_EQ(count(shader.source, "// [ball] sphere\n"), 1);
  // glslang accepts it (it took minutes when it was 16 000 functions).
  const fx::ValidationResult result = fx::validate_generated(shader);
  EXPECT_TRUE(result.ok) << result.log.substr(0, 2000);
}

TEST(InlineNodes, InlinedLinesStillNameTheirNode) {
  const fx::Graph chain = fx::test::translate_chain("sphere", ids(400));
  const fx::GeneratedShader shader = fx::generate_shader(chain, fx::test::builtin_library(), {fx::Target::Glsl, false});
  ASSERT_EQ(count(shader.source, "\nSdf n_t5("), 0) << "t5 is inlined into t6";
  for (const std::string id : {"t5", "t17", "ball"}) {
    SCOPED_TRACE(id);
    const int heading = line_of(shader.source, "// [" + id + "] ");
    ASSERT_GT(heading, 0);
    EXPECT_EQ(shader.node_at_line(heading), id);
    // Its result, the line that reads its param, and its bound's local.
    EXPECT_EQ(shader.node_at_line(line_of(shader.source, "Sdf nr_" + id + ";")), id);
    EXPECT_EQ(shader.node_at_line(line_of(shader.source, "vec4 nbr_" + id + " = ")), id);
  }
  EXPECT_EQ(shader.node_at_line(line_of(shader.source, "(length(p) - u_ball_radius")), "ball");
  const int reads = line_of(shader.source, "p - u_t17_offset");
  ASSERT_GT(reads, 0);
  EXPECT_EQ(shader.node_at_line(reads), "t17");
}

TEST(InlineNodes, AGlslangErrorInAnInlinedNodeNamesItAndItsLine) {
  fx::NodeLibrary library = fx::NodeLibrary::builtin();
  try {
    library.add(fx::parse_node_file(R"(/* fxnode
{"name": "broken_move", "category": "space", "output": "sdf", "bound": "@in.bound", "doc": "Reads a w of a vec3.",
 "inputs": [{"name": "in", "type": "sdf", "doc": "The field."}], "params": []}
*/
//--- instance
vec3 q = p;
return @in(q.w);
)",
                                    "broken_move.glsl"));
  } catch (const fx::InputError& e) {
    FAIL() << e.what();
  }
  fx::Graph chain = fx::test::translate_chain("sphere", ids(300));
  chain.nodes[150].type = "broken_move";  // "t150", fed by t149, feeding t151
  chain.nodes[150].params.clear();
  fx::GeneratedShader shader;
  try {
    shader = fx::generate_shader(chain, library, {fx::Target::Glsl, false});
  } catch (const fx::InputError& e) {
    FAIL() << e.what();
  }
  ASSERT_EQ(count(shader.source, "\nSdf n_t150("), 0) << "the broken node is inlined";
  const fx::ValidationResult result = fx::validate_generated(shader);
  ASSERT_FALSE(result.ok);
  ASSERT_FALSE(result.errors.empty());
  EXPECT_EQ(result.errors[0].node_id, "t150") << result.log;
  const auto* origin = shader.origin_of_line(result.errors[0].line);
  ASSERT_NE(origin, nullptr);
  EXPECT_EQ(origin->file, "broken_move.glsl");
  EXPECT_EQ(origin->line, 7) << "the body's second line, in the node file";
}

TEST(InlineNodes, ANodeUsedTwiceOrAGraphUnderTheThresholdKeepsItsFunction) {
  // The sphere feeds both inputs of a union: written twice if inlined, so it is not.
  fx::Graph g;
  g.nodes.push_back({"ball", "sphere", {}, {0, 0}});
  g.nodes.push_back({"pair", "union", {}, {0, 0}});
  g.nodes.push_back({"render", "render", {}, {0, 0}});
  g.links.push_back({{"ball", "out"}, {"pair", "a"}});
  g.links.push_back({{"ball", "out"}, {"pair", "b"}});
  g.links.push_back({{"pair", "out"}, {"render", "scene"}});
  g.output = "render";
  const fx::GeneratedShader shader =
      fx::generate_shader(g, fx::test::builtin_library(), inline_everything(fx::Target::Glsl));
  EXPECT_NE(shader.source.find("Sdf n_ball(vec3 p)"), std::string::npos) << shader.source;
  EXPECT_NE(shader.source.find("vec4 nb_ball()"), std::string::npos);
  EXPECT_TRUE(fx::validate_generated(shader).ok);

  // A small graph as written: one function per node (the example in docs/generated-example.md).
  const fx::Graph chain = fx::test::translate_chain("sphere", ids(3));
  const fx::GeneratedShader plain = fx::generate_shader(chain, fx::test::builtin_library(), {fx::Target::Glsl, false});
  EXPECT_NE(plain.source.find("Sdf n_ball(vec3 p)"), std::string::npos);
  EXPECT_NE(plain.source.find("Sdf n_t1(vec3 p)"), std::string::npos);
  EXPECT_EQ(plain.source.find("nr_"), std::string::npos);
  const fx::GeneratedShader inlined =
      fx::generate_shader(chain, fx::test::builtin_library(), inline_everything(fx::Target::Glsl));
  EXPECT_EQ(inlined.source.find("Sdf n_ball(vec3 p)"), std::string::npos) << inlined.source;
  EXPECT_NE(inlined.source.find("Sdf n_t2(vec3 p) {"), std::string::npos) << inlined.source;
}

// Every example with every node inlined that can be, for each target: glslang accepts it, and
// it draws the golden picture (the same references as tests/test_render_golden.cpp).
TEST(InlineNodes, EveryExampleInlinedValidatesAndMatchesItsGolden) {
  const std::vector<fs::path> graphs = fx::test::example_graph_files();
  ASSERT_GE(graphs.size(), 25u);
  fx::test::gl_context();
  fx::Renderer renderer;
  fx::RenderSettings settings;
  settings.width = 96;
  settings.height = 54;
  settings.samples = 2;
  int changed = 0;
  for (const fs::path& path : graphs) {
    SCOPED_TRACE(path.string());
    const fx::Graph graph = fx::load_graph_file(path, fx::test::builtin_library());
    for (const auto& [target, bake] : {std::pair{fx::Target::Glsl, false}, std::pair{fx::Target::Shadertoy, true},
                                       std::pair{fx::Target::Web, false}}) {
      const fx::GeneratedShader shader =
          fx::generate_shader(graph, fx::test::builtin_library(), inline_everything(target, bake));
      const fx::ValidationResult result = fx::validate_generated(shader);
      EXPECT_TRUE(result.ok) << fx::target_info(target).name << ":\n" << result.log.substr(0, 2000);
    }
    const fx::GeneratedShader live =
        fx::generate_shader(graph, fx::test::builtin_library(), inline_everything(fx::Target::GlslLive));
    const fx::GeneratedShader plain =
        fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::GlslLive, false});
    if (live.source != plain.source) ++changed;

    renderer.set_shader(live);
    const fx::Image image = renderer.render(settings);
    EXPECT_TRUE(fx::test::matches_golden(image, fx::test::example_golden_name(path)));
  }
  // Most examples are a fractal feeding the render node: nothing to inline (the random graphs
  // below have more chains).
  EXPECT_GE(changed, 3) << "some examples have a node to inline";
}

// Random valid graphs (tests/random_graph.h: every node type, shared inputs, driven params):
// inlined wherever it can be, each validates and draws what its plain shader draws.
TEST(InlineNodes, RandomGraphsInlinedDrawThePlainPicture) {
  fx::test::gl_context();
  fx::Renderer renderer;
  fx::RenderSettings settings;
  settings.width = 48;
  settings.height = 27;
  settings.samples = 1;
  fx::test::RandomGraphShape shape;
  shape.max_nodes = 24;
  int changed = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE(seed);
    const fx::Graph graph = fx::test::random_valid_graph(fx::test::builtin_library(), seed, shape);
    const fx::GeneratedShader inlined =
        fx::generate_shader(graph, fx::test::builtin_library(), inline_everything(fx::Target::GlslLive));
    const fx::GeneratedShader plain =
        fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::GlslLive, false});
    if (inlined.source == plain.source) continue;
    ++changed;
    const fx::ValidationResult result = fx::validate_generated(inlined);
    ASSERT_TRUE(result.ok) << result.log.substr(0, 2000);
    renderer.set_shader(plain);
    const fx::Image expected = renderer.render(settings);
    renderer.set_shader(inlined);
    const fx::Image actual = renderer.render(settings);
    EXPECT_TRUE(fx::test::images_similar(actual, expected, "inlined_random_" + std::to_string(seed)));
  }
  EXPECT_GE(changed, 10) << "most random graphs have a chain to inline";
}

}  // namespace
