// SPDX-License-Identifier: MIT
// Fast values (issue 12): a param's node file may list values its code takes a cheaper path at;
// the viewer's uniform program (target glsl-live) makes a param at one of them a constant and
// lists it in GeneratedShader::fast_constants. GL-free: the node-file field and the generated
// source (the pictures and the viewer: test_program_specialiser.cpp, test_editor_viewer.cpp).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "fx/codegen.h"
#include "fx/graph.h"
#include "fx/node_library.h"

namespace {

const char* const kGate = R"(/* fxnode
{
  "name": "gate",
  "category": "primitive",
  "output": "sdf",
  "doc": "A sphere that grows a bump unless its bump is 0.",
  "params": [
    {"name": "bump", "type": "float", "default": 0.0, "fast_values": [0.0], "min": 0.0, "max": 1.0, "doc": "Marked."},
    {"name": "radius", "type": "float", "default": 1.0, "min": 0.1, "max": 4.0, "doc": "Not marked."}
  ]
}
*/
//--- instance
float d = length(p) - $radius;
if ($bump != 0.0) d -= $bump * sin(8.0 * p.x);
return Sdf(d, 0.0);
)";

std::string first_message(const fx::InputError& e) { return e.diagnostics().at(0).to_string(); }

fx::NodeLibrary library_with_gate() {
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  lib.add(fx::parse_node_file(kGate, "gate.glsl"));
  return lib;
}

fx::Graph gate_graph(double bump) {
  fx::Graph g;
  g.nodes.push_back({"g", "gate", {{"bump", bump}}, {0, 0}});
  g.nodes.push_back({"render", "render", {}, {0, 0}});
  g.links.push_back({{"g", "out"}, {"render", "scene"}});
  g.output = "render";
  return g;
}

bool has(const std::string& source, const std::string& text) { return source.find(text) != std::string::npos; }

TEST(FastValues, TheNodeFileFieldIsRead) {
  const fx::NodeDef def = fx::parse_node_file(kGate, "gate.glsl");
  EXPECT_EQ(def.find_param("bump")->fast_values, (std::vector<std::vector<double>>{{0.0}}));
  EXPECT_TRUE(def.find_param("radius")->fast_values.empty());
  // The library's marks (node-format.md lists them).
  const fx::NodeLibrary& lib = fx::NodeLibrary::builtin();
  EXPECT_EQ(lib.find("mandelbulb")->find_param("power")->fast_values, (std::vector<std::vector<double>>{{8.0}}));
  EXPECT_EQ(lib.find("render")->find_param("aperture")->fast_values, (std::vector<std::vector<double>>{{0.0}}));
  EXPECT_EQ(lib.find("plane_fold")->find_param("normal")->fast_values.size(), 6u) << "the six axis directions";
}

TEST(FastValues, ABadMarkIsOneLineNamingTheFileTheParamAndTheField) {
  const std::string mark = R"("fast_values": [0.0],)";
  for (const auto& [replacement, message] : std::vector<std::pair<std::string, std::string>>{
           {R"("fast_values": 0.0,)",
            "at /params/0/fast_values: param 'bump': \"fast_values\" is an array of 1 to 8 "
            "values, not a number"},
           {R"("fast_values": [],)", "at /params/0/fast_values: param 'bump': \"fast_values\" is an array"},
           {R"("fast_values": ["0"],)",
            "at /params/0/fast_values/0: param 'bump': a fast value is a number of its "
            "type within its range, not a string"},
           {R"("fast_values": [0.0, 7.0],)", "at /params/0/fast_values/1: param 'bump': a fast value is a number"},
           {R"("fast_value": [0.0],)",
            "at /params/0/fast_value: unknown field 'fast_value' (did you mean "
            "'fast_values'?)"}}) {
    std::string text = kGate;
    text.replace(text.find(mark), mark.size(), replacement);
    try {
      fx::parse_node_file(text, "gate.glsl");
      ADD_FAILURE() << "expected an error for " << replacement;
    } catch (const fx::InputError& e) {
      ASSERT_EQ(e.diagnostics().size(), 1u) << replacement;
      EXPECT_EQ(first_message(e).rfind("gate.glsl:", 0), 0u) << first_message(e);
      EXPECT_NE(first_message(e).find(message), std::string::npos) << first_message(e);
      EXPECT_EQ(first_message(e).find('\n'), std::string::npos);
    }
  }
  // A vector's fast value is an array of its components.
  {
    std::string text = kGate;
    const std::string radius = R"("name": "radius", "type": "float", "default": 1.0,)";
    text.replace(text.find(radius), radius.size(),
                 R"("name": "radius", "type": "vec3", "default": [1.0, 1.0, 1.0], "fast_values": [[1.0, 1.0]],)");
    try {
      fx::parse_node_file(text, "gate.glsl");
      ADD_FAILURE() << "expected an error for a vec3 fast value of two numbers";
    } catch (const fx::InputError& e) {
      EXPECT_NE(first_message(e).find("at /params/1/fast_values/0: param 'radius': a fast value is an array of 3 "
                                      "numbers within its range, not an array"),
                std::string::npos)
          << first_message(e);
    }
  }
  // Only a float, an int or a vector has a fast value; an int's is whole.
  for (const std::string& param :
       {std::string(R"("name": "bump", "type": "bool", "default": false, "fast_values": [0.0],)"),
        std::string(R"("name": "bump", "type": "color", "default": [0, 0, 0], "fast_values": [[0, 0, 0]],)"),
        std::string(R"("name": "bump", "type": "int", "default": 0, "fast_values": [0.5],)")}) {
    std::string text = kGate;
    const std::string bump = R"("name": "bump", "type": "float", "default": 0.0, "fast_values": [0.0],)";
    text.replace(text.find(bump), bump.size(), param);
    EXPECT_THROW(fx::parse_node_file(text, "gate.glsl"), fx::InputError) << param;
  }
}

TEST(FastValues, OnlyTheUniformProgramMakesAParamAtAFastValueAConstant) {
  const fx::NodeLibrary lib = library_with_gate();
  const fx::GeneratedShader at_fast = fx::generate_shader(gate_graph(0.0), lib, {fx::Target::GlslLive, false});
  EXPECT_TRUE(has(at_fast.source, "const float u_g_bump = 0.0;"));
  EXPECT_TRUE(has(at_fast.source, "uniform float u_g_radius = 1.0;"));
  ASSERT_FALSE(at_fast.fast_constants.empty());
  EXPECT_EQ(at_fast.fast_constants.front().uniform, "u_g_bump");
  EXPECT_EQ(at_fast.fast_constants.front().node_id, "g");
  const fx::GeneratedShader off = fx::generate_shader(gate_graph(0.25), lib, {fx::Target::GlslLive, false});
  EXPECT_TRUE(has(off.source, "uniform float u_g_bump = 0.25;"));
  fx::CodegenOptions general{fx::Target::GlslLive, false};
  general.fast_values = false;
  const fx::GeneratedShader all = fx::generate_shader(gate_graph(0.0), lib, general);
  EXPECT_TRUE(has(all.source, "uniform float u_g_bump = 0.0;"));
  EXPECT_TRUE(all.fast_constants.empty());
  // The glsl and web targets keep every param a uniform, whatever its value.
  for (fx::Target t : {fx::Target::Glsl, fx::Target::Web}) {
    const fx::GeneratedShader s = fx::generate_shader(gate_graph(0.0), lib, {t, false});
    EXPECT_FALSE(has(s.source, "const float u_g_bump")) << fx::target_info(t).name;
    EXPECT_TRUE(s.fast_constants.empty());
  }
}

}  // namespace
