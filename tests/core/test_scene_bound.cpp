// SPDX-License-Identifier: MIT
// The host side of the probed bound (fx/scene_bound.h, issue 12), without GL: where a graph's
// bound comes from, how far a render's rays reach, and the shell arithmetic that makes the probe
// sound. The probe on the GPU is tested in tests/test_bound_probe.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "../code_node_scene.h"
#include "../test_support.h"
#include "fx/graph_io.h"
#include "fx/scene_bound.h"

namespace {

namespace fs = std::filesystem;

fx::Graph load(const std::string& relative) {
  return fx::load_graph_file(fs::path(FX_SOURCE_DIR) / relative, fx::test::builtin_library());
}

fx::Graph parse(const std::string& json) { return fx::parse_graph(json, "bound.json", fx::test::builtin_library()); }

// kCodeSphere without its "bound": a code node that declares none.
std::string unbounded_code_sphere() {
  return fx::test::replace(fx::test::kCodeSphere, R"x("bound": "vec4(0.0, 0.0, 0.0, $radius)",)x", "");
}

// Two sdf nodes a and b combined by `combiner`, rendered.
std::string combined(const std::string& a, const std::string& b, const std::string& combiner) {
  return R"({"format": "fxplorer-graph", "version": 1, "output": "render", "nodes": [)" + a + ", " + b +
         R"(, {"id": "both", "type": ")" + combiner + R"("},
    {"id": "render", "type": "render", "params": {"camera_position": [0, 0, -5]}}],
    "links": [{"from": "a.out", "to": "both.a"}, {"from": "b.out", "to": "both.b"},
              {"from": "both.out", "to": "render.scene"}]})";
}

TEST(SceneBoundSource, NodesWithoutBoundMetadataLeaveTheSceneUnbounded) {
  const fx::NodeLibrary& lib = fx::test::builtin_library();
  EXPECT_EQ(fx::scene_bound_source(load("bench/scenes/twisted_box.json"), lib), fx::SceneBoundSource::Unbounded);
  EXPECT_EQ(fx::scene_bound_source(load("bench/scenes/bulb_box_hybrid.json"), lib), fx::SceneBoundSource::Unbounded);
  EXPECT_EQ(fx::scene_bound_source(load("bench/scenes/bulb_glow_fog.json"), lib), fx::SceneBoundSource::Automatic);
  EXPECT_EQ(fx::scene_bound_source(load("bench/scenes/box_inside.json"), lib), fx::SceneBoundSource::Automatic);
  EXPECT_EQ(fx::scene_bound_source(parse(fx::test::scene(fx::test::kCodeSphere)), lib),
            fx::SceneBoundSource::Automatic);
  EXPECT_EQ(fx::scene_bound_source(parse(fx::test::scene(unbounded_code_sphere())), lib),
            fx::SceneBoundSource::Unbounded);
  // Groups are flattened first: the from-folds Mandelbox is a group of fold steps, whose chain
  // (box fold, sphere fold, scale and offset) declares the Mandelbox node's sphere.
  EXPECT_EQ(fx::scene_bound_source(load("graphs/composed/mandelbox-from-folds.json"), lib),
            fx::SceneBoundSource::Automatic);
}

TEST(SceneBoundSource, AnIntersectionNeedsOneBoundedSideAUnionBoth) {
  const fx::NodeLibrary& lib = fx::test::builtin_library();
  const std::string plane = R"({"id": "a", "type": "plane"})";
  const std::string ball = R"({"id": "b", "type": "sphere", "params": {"radius": 1.0}})";
  EXPECT_EQ(fx::scene_bound_source(parse(combined(plane, ball, "intersection")), lib), fx::SceneBoundSource::Automatic);
  EXPECT_EQ(fx::scene_bound_source(parse(combined(plane, ball, "union")), lib), fx::SceneBoundSource::Unbounded);
  EXPECT_EQ(fx::scene_bound_source(parse(combined(plane, ball, "smooth_union")), lib), fx::SceneBoundSource::Unbounded);
}

