// SPDX-License-Identifier: MIT
// The march settings of the render node (issue 6): each technique is a param, so it must be
// switchable without a recompile, and each must keep the picture: the bounding sphere and
// over-relaxation keep the hit mask, the two normal estimates agree, the debug views show what
// they say. Timings are in bench/bench_raymarch.cpp and docs/PERFORMANCE.md, not here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "render_test_support.h"

namespace {

namespace fs = std::filesystem;

constexpr int kW = 96, kH = 54;

struct Scene {
  fx::Graph graph;
  fx::GeneratedShader shader;
  std::string uniform(const std::string& param) const {
    const fx::ParamSlot* slot = shader.find_param(graph.output, param);
    EXPECT_NE(slot, nullptr) << param;
    return slot ? slot->uniform : std::string();
  }
};

Scene bench_scene(const std::string& name) {
  Scene s;
  s.graph =
      fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "graphs" / "bench" / (name + ".json"), fx::test::builtin_library());
  s.shader = fx::generate_shader(s.graph, fx::test::builtin_library(), {fx::Target::Glsl, false});
  return s;
}

fx::Image draw(fx::Renderer& r) {
  fx::RenderSettings settings;
  settings.width = kW;
  settings.height = kH;
  settings.samples = 1;
  return r.render(settings);
}

// Fraction of pixels whose red channels agree on > 0.5 (the hit mask of debug = hit).
double mask_agreement(const fx::Image& a, const fx::Image& b) {
  int agree = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) agree += (a.pixel(x, y)[0] > 0.5f) == (b.pixel(x, y)[0] > 0.5f);
  return double(agree) / double(kW * kH);
}

double hit_fraction(const fx::Image& a) {
  int hits = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) hits += a.pixel(x, y)[0] > 0.5f;
  return double(hits) / double(kW * kH);
}

double mean_abs_diff(const fx::Image& a, const fx::Image& b) {
  double sum = 0.0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int k = 0; k < 3; ++k) sum += std::fabs(a.pixel(x, y)[k] - b.pixel(x, y)[k]);
  return sum / double(3 * kW * kH);
}

TEST(MarchSettings, DefaultsArePlainMarchAndNoParamChangeRecompiles) {
  const Scene s = bench_scene("mandelbulb");
  const fx::ParamSlot* relax = s.shader.find_param(s.graph.output, "relaxation");
  ASSERT_NE(relax, nullptr);
  EXPECT_EQ(relax->value, std::vector<double>{1.0});  // off unless a graph asks for it
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(s.shader);
  const size_t programs = r.cached_programs();
  for (const char* p : {"relaxation", "bound_radius", "normals", "threshold", "debug"}) {
    ASSERT_TRUE(r.set_param(s.uniform(p), {1.0})) << p;
  }
  draw(r);
  EXPECT_EQ(r.cached_programs(), programs);
}

TEST(MarchSettings, BoundingSphereKeepsTheHitMask) {
  for (const char* name : {"mandelbulb", "mandelbox", "quaternion_julia"}) {
    SCOPED_TRACE(name);
    const Scene s = bench_scene(name);
    fx::test::gl_context();
    fx::Renderer r;
    r.set_shader(s.shader);
    ASSERT_TRUE(r.set_param(s.uniform("debug"), {3.0}));  // hit mask
    const fx::Image bounded = draw(r);
    ASSERT_TRUE(r.set_param(s.uniform("bound_radius"), {-1.0}));  // off
    const fx::Image unbounded = draw(r);
    EXPECT_GT(hit_fraction(unbounded), 0.1);
    EXPECT_GE(mask_agreement(bounded, unbounded), 0.99);
  }
}

TEST(MarchSettings, ABoundAwayFromTheSceneMissesEverything) {
  const Scene s = bench_scene("mandelbulb");
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(s.shader);
  ASSERT_TRUE(r.set_param(s.uniform("debug"), {3.0}));
  ASSERT_TRUE(r.set_param(s.uniform("bound_center"), {0.0, 30.0, 0.0}));
  EXPECT_EQ(hit_fraction(draw(r)), 0.0);
}

TEST(MarchSettings, OverRelaxationKeepsTheHitMask) {
  const Scene s = bench_scene("quaternion_julia");
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(s.shader);
  ASSERT_TRUE(r.set_param(s.uniform("debug"), {3.0}));
  ASSERT_TRUE(r.set_param(s.uniform("relaxation"), {1.0}));
  const fx::Image plain = draw(r);
  ASSERT_TRUE(r.set_param(s.uniform("relaxation"), {1.5}));
  const fx::Image relaxed = draw(r);
  EXPECT_GT(hit_fraction(plain), 0.1);
  EXPECT_GE(mask_agreement(plain, relaxed), 0.99);
}

