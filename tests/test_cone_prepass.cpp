// SPDX-License-Identifier: MIT
// The cone pre-pass (multi-resolution first hit: per tile in render_job.cpp, over the whole
// progressive picture in renderer.cpp) and the stats mode
// (fx/render_stats.h): the pre-pass starts rays later without changing what they hit, and the
// shader's own counts say what each technique did.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "fx/graph_io.h"
#include "fx/render_stats.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

fx::Graph scene(const std::string& name) {
  return fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "bench" / "scenes" / (name + ".json"),
                             fx::test::builtin_library());
}

fx::RenderSettings small(bool cone) {
  fx::RenderSettings s;
  s.width = 128;
  s.height = 72;
  s.tile_size = 64;  // several tiles: each has its own pre-pass target
  s.cone_prepass = cone;
  return s;
}

double hit_agreement(fx::Renderer& renderer, fx::Graph graph) {
  graph.find(graph.output)->params["debug"] = std::string("hit");
  renderer.set_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Glsl, true}));
  const fx::Image on = renderer.render(small(true)), off = renderer.render(small(false));
  size_t agree = 0;
  for (size_t p = 0; p < on.rgba.size(); p += 4) agree += (on.rgba[p] > 0.5f) == (off.rgba[p] > 0.5f);
  return double(agree) / double(on.rgba.size() / 4);
}

fx::RenderStats stats_of(fx::Renderer& renderer, const fx::Graph& graph, bool cone) {
  renderer.set_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Glsl, true}));
  fx::RenderSettings s = small(cone);
  s.stats = true;
  return fx::summarise_stats(renderer.render(s));
}

TEST(ConePrepass, StartsRaysLaterAndKeepsWhatTheyHit) {
  fx::test::gl_context();
  fx::Renderer renderer;
  // The camera inside the Mandelbox (no bound helps) and an unbounded composed box.
  for (const char* name : {"box_inside", "twisted_box"}) {
    SCOPED_TRACE(name);
    const fx::Graph graph = scene(name);
    EXPECT_GE(hit_agreement(renderer, graph), 0.995);
    const fx::RenderStats on = stats_of(renderer, graph, true), off = stats_of(renderer, graph, false);
    EXPECT_GT(on.cone_share, 0.9);  // every ray starts where its block's cone stopped
    EXPECT_GT(on.cone_saved, 0.5);
    EXPECT_EQ(off.cone_saved, 0.0);
    EXPECT_EQ(off.cone_share, 0.0);
    // The steps the cone took count as the ray's own: the totals stay close.
    EXPECT_NEAR(on.camera_steps, off.camera_steps, 0.25 * off.camera_steps);
    EXPECT_NEAR(on.hit_share, off.hit_share, 0.005);
  }
}

TEST(ConePrepass, OffByTheRenderParam) {
  fx::test::gl_context();
  fx::Renderer renderer;
  fx::Graph graph = scene("twisted_box");
  graph.find(graph.output)->params["cone_prepass"] = std::string("off");
  const fx::RenderStats on = stats_of(renderer, graph, true);
  EXPECT_EQ(on.cone_saved, 0.0);
  EXPECT_EQ(on.cone_share, 0.0);
}

// Share of pixels whose displayed channels differ by more than `tolerance`.
double share_differing(const fx::Image& a, const fx::Image& b, float tolerance) {
  size_t differ = 0;
  for (size_t p = 0; p < a.rgba.size(); p += 4) {
    bool d = false;
    for (size_t c = 0; c < 3; ++c) d = d || std::abs(a.rgba[p + c] - b.rgba[p + c]) > tolerance;
    differ += d;
  }
  return double(differ) / double(a.rgba.size() / 4);
}

// The viewer's progressive path marches the cones once per restart over the whole picture: its
// first sample is the CLI's one-tile render with the pre-pass, pixel for pixel, and not the
// render without it (a march from another start stops at another point within the threshold).
TEST(ConePrepass, TheProgressivePathStartsFromTheSameCones) {
  constexpr int kW = 128, kH = 72;
  fx::test::gl_context();
  fx::Renderer renderer;
  auto progressive = [&](const fx::Graph& graph) {
    renderer.set_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::GlslBaked, false}));
    renderer.begin_accumulation(kW, kH);
    renderer.add_sample();
    return fx::test::resolve_progressive(renderer, kW, kH);
  };
  fx::Graph graph = scene("bulb_closeup");  // most pixels hit: the start moves their detail
  const fx::Image with_cone = progressive(graph);
  fx::RenderSettings one_tile = small(true);
  one_tile.tile_size = 256;  // the cones' blocks line up with the progressive picture's
  one_tile.samples = 1;
  const fx::Image cli = renderer.render(one_tile);
  EXPECT_LT(share_differing(with_cone, cli, 2.0f / 255.0f), 0.001);
  graph.find(graph.output)->params["cone_prepass"] = std::string("off");
  const fx::Image without = progressive(graph);
  EXPECT_GT(share_differing(with_cone, without, 2.0f / 255.0f), 0.01) << "the pre-pass ran";
  // A camera move (the viewer sets the uniform and restarts): the cones are marched again from
  // the new eye, after a tiled render drew its own cones in between.
  graph.find(graph.output)->params["cone_prepass"] = std::string("on");
  (void)progressive(graph);
  const fx::Image before_move = fx::test::resolve_progressive(renderer, kW, kH);
  ASSERT_TRUE(renderer.set_param("u_render_camera_position", {2.0, 1.5, -3.5}));
  const fx::Image moved_cli = renderer.render(one_tile);
  renderer.begin_accumulation(kW, kH);
  renderer.add_sample();
  const fx::Image moved = fx::test::resolve_progressive(renderer, kW, kH);
  EXPECT_GT(share_differing(moved, before_move, 2.0f / 255.0f), 0.05) << "the camera moved";
  EXPECT_LT(share_differing(moved, moved_cli, 2.0f / 255.0f), 0.001);
}

TEST(RenderStats, CountBoundStopsAndShadowSteps) {
  fx::test::gl_context();
  fx::Renderer renderer;
  // The bulb with its automatic bound: every miss is stopped by it (most never take a step).
  const fx::RenderStats bulb = stats_of(renderer, scene("bulb_glow_fog"), false);
  EXPECT_GT(bulb.hit_share, 0.05);
  EXPECT_LT(bulb.hit_share, 0.5);
  EXPECT_GT(bulb.bound_share, 0.99);
  EXPECT_GT(bulb.camera_steps, 1.0);
  EXPECT_GT(bulb.shadow_steps, 0.1);  // hard shadow rays from every hit
  // The same scene unbounded: misses march to max_distance, more steps, none stopped by a bound.
  fx::Graph unbounded = scene("bulb_glow_fog");
  unbounded.find(unbounded.output)->params["bound_radius"] = -1.0;
  const fx::RenderStats open = stats_of(renderer, unbounded, false);
  EXPECT_EQ(open.bound_share, 0.0);
  EXPECT_GT(open.camera_steps, 2.0 * bulb.camera_steps);
  // No shadow rays without shadows.
  fx::Graph unshadowed = scene("bulb_glow_fog");
  for (fx::Node& node : unshadowed.nodes)
    if (node.type == "phong") node.params["shadows"] = std::string("none");
  EXPECT_EQ(stats_of(renderer, unshadowed, false).shadow_steps, 0.0);
}

}  // namespace