// A chain far deeper than a call stack holds: the source is found in schedule order, not by
// recursion (a walk with a stack frame per node would not fit 200000 of them).
TEST(SceneBoundSource, ADeepChainIsWalkedWithoutRecursion) {
  std::vector<std::string> ids;
  for (int k = 0; k < 200000; ++k) ids.push_back("t" + std::to_string(k));
  fx::Graph g = fx::test::translate_chain("plane", ids);
  EXPECT_EQ(fx::scene_bound_source(g, fx::test::builtin_library()), fx::SceneBoundSource::Unbounded);
  g.nodes[0].type = "sphere";
  EXPECT_EQ(fx::scene_bound_source(g, fx::test::builtin_library()), fx::SceneBoundSource::Automatic);
}

TEST(SceneBoundSource, TheRenderNodesOwnRadiusWins) {
  const fx::NodeLibrary& lib = fx::test::builtin_library();
  fx::Graph g = load("bench/scenes/twisted_box.json");
  g.find(g.output)->params["bound_radius"] = 6.0;
  EXPECT_EQ(fx::scene_bound_source(g, lib), fx::SceneBoundSource::Explicit);
  g.find(g.output)->params["bound_radius"] = -1.0;
  EXPECT_EQ(fx::scene_bound_source(g, lib), fx::SceneBoundSource::Off);
  fx::set_scene_bound(g, 4.5);
  EXPECT_EQ(fx::scene_bound_source(g, lib), fx::SceneBoundSource::Explicit);
  EXPECT_EQ(std::get<double>(g.find(g.output)->params.at("bound_radius")), 4.5);
}

TEST(ProbeReach, TheCameraPlusMaxDistanceOverTheCamerasKeys) {
  const fx::NodeLibrary& lib = fx::test::builtin_library();
  fx::Graph g = load("bench/scenes/twisted_box.json");  // camera (5, 3.5, -6.5), max_distance 50
  EXPECT_NEAR(*fx::probe_reach(g, lib), std::sqrt(25.0 + 12.25 + 42.25) + 50.0, 1e-9);
  // An animated camera: each component's largest magnitude over the keys.
  fx::Animation animation;
  animation.tracks.push_back(
      {"render",
       "camera_position",
       {{0.0, std::vector<double>{1.0, -8.0, 0.0}}, {2.0, std::vector<double>{-9.0, 2.0, 3.0}}}});
  animation.tracks.push_back({"render", "max_distance", {{0.0, 20.0}, {1.0, 60.0}}});
  g.animation = animation;
  EXPECT_NEAR(*fx::probe_reach(g, lib), std::sqrt(81.0 + 64.0 + 9.0) + 60.0, 1e-9);
  // An animated scene node: a bound probed at one time holds for no other.
  g.animation->tracks.push_back({"twist", "angle", {{0.0, 10.0}, {1.0, 40.0}}});
  std::string why;
  EXPECT_FALSE(fx::probe_reach(g, lib, &why));
  EXPECT_NE(why.find("twist"), std::string::npos) << why;
}

TEST(ProbeReach, RefusesAFieldThatReadsTheTimeAndAReachOnALink) {
  const fx::NodeLibrary& lib = fx::test::builtin_library();
  const std::string timed = R"({"format": "fxplorer-graph", "version": 1, "output": "render", "nodes": [
    {"id": "clock", "type": "time", "params": {"speed": 0.1, "offset": 1.0}},
    {"id": "ball", "type": "code", "params": {}, "code": {"output": "sdf", "doc": "A ball.", "params": [],
      "body": "return Sdf(length(p) - 1.0, fx_trap_update(fx_trap_init(), p));\n"}},
    {"id": "move", "type": "scale"},
    {"id": "render", "type": "render", "params": {"camera_position": [0, 0, -5]}}],
    "links": [{"from": "ball.out", "to": "move.in"}, {"from": "clock.out", "to": "move.factor"},
              {"from": "move.out", "to": "render.scene"}]})";
  std::string why;
  EXPECT_FALSE(fx::probe_reach(parse(timed), lib, &why));
  EXPECT_NE(why.find("clock reads the time"), std::string::npos) << why;
  // The time driving max_distance instead: the scene is still, but how far the rays reach is not known.
  const std::string orbit = R"({"format": "fxplorer-graph", "version": 1, "output": "render", "nodes": [
    {"id": "clock", "type": "time"}, {"id": "ball", "type": "sphere"},
    {"id": "render", "type": "render", "params": {"camera_position": [0, 0, -5]}}],
    "links": [{"from": "ball.out", "to": "render.scene"}, {"from": "clock.out", "to": "render.max_distance"}]})";
  EXPECT_FALSE(fx::probe_reach(parse(orbit), lib, &why));
  EXPECT_NE(why.find("driven by a link"), std::string::npos) << why;
}