TEST(MarchSettings, CentralAndTetrahedralNormalsAgreeOnASphere) {
  const std::string json = R"({"format": "fxplorer-graph", "version": 1, "title": "normals", "output": "render",
    "nodes": [{"id": "ball", "type": "sphere", "params": {"radius": 1.0}},
              {"id": "render", "type": "render", "params": {"gamma": 1.0, "debug": "normals",
                 "camera_position": [0.0, 0.0, -3.0], "threshold": "absolute", "epsilon": 0.001}}],
    "links": [{"from": "ball.out", "to": "render.scene"}]})";
  const fx::GeneratedShader shader = fx::test::shader_for_graph(json);
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(shader);
  const fx::Image tetra = draw(r);
  ASSERT_TRUE(r.set_param(shader.find_param("render", "normals")->uniform, {1.0}));
  const fx::Image central = draw(r);
  // The sphere's centre faces the camera: n = (0, 0, -1), shown as 0.5 + 0.5 n.
  const float* c = tetra.pixel(kW / 2, kH / 2);
  EXPECT_NEAR(c[0], 0.5f, 0.02f);
  EXPECT_NEAR(c[1], 0.5f, 0.02f);
  EXPECT_NEAR(c[2], 0.0f, 0.02f);
  EXPECT_LT(mean_abs_diff(tetra, central), 0.002);
}

TEST(MarchSettings, StepViewIsAHeatMapOfTheMarch) {
  const Scene s = bench_scene("mandelbulb");
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(s.shader);
  ASSERT_TRUE(r.set_param(s.uniform("debug"), {1.0}));
  const fx::Image bounded = draw(r);
  ASSERT_TRUE(r.set_param(s.uniform("bound_radius"), {-1.0}));  // off
  const fx::Image unbounded = draw(r);
  // A corner ray misses the bounding sphere: no steps, black. Unbounded it marches a few steps.
  const float* corner_b = bounded.pixel(0, 0);
  const float* corner_u = unbounded.pixel(0, 0);
  EXPECT_EQ(corner_b[0] + corner_b[1] + corner_b[2], 0.0f);
  EXPECT_GT(corner_u[0] + corner_u[1] + corner_u[2], 0.0f);
  // The centre hits the bulb after some steps: not black.
  const float* centre = bounded.pixel(kW / 2, kH / 2);
  EXPECT_GT(centre[0] + centre[1] + centre[2], 0.0f);
}

// ---- Automatic scene bounds (issue 12): bound_radius 0 clips the march to the sphere the scene's
// nodes declare (engine/src/core/codegen/bounds.cpp), -1 turns it off.

fx::Graph graph_from_json(const std::string& json) {
  return fx::parse_graph(json, "bounds.json", fx::test::builtin_library());
}

// A scene's hit mask (or step map) with the automatic bound and with none.
struct BoundPair {
  fx::Image automatic, off;
};

BoundPair render_bound_pair(fx::Graph graph, double debug) {
  // The debug view as a constant (glsl-live, as the viewer draws it): the shader holds that view
  // and not the shading, lens or path integrator it skips, so it compiles and draws quickly.
  graph.find(graph.output)->params["debug"] = std::string(debug == 3.0 ? "hit" : "steps");
  fx::CodegenOptions options{fx::Target::GlslLive, false};
  options.fast_values = false;  // the bound radius a uniform, set below (its 0 is a fast value)
  const fx::GeneratedShader shader = fx::generate_shader(graph, fx::test::builtin_library(), options);
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(shader);
  const std::string bound = shader.find_param(graph.output, "bound_radius")->uniform;
  BoundPair out;
  out.automatic = draw(r);
  EXPECT_TRUE(r.set_param(bound, {-1.0}));
  out.off = draw(r);
  return out;
}

TEST(SceneBounds, AutomaticBoundKeepsTheHitMaskOfEveryScene) {
  std::vector<fs::path> files;
  for (const char* dir : {"bench/scenes", "graphs/seed"})
    for (const auto& e : fs::directory_iterator(fs::path(FX_SOURCE_DIR) / dir))
      if (e.path().extension() == ".json") files.push_back(e.path());
  ASSERT_GE(files.size(), 25u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const fx::Graph graph = fx::load_graph_file(file, fx::test::builtin_library());
    const BoundPair masks = render_bound_pair(graph, 3.0);
    EXPECT_GE(mask_agreement(masks.automatic, masks.off), 0.995);
  }
}

