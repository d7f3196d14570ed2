// SPDX-License-Identifier: MIT
// The renderer itself: jitter, accumulation, tiles, the progressive (viewer) path, parameters
// without recompiling, and driver errors named on their node.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "image_compare.h"
#include "render_test_support.h"

namespace {

using fx::test::contract_shader;
using fx::test::render_shader;

// A smooth pattern that depends on the exact pixel position, plus a hard-edged disc whose
// antialiasing depends on the jitter.
const char* const kPatternShade = R"(
vec3 shade(vec2 p, vec2 res) {
  vec2 c = p - 0.5 * res;
  float disc = length(c) < 0.3 * res.y ? 1.0 : 0.0;
  return vec3(0.5 + 0.5 * sin(p.x * 0.37) * cos(p.y * 0.23), disc, fract(fx_time));
}
)";

std::string example_path(const std::string& name) { return std::string(FX_SOURCE_DIR) + "/graphs/examples/" + name; }

fx::GeneratedShader example_shader(const std::string& name) {
  const fx::Graph graph = fx::load_graph_file(example_path(name), fx::test::builtin_library());
  return fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Glsl, false});
}

double mean_abs_difference(const fx::Image& a, const fx::Image& b) {
  return fx::test::measure_difference(a, b, 1.0).mean_abs_error;
}

double max_abs_difference(const fx::Image& a, const fx::Image& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, std::abs(double(a.rgba[i]) - double(b.rgba[i])));
  return worst;
}

TEST(RenderJitter, FirstSampleIsThePixelCentreAndTheRestStayInThePixel) {
  EXPECT_EQ(fx::sample_jitter(0)[0], 0.0);
  EXPECT_EQ(fx::sample_jitter(0)[1], 0.0);
  double mean_x = 0.0, mean_y = 0.0;
  for (int i = 0; i < 256; ++i) {
    const auto j = fx::sample_jitter(i);
    for (double c : j) {
      EXPECT_GE(c, -0.5);
      EXPECT_LT(c, 0.5);
    }
    mean_x += j[0] / 256.0;
    mean_y += j[1] / 256.0;
  }
  // Low discrepancy: the samples balance around the centre, so the box filter is unbiased.
  EXPECT_NEAR(mean_x, 0.0, 0.01);
  EXPECT_NEAR(mean_y, 0.0, 0.01);
  EXPECT_EQ(fx::sample_jitter(17), fx::sample_jitter(17)) << "deterministic";
}

TEST(RenderAccumulation, MoreSamplesConverge) {
  const fx::GeneratedShader shader = example_shader("mandelbulb.json");
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(shader);
  fx::RenderSettings settings;
  settings.width = 128;
  settings.height = 72;
  auto with_samples = [&](int n) {
    settings.samples = n;
    return renderer.render(settings);
  };
  const fx::Image s1 = with_samples(1), s2 = with_samples(2), s16 = with_samples(16), s32 = with_samples(32);
  const double early = mean_abs_difference(s1, s2), late = mean_abs_difference(s16, s32);
  EXPECT_GT(early, 0.0) << "jitter changes the image";
  EXPECT_LT(late, early) << "|16 - 32| = " << late << ", |1 - 2| = " << early;
  EXPECT_LT(late, 0.5 * early);
}

TEST(RenderTiles, TilesGiveTheSameImageAsOneDraw) {
  // 100 x 70 in 16-pixel tiles leaves partial tiles on the right and at the bottom.
  const fx::GeneratedShader shader = contract_shader(kPatternShade);
  const fx::Image whole = render_shader(shader, 100, 70, 1, 256);
  const fx::Image tiled = render_shader(shader, 100, 70, 1, 16);
  EXPECT_EQ(max_abs_difference(whole, tiled), 0.0) << "one sample: pixel centres are exact in both";
  const fx::Image whole4 = render_shader(shader, 100, 70, 4, 256);
  const fx::Image tiled4 = render_shader(shader, 100, 70, 4, 16);
  EXPECT_LT(max_abs_difference(whole4, tiled4), 1e-4) << "jittered: the same up to float rounding";
}

TEST(RenderTiles, GeneratedShaderTilesHaveNoSeams) {
  const fx::GeneratedShader shader = example_shader("mandelbulb.json");
  const fx::Image whole = render_shader(shader, 96, 54, 1, 256);
  const fx::Image tiled = render_shader(shader, 96, 54, 1, 20);
  EXPECT_TRUE(fx::test::images_similar(tiled, whole, "tiles_vs_one_draw", {1e-5, 1e-4, 0.0}));
}

TEST(RenderProgressive, AccumulatedPassesResolveToTheSameImageAsRender) {
  constexpr int kWidth = 64, kHeight = 40, kSamples = 4;
  const fx::GeneratedShader shader = contract_shader(kPatternShade);
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(shader);
  fx::RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.samples = kSamples;
  const fx::Image reference = renderer.render(settings);

  renderer.begin_accumulation(kWidth, kHeight);
  renderer.add_sample();
  renderer.begin_accumulation(kWidth, kHeight);  // a camera move: restart
  EXPECT_EQ(renderer.accumulated_samples(), 0);
  for (int i = 0; i < kSamples; ++i) renderer.add_sample();
  EXPECT_EQ(renderer.accumulated_samples(), kSamples);
  // Shown as the viewer's window shows it: an RGBA8 framebuffer.
  const fx::Image shown = fx::test::resolve_progressive(renderer, kWidth, kHeight, GL_RGBA8);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  // The window is 8-bit: allow its quantisation.
  EXPECT_LT(max_abs_difference(shown, reference), 1.0 / 255.0 + 1e-4);
}

