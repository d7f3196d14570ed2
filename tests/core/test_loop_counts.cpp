// SPDX-License-Identifier: MIT
// Loop counts the bake does not unroll (issue 12, round 5): a param marked "loop" in its node file
// is emitted, where it is baked, as the constant wrapped in fx_loop_count(...) (the constant plus
// a zero the driver's compiler cannot see), so a constant count does not unroll the loop.
// GL-free: the node-file field and the generated source (the pictures: test_render_shadertoy.cpp,
// the baking targets' validation: test_loop_counts.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../code_node_scene.h"
#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

const char* const kCounter = R"(/* fxnode
{
  "name": "counter",
  "category": "primitive",
  "output": "sdf",
  "doc": "A sphere whose radius is a sum, counted in two loops.",
  "params": [
    {"name": "steps", "type": "int", "default": 6, "min": 1, "max": 64, "loop": true, "doc": "Marked."},
    {"name": "laps", "type": "int", "default": 3, "min": 1, "max": 64, "doc": "Not marked."}
  ]
}
*/
//--- instance
float r = 0.0;
for (int i = 0; i < $steps; i++) r += 0.1;
for (int i = 0; i < $laps; i++) r += 0.1;
return Sdf(length(p) - r, 0.0);
)";

std::string first_message(const fx::InputError& e) { return e.diagnostics().at(0).to_string(); }

// The built-in library with the counter node added.
fx::NodeLibrary library_with_counter() {
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  lib.add(fx::parse_node_file(kCounter, "counter.glsl"));
  return lib;
}

fx::Graph counter_graph() {
  fx::Graph g;
  g.nodes.push_back({"c", "counter", {}, {0, 0}});
  g.nodes.push_back({"render", "render", {}, {0, 0}});
  g.links.push_back({{"c", "out"}, {"render", "scene"}});
  g.output = "render";
  return g;
}

bool has(const std::string& source, const std::string& text) { return source.find(text) != std::string::npos; }

TEST(LoopCounts, TheNodeFileMarksAnIntParam) {
  const fx::NodeDef def = fx::parse_node_file(kCounter, "counter.glsl");
  EXPECT_TRUE(def.find_param("steps")->loop);
  EXPECT_FALSE(def.find_param("laps")->loop);
}

TEST(LoopCounts, ABadMarkIsOneLineNamingTheFileTheParamAndTheField) {
  const std::string mark = "\"loop\": true,";
  for (const auto& [replacement, message] : std::vector<std::pair<std::string, std::string>>{
           {"\"loop\": \"yes\",",
            "counter.glsl:8:81: at /params/0/loop: param 'steps': \"loop\" must be true or false, not a string"},
           {"\"loop\": 1,", "counter.glsl:8:81: at /params/0/loop: param 'steps': \"loop\" must be true or false"},
           {"\"lop\": true,", "counter.glsl:8:80: at /params/0/lop: unknown field 'lop' (did you mean 'loop'?)"}}) {
    std::string text = kCounter;
    text.replace(text.find(mark), mark.size(), replacement);
    try {
      fx::parse_node_file(text, "counter.glsl");
      ADD_FAILURE() << "expected an error for " << replacement;
    } catch (const fx::InputError& e) {
      ASSERT_EQ(e.diagnostics().size(), 1u) << replacement;
      EXPECT_EQ(first_message(e).rfind(message, 0), 0u) << first_message(e);
      EXPECT_EQ(first_message(e).find('\n'), std::string::npos);
    }
  }
  // Only an int is a count.
  std::string text = kCounter;
  const std::string laps = R"("name": "laps", "type": "int", "default": 3, "min": 1, "max": 64,)";
  text.replace(text.find(laps), laps.size(),
               R"("name": "laps", "type": "float", "default": 3.0, "min": 1.0, "max": 64.0, "loop": true,)");
  try {
    fx::parse_node_file(text, "counter.glsl");
    ADD_FAILURE() << "expected an error for a float marked as a loop count";
  } catch (const fx::InputError& e) {
    EXPECT_NE(first_message(e).find("at /params/1/loop: param 'laps': \"loop\" marks an int param"), std::string::npos)
        << first_message(e);
  }
}

TEST(LoopCounts, ABakedMarkedCountIsOpaqueAndTheUnmarkedOneAConstant) {
  const fx::NodeLibrary lib = library_with_counter();
  const fx::Graph g = counter_graph();
  for (fx::Target target : {fx::Target::GlslBaked, fx::Target::Shadertoy}) {
    const std::string s = fx::generate_shader(g, lib, {target, false}).source;
    SCOPED_TRACE(s);
    // The constants keep their values: the picture is the same.
    EXPECT_TRUE(has(s, "const int u_c_steps = 6;"));
    EXPECT_TRUE(has(s, "const int u_c_laps = 3;"));
    EXPECT_TRUE(has(s, "for (int i = 0; i < fx_loop_count(u_c_steps); i++) r += 0.1;"));
    EXPECT_TRUE(has(s, "for (int i = 0; i < u_c_laps; i++) r += 0.1;"));
    EXPECT_TRUE(has(s, "int fx_loop_count(int n) { return n + min(fx_frame, 0); }"));
    EXPECT_LT(s.find("int fx_loop_count(int n)"), s.find("Sdf n_c(vec3 p)")) << "declared before its use";
  }
  // Shadertoy's fx_frame is its iFrame.
  EXPECT_TRUE(has(fx::generate_shader(g, lib, {fx::Target::Shadertoy, true}).source, "#define fx_frame iFrame"));
  // --bake on the glsl target and the mesh export's field sampler bake too.
  for (fx::Target target : {fx::Target::Glsl, fx::Target::Field, fx::Target::Probe, fx::Target::Web})
    EXPECT_TRUE(has(fx::generate_shader(g, lib, {target, true}).source, "fx_loop_count(u_c_steps)"));
}