TEST(SceneBounds, CornerRaysMissTheBoundOfAFractalAndTakeNoSteps) {
  const fx::Graph graph =
      fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "bench/scenes/bulb_glow_fog.json", fx::test::builtin_library());
  const BoundPair steps = render_bound_pair(graph, 1.0);
  const float* a = steps.automatic.pixel(0, 0);
  const float* o = steps.off.pixel(0, 0);
  EXPECT_EQ(a[0] + a[1] + a[2], 0.0f);
  EXPECT_GT(o[0] + o[1] + o[2], 0.0f);
}

// The bound is computed in the shader from the params: moving a node with a slider (a uniform,
// no recompile) moves its bound with it, so the moved sphere is not clipped away.
TEST(SceneBounds, TheBoundFollowsAParamWithoutARecompile) {
  const fx::Graph graph = graph_from_json(R"({"format": "fxplorer-graph", "version": 1, "output": "render",
    "nodes": [{"id": "ball", "type": "sphere", "params": {"radius": 0.5}},
              {"id": "move", "type": "translate", "params": {"offset": [0.0, 0.0, 0.0]}},
              {"id": "render", "type": "render", "params": {"camera_position": [0.0, 0.0, -5.0], "debug": "hit"}}],
    "links": [{"from": "ball.out", "to": "move.in"}, {"from": "move.out", "to": "render.scene"}]})");
  const fx::GeneratedShader shader = fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Glsl, false});
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(shader);
  const size_t programs = r.cached_programs();
  const fx::Image centred = draw(r);
  EXPECT_GT(centred.pixel(kW / 2, kH / 2)[0], 0.5f);
  ASSERT_TRUE(r.set_param(shader.find_param("move", "offset")->uniform, {1.5, 0.0, 0.0}));
  const fx::Image moved = draw(r);
  EXPECT_LT(moved.pixel(kW / 2, kH / 2)[0], 0.5f);
  ASSERT_TRUE(r.set_param(shader.find_param("render", "bound_radius")->uniform, {-1.0}));
  const fx::Image moved_unbounded = draw(r);
  EXPECT_GT(hit_fraction(moved), 0.005);
  // Marching from the sphere's entry instead of the camera samples a grazing ray at other
  // points, so a silhouette pixel or two may differ; a stale bound would lose the whole ball.
  EXPECT_GE(mask_agreement(moved, moved_unbounded), 0.998);
  EXPECT_EQ(r.cached_programs(), programs);
}

// Both halves of a union far apart are inside its bound; a plane makes the scene unbounded.
TEST(SceneBounds, UnionsHoldBothSidesAndAPlaneIsUnbounded) {
  const std::string two_balls = R"({"format": "fxplorer-graph", "version": 1, "output": "render",
    "nodes": [{"id": "a", "type": "sphere", "params": {"radius": 0.4}},
              {"id": "b", "type": "sphere", "params": {"radius": 0.3}},
              {"id": "left", "type": "translate", "params": {"offset": [-1.6, 0.3, 0.0]}},
              {"id": "right", "type": "translate", "params": {"offset": [1.4, -0.2, 1.0]}},
              {"id": "both", "type": "union"},
              {"id": "render", "type": "render", "params": {"camera_position": [0.0, 0.0, -5.0]}}],
    "links": [{"from": "a.out", "to": "left.in"}, {"from": "b.out", "to": "right.in"},
              {"from": "left.out", "to": "both.a"}, {"from": "right.out", "to": "both.b"},
              {"from": "both.out", "to": "render.scene"}]})";
  fx::Graph graph = graph_from_json(two_balls);
  BoundPair masks = render_bound_pair(graph, 3.0);
  EXPECT_GT(hit_fraction(masks.off), 0.02);
  EXPECT_GE(mask_agreement(masks.automatic, masks.off), 0.998);
  // The corner ray misses the union's sphere: no steps.
  BoundPair steps = render_bound_pair(graph, 1.0);
  const float* corner = steps.automatic.pixel(0, 0);
  EXPECT_EQ(corner[0] + corner[1] + corner[2], 0.0f);

  graph.find("b")->type = "plane";
  graph.find("b")->params.clear();
  steps = render_bound_pair(graph, 1.0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(steps.automatic.pixel(x, y)[k], steps.off.pixel(x, y)[k]);
}

}  // namespace