TEST(ProbeShell, EveryDirectionIsWithinTheCoveringAngleOfASample) {
  const fx::ProbeShell shell = fx::probe_shell(2.0);
  ASSERT_EQ(shell.points.size(), 6u * 26u * 26u);
  for (const auto& p : shell.points) EXPECT_NEAR(std::hypot(p[0], p[1], p[2]), 2.0, 1e-12);
  EXPECT_GT(shell.covering_angle, 0.03);
  EXPECT_LT(shell.covering_angle, 0.06);
  std::mt19937 rng(12);
  std::normal_distribution<double> normal;
  double worst = 0.0;
  for (int i = 0; i < 4000; ++i) {
    double u[3] = {normal(rng), normal(rng), normal(rng)};
    const double l = std::hypot(u[0], u[1], u[2]);
    double best = -1.0;
    for (const auto& p : shell.points) best = std::max(best, (u[0] * p[0] + u[1] * p[1] + u[2] * p[2]) / (2.0 * l));
    worst = std::max(worst, std::acos(std::min(best, 1.0)));
  }
  EXPECT_LE(worst, shell.covering_angle);
  EXPECT_GT(worst, 0.6 * shell.covering_angle);  // the angle is not a loose over-estimate either
}

TEST(ShellInnerRadius, AnExactSphereComesBackJustAboveItsRadius) {
  const double r = 1.3;
  for (double radius : {60.0, 8.0, 2.0}) {
    SCOPED_TRACE(radius);
    const fx::ProbeShell shell = fx::probe_shell(radius);
    std::vector<float> d;
    for (const auto& p : shell.points) d.push_back(float(std::hypot(p[0], p[1], p[2]) - r));
    const std::optional<double> inner = fx::shell_inner_radius(radius, shell.covering_angle, d);
    ASSERT_TRUE(inner);
    EXPECT_GE(*inner, r);
    // The chord margin, about radius^2 theta^2 / (2 (radius - r)), and 1e-4 of the radius.
    const double theta = shell.covering_angle;
    EXPECT_LE(*inner, r + radius * radius * theta * theta / (radius - r) + 2e-4 * radius);
  }
}

TEST(ShellInnerRadius, RefusesFieldsThatProveNothing) {
  const fx::ProbeShell shell = fx::probe_shell(10.0);
  std::vector<float> d(shell.points.size(), 5.0f);
  EXPECT_TRUE(fx::shell_inner_radius(10.0, shell.covering_angle, d));
  d[7] = 0.0f;  // on the surface (a plane through the shell)
  EXPECT_FALSE(fx::shell_inner_radius(10.0, shell.covering_angle, d));
  d[7] = std::nanf("");
  EXPECT_FALSE(fx::shell_inner_radius(10.0, shell.covering_angle, d));
  d[7] = INFINITY;
  EXPECT_FALSE(fx::shell_inner_radius(10.0, shell.covering_angle, d));
  d[7] = 0.1f;  // a ball too small to reach the next sample: a gap the samples do not cover
  EXPECT_FALSE(fx::shell_inner_radius(10.0, shell.covering_angle, d));
  EXPECT_FALSE(fx::shell_inner_radius(10.0, shell.covering_angle, {}));
}

}  // namespace
