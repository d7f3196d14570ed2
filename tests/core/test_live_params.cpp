// SPDX-License-Identifier: MIT
// The viewer's drag program (issue 12): glsl-baked with a given set of params left uniforms
// (CodegenOptions::live_params), GL-free.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "fx/group.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

fx::Graph example(const char* name) {
  return fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "graphs" / name, fx::test::builtin_library());
}

fx::GeneratedShader drag(const fx::Graph& g, std::set<std::pair<std::string, std::string>> live) {
  fx::CodegenOptions options{fx::Target::GlslBaked, false};
  options.live_params = std::move(live);
  return fx::generate_shader(g, fx::test::builtin_library(), options);
}

TEST(LiveParams, TheNamedParamsStayUniformsAndEveryOtherIsBaked) {
  const fx::Graph g = example("examples/mandelbulb.json");
  const fx::GeneratedShader s = drag(g, {{"bulb", "power"}});
  EXPECT_NE(s.source.find("uniform float u_bulb_power = 8.0;"), std::string::npos);
  EXPECT_NE(s.source.find("const int u_bulb_iterations = 10;"), std::string::npos);
  EXPECT_NE(s.source.find("const float u_bulb_bailout = 2.0;"), std::string::npos);
  EXPECT_NE(s.source.find("const int u_render_max_steps = 128;"), std::string::npos);
  ASSERT_NE(s.find_param("bulb", "power"), nullptr);
  EXPECT_EQ(s.find_param("bulb", "power")->value, std::vector<double>{8.0});
  EXPECT_EQ(s.find_param("bulb", "iterations"), nullptr);
  EXPECT_NE(s.find_param(g.output, "camera_position"), nullptr) << "the camera stays a uniform, as baked";
  EXPECT_EQ(s.params.size(), 3u) << "power and the camera's two";
  // A vec3 and a second node's param.
  const fx::GeneratedShader two = drag(g, {{"bulb", "power"}, {"sun", "position"}});
  EXPECT_NE(two.source.find("uniform vec3 u_sun_position = "), std::string::npos);
  EXPECT_EQ(two.params.size(), 4u);
}

TEST(LiveParams, TheHashDiffersPerSetButNotWithTheLiveValue) {
  fx::Graph g = example("examples/mandelbulb.json");
  const auto& lib = fx::test::builtin_library();
  const std::uint64_t baked = fx::generate_shader(g, lib, {fx::Target::GlslBaked, false}).hash;
  const std::uint64_t power = drag(g, {{"bulb", "power"}}).hash;
  const std::uint64_t bailout = drag(g, {{"bulb", "bailout"}}).hash;
  EXPECT_NE(baked, power);
  EXPECT_NE(power, bailout);
  EXPECT_EQ(drag(g, {}).hash, baked) << "no live param: the baked program";
  // The dragged param's value is a uniform default: the same program (the renderer's cache
  // reuses it for a second drag of the same param); another param's value is a constant.
  const std::string at_8 = drag(g, {{"bulb", "power"}}).source;
  g.find("bulb")->params["power"] = 7.25;
  EXPECT_EQ(drag(g, {{"bulb", "power"}}).hash, power);
  // The program cache's guard agrees: the same program, though the sources differ.
  EXPECT_NE(drag(g, {{"bulb", "power"}}).source, at_8);
  EXPECT_TRUE(fx::same_program(drag(g, {{"bulb", "power"}}).source, at_8));
  EXPECT_FALSE(fx::same_program(drag(g, {{"bulb", "bailout"}}).source, at_8));
  EXPECT_FALSE(fx::same_program(at_8 + "\nvoid f() {}", at_8));
  EXPECT_NE(drag(g, {{"bulb", "bailout"}}).hash, bailout);
}

TEST(LiveParams, AnEnumStaysAConstantAndUnknownNamesChangeNothing) {
  const fx::Graph g = example("examples/mandelbulb.json");
  const fx::GeneratedShader s = drag(g, {{"render", "threshold"}, {"nobody", "power"}, {"bulb", "nothing"}});
  EXPECT_NE(s.source.find("const int u_render_threshold = 1;"), std::string::npos) << "a choice picks code";
  EXPECT_EQ(s.hash, fx::generate_shader(g, fx::test::builtin_library(), {fx::Target::GlslBaked, false}).hash);
}

TEST(LiveParams, AGroupsExposedParamNamesTheInnerUniformAndAnInnerParamItsPath) {
  const fx::Graph g =
      fx::group_nodes(fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "graphs/composed/mandelbox-from-folds.json",
                                          fx::test::builtin_library()),
                      {"boxfold", "spherefold", "scaleadd"}, "box", {{"scaleadd", "scale"}});
  const fx::GeneratedShader exposed = drag(g, {{"box", "scale"}});
  EXPECT_NE(exposed.source.find("uniform float u_box_scaleadd_scale = 2.0;"), std::string::npos);
  ASSERT_NE(exposed.find_param("box", "scale"), nullptr) << "set through the group node's param";
  EXPECT_NE(exposed.source.find("const float u_box_boxfold_limit = 1.0;"), std::string::npos);
  const fx::GeneratedShader inner = drag(g, {{"box/boxfold", "limit"}});
  EXPECT_NE(inner.source.find("uniform float u_box_boxfold_limit = 1.0;"), std::string::npos);
  EXPECT_NE(inner.source.find("const float u_box_scaleadd_scale = 2.0;"), std::string::npos);
}

}  // namespace