TEST(LoopCounts, WhereTheCountIsAUniformOrTheSwitchIsOffNothingIsWrapped) {
  const fx::NodeLibrary lib = library_with_counter();
  const fx::Graph g = counter_graph();
  for (fx::Target target : {fx::Target::Glsl, fx::Target::GlslLive, fx::Target::Web}) {
    const std::string s = fx::generate_shader(g, lib, {target, false}).source;
    EXPECT_FALSE(has(s, "fx_loop_count")) << fx::target_info(target).name;
    EXPECT_TRUE(has(s, "i < u_c_steps;"));
  }
  // A drag program: the dragged count is a uniform, opaque already.
  fx::CodegenOptions drag{fx::Target::GlslBaked, false};
  drag.live_params = {{"c", "steps"}};
  EXPECT_FALSE(has(fx::generate_shader(g, lib, drag).source, "fx_loop_count"));
  // Off: the bake as before round 5, byte for byte but for the wrapper.
  fx::CodegenOptions off{fx::Target::GlslBaked, false};
  off.opaque_loops = false;
  const std::string plain = fx::generate_shader(g, lib, off).source;
  EXPECT_FALSE(has(plain, "fx_loop_count"));
  EXPECT_TRUE(has(plain, "i < u_c_steps;"));
  // An animated count stays a uniform the host sets: nothing to hide.
  fx::Graph animated = g;
  animated.animation = fx::Animation{};
  animated.animation->tracks.push_back({"c", "steps", {{0.0, 2.0}, {1.0, 8.0}}});
  EXPECT_FALSE(has(fx::generate_shader(animated, lib, {fx::Target::GlslBaked, false}).source, "fx_loop_count"));
}

TEST(LoopCounts, TheDisplayProgramHasNoLoopCountAndNoFrame) {
  // The display target declares no fx_frame: fx_loop_count must not be written there.
  const fx::NodeLibrary lib = library_with_counter();
  const std::string s = fx::generate_shader(counter_graph(), lib, {fx::Target::Display, true}).source;
  EXPECT_FALSE(has(s, "fx_loop_count"));
}

TEST(LoopCounts, ACodeNodeMarksACountTooAndKeepsTheMarkWhenSaved) {
  const std::string code = R"graph({"id": "ball", "type": "code", "params": {},
  "code": {"output": "sdf", "doc": "Counted.",
  "params": [{"name": "n", "type": "int", "default": 4, "min": 1, "max": 16, "loop": true, "doc": "Steps."}],
  "body": "float r = 0.0;\nfor (int i = 0; i < $n; i++) r += 0.25;\nreturn Sdf(length(p) - r, 0.0);\n"}})graph";
  const fx::Graph g = fx::parse_graph(fx::test::scene(code), "g.json", fx::test::builtin_library());
  ASSERT_NE(g.find("ball")->code, nullptr);
  EXPECT_TRUE(g.find("ball")->code->find_param("n")->loop);
  const std::string text = fx::serialize_graph(g);
  EXPECT_NE(text.find("\"loop\": true"), std::string::npos);
  EXPECT_EQ(fx::serialize_graph(fx::parse_graph(text, "g.json", fx::test::builtin_library())), text);
  EXPECT_TRUE(has(fx::generate_shader(g, fx::test::builtin_library(), {fx::Target::GlslBaked, false}).source,
                  "(i < fx_loop_count(u_ball_n)) && fx_loop_guard(fx_loop_n, 0);"));  // and guarded
  // A bad mark in a code node: at its pointer in the graph file.
  const std::string bad = fx::test::replace(code, "\"loop\": true", "\"loop\": \"on\"");
  try {
    fx::parse_graph(fx::test::scene(bad), "g.json", fx::test::builtin_library());
    ADD_FAILURE() << "expected an error";
  } catch (const fx::InputError& e) {
    const std::string m = first_message(e);
    EXPECT_NE(m.find("g.json:"), std::string::npos) << m;
    EXPECT_NE(m.find("node 'ball' at /nodes/0/code/params/0/loop"), std::string::npos) << m;
    EXPECT_NE(m.find("\"loop\" must be true or false"), std::string::npos) << m;
  }
}

}  // namespace
