// The march settings of the render node (issue 6): each technique is a param, so it must be
// switchable without a recompile, and each must keep the picture: the bounding sphere and
// over-relaxation keep the hit mask, the two normal estimates agree, the debug views show what
// they say. Timings are in bench/bench_raymarch.cpp and docs/PERFORMANCE.md, not here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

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
  s.graph = fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "graphs" / "bench" / (name + ".json"), fx::test::builtin_library());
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
    ASSERT_TRUE(r.set_param(s.uniform("bound_radius"), {0.0}));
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
  ASSERT_TRUE(r.set_param(s.uniform("bound_radius"), {0.0}));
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

}  // namespace