TEST(RenderProgressive, AFrameHoldsTheRendersImageAndTheViewGoesOnAroundIt) {
  // The viewer lays the render's frame on the part of the window its panels leave: inside the
  // frame the picture is the render's (the cone pre-pass included), and around it the camera looks
  // on past the frame's edges. The frame is off centre both ways, so a flip or a lost origin shows.
  constexpr int kWidth = 96, kHeight = 60, kFrameW = 48, kFrameH = 30, kFrameX = 12;
  const fx::GeneratedShader shader = example_shader("mandelbulb.json");
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(shader);
  fx::RenderSettings settings;
  settings.width = kFrameW;
  settings.height = kFrameH;
  settings.samples = 1;
  const fx::Image reference = renderer.render(settings);

  renderer.begin_accumulation(kWidth, kHeight, 0.0, {double(kFrameX) / kWidth, 0.5, 0.5, 0.5});  // the top half
  renderer.add_sample();
  const fx::Image shown = fx::test::resolve_progressive(renderer, kWidth, kHeight);
  fx::Image inside(kFrameW, kFrameH);
  for (int y = 0; y < kFrameH; ++y)
    for (int x = 0; x < kFrameW; ++x) std::copy_n(shown.pixel(kFrameX + x, y), 4, inside.pixel(x, y));
  EXPECT_LT(mean_abs_difference(inside, reference), 0.01);
  // Below the frame the fractal goes on (the bulb's lower half), not black or a copy.
  double below = 0.0;
  for (int y = kFrameH; y < kHeight; ++y)
    for (int x = kFrameX; x < kFrameX + kFrameW; ++x) below += shown.pixel(x, y)[0];
  EXPECT_GT(below / (kFrameW * (kHeight - kFrameH)), 0.05);
  renderer.begin_accumulation(kWidth, kHeight);  // the whole target again
  renderer.add_sample();
  const fx::Image whole = fx::test::resolve_progressive(renderer, kWidth, kHeight);
  EXPECT_GT(mean_abs_difference(whole, shown), 0.01) << "the frame moved the picture";
  EXPECT_THROW(renderer.begin_accumulation(kWidth, kHeight, 0.0, {0, 0, 0, 1}), std::invalid_argument);
}

TEST(RenderParams, SetParamChangesTheImageWithoutRecompiling) {
  const fx::GeneratedShader shader = fx::test::shader_for_graph(R"({"format": "fxplorer-graph", "version": 1,
    "output": "render", "nodes": [{"id": "ball", "type": "sphere", "params": {"radius": 1.0}},
      {"id": "render", "type": "render", "params": {"camera_position": [0.0, 0.0, -4.0]}}],
    "links": [{"from": "ball.out", "to": "render.scene"}]})");
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(shader);
  fx::RenderSettings settings;
  settings.width = 64;
  settings.height = 36;
  const double big = fx::test::red_sum(renderer.render(settings), 0, 0, 64, 36);
  EXPECT_TRUE(renderer.set_param("u_ball_radius", {0.5}));
  const double small = fx::test::red_sum(renderer.render(settings), 0, 0, 64, 36);
  EXPECT_LT(small, 0.5 * big);
  EXPECT_EQ(renderer.cached_programs(), 1u);
  renderer.set_shader(shader);  // same hash: from the cache, params back to the graph's
  EXPECT_EQ(renderer.cached_programs(), 1u);
  EXPECT_NEAR(fx::test::red_sum(renderer.render(settings), 0, 0, 64, 36), big, 1e-3);

  EXPECT_FALSE(renderer.set_param("u_nobody_nothing", {1.0}));
  EXPECT_THROW(renderer.set_param("u_ball_radius", {1.0, 2.0}), std::invalid_argument);
}

TEST(RenderErrors, DriverErrorsNameTheNode) {
  fx::NodeLibrary library = fx::NodeLibrary::builtin();
  library.add(fx::parse_node_file(R"(/* fxnode
{"name": "broken", "category": "test", "output": "sdf", "doc": "Does not compile.", "params": []}
*/
//--- instance
return Sdf(length(p) - undefined_radius, fx_trap_init());
)",
                                  "test/broken.glsl"));
  const fx::Graph graph = fx::parse_graph(R"({"format": "fxplorer-graph", "version": 1, "output": "render",
    "nodes": [{"id": "oops", "type": "broken"}, {"id": "render", "type": "render"}],
    "links": [{"from": "oops.out", "to": "render.scene"}]})",
                                          "broken.json", library);
  const fx::GeneratedShader shader = fx::generate_shader(graph, library, {fx::Target::Glsl, false});
  fx::test::gl_context();
  fx::Renderer renderer;
  try {
    renderer.set_shader(shader);
    FAIL() << "a shader with an undeclared identifier compiled";
  } catch (const fx::ShaderBuildError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    EXPECT_EQ(e.diagnostics().front().node_id, "oops") << e.diagnostics().front().to_string();
    EXPECT_NE(e.diagnostics().front().message.find("undefined_radius"), std::string::npos)
        << e.diagnostics().front().message;
  }
  EXPECT_FALSE(renderer.has_shader());
}

TEST(RenderErrors, ShaderOutsideTheContractIsRefused) {
  fx::GeneratedShader shader;
  shader.source = "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  shader.hash = 42;
  fx::test::gl_context();
  fx::Renderer renderer;
  EXPECT_THROW(renderer.set_shader(shader), fx::ShaderBuildError);
}

}  // namespace
