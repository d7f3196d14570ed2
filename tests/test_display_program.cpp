// SPDX-License-Identifier: MIT
// The viewer's resolve through a program of its own (Target::Display, Renderer::set_display_shader):
// the same picture as the scene program's mode 1, following the display params as they are set,
// without any of the scene's code in it; and the tiles of a render (RenderSettings::display).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fx/glsl_validator.h"
#include "render_test_support.h"

namespace {

constexpr int kW = 96, kH = 54;

fx::Graph bulb() {
  fx::Graph g = fx::load_graph_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", fx::test::builtin_library());
  fx::Node& render = *g.find(g.output);
  render.params["exposure"] = 1.7;
  render.params["tonemap"] = std::string("reinhard");
  render.params["gamma"] = 2.0;
  return g;
}

float max_difference(const fx::Image& a, const fx::Image& b) {
  float worst = 0.0f;
  for (size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, std::abs(a.rgba[i] - b.rgba[i]));
  return worst;
}

TEST(DisplayProgram, HoldsTheDisplayTransformAlone) {
  const fx::GeneratedShader display =
      fx::generate_shader(bulb(), fx::test::builtin_library(), {fx::Target::Display, false});
  const std::string& s = display.source;
  EXPECT_NE(s.find("vec3 fx_display("), std::string::npos);
  for (const char* scene : {"fx_scene", "fx_march", "fx_render_pixel", "fx_cone"})
    EXPECT_EQ(s.find(scene), std::string::npos) << scene << " in the display program";
  EXPECT_TRUE(fx::validate_generated(display).ok);
}

TEST(DisplayProgram, ResolvesTheScenesPictureAndFollowsItsParams) {
  fx::test::gl_context();
  fx::Renderer renderer;
  const fx::Graph graph = bulb();
  renderer.set_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::GlslLive, false}));
  renderer.begin_accumulation(kW, kH);
  renderer.add_sample();
  renderer.add_sample();
  const fx::Image by_scene = fx::test::resolve_progressive(renderer, kW, kH);
  renderer.set_display_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Display, false}));
  const fx::Image by_display = fx::test::resolve_progressive(renderer, kW, kH);
  EXPECT_LT(max_difference(by_scene, by_display), 1e-5f);

  // A display param set after: both programs take it (the scene's program for a render, the
  // display one for the viewer's resolve).
  ASSERT_TRUE(renderer.set_param("u_render_exposure", {0.4}));
  const fx::Image darker = fx::test::resolve_progressive(renderer, kW, kH);
  EXPECT_GT(max_difference(darker, by_display), 0.05f) << "the exposure reached the display program";
  // The same display transform again with another default (a rebuild): kept, at the new values.
  fx::Graph brighter = graph;
  brighter.find(brighter.output)->params["exposure"] = 3.0;
  renderer.set_display_shader(fx::generate_shader(brighter, fx::test::builtin_library(), {fx::Target::Display, false}));
  EXPECT_GT(max_difference(fx::test::resolve_progressive(renderer, kW, kH), darker), 0.05f);
  renderer.set_display_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Display, false}));
  ASSERT_TRUE(renderer.set_param("u_render_exposure", {0.4}));
  renderer.set_display_shader({});  // back to the scene's mode 1, with the same exposure
  EXPECT_LT(max_difference(fx::test::resolve_progressive(renderer, kW, kH), darker), 1e-5f);
}

// A render's tiles resolve with the display program when the settings carry one: the same
// picture as the scene program's mode 1 (samples jittered and not), at the params the renderer
// holds (an exposure set after the shader), and the renderer compiled it beside the scene's.
TEST(DisplayProgram, ResolvesTheTilesOfARender) {
  fx::test::gl_context();
  const fx::Graph graph = bulb();
  fx::Renderer renderer;
  renderer.set_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Glsl, false}));
  const fx::GeneratedShader display =
      fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Display, false});
  for (int samples : {1, 3}) {
    SCOPED_TRACE(samples);
    ASSERT_TRUE(renderer.set_param("u_render_exposure", {0.6}));
    fx::RenderSettings settings;
    settings.width = kW;
    settings.height = kH;
    settings.samples = samples;
    settings.tile_size = 32;     // several tiles: the scene's program draws again after each resolve
    settings.draw_budget = 0.0;  // untimed: the same pieces in both renders
    const fx::Image by_scene = renderer.render(settings);
    settings.display = display;
    const fx::Image by_display = renderer.render(settings);
    EXPECT_EQ(renderer.compiled_programs(), 2) << "the display program resolved the tiles";
    EXPECT_LT(max_difference(by_scene, by_display), 1e-5f);
    ASSERT_TRUE(renderer.set_param("u_render_exposure", {1.7}));
    EXPECT_GT(max_difference(renderer.render(settings), by_display), 0.05f) << "the display program took the exposure";
  }
}

}  // namespace
