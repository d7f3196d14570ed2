// SPDX-License-Identifier: MIT
// Shadow rays that run out of march steps (core/pathtrace.glsl, fx_shadow_exhausted): the path
// integrator's lights and the volumetric fog count them as blocked, the direct integrator keeps
// the seed's lit. A roof blocks all light here, and a shadow ray of one step cannot finish (it
// ends a bias off the floor, or on the roof before testing it): the floor and the fog must be
// dark. Before, light leaked into every closed cavity whose shadow rays crept along a fractal's
// walls until their steps ran out (speckles, and fog shafts inside a Mandelbox).
#include <gtest/gtest.h>

#include <string>

#include "render_test_support.h"

namespace {

// A floor at y = 0 under a roof at y = 2, seen from between them straight down; `light` lights
// it from above the roof. Linear output (gamma 1, no tone map), no ambient, no bounces.
std::string roofed_floor(const std::string& light, const std::string& integrator) {
  return R"({"format": "fxplorer-graph", "version": 1, "title": "roof", "output": "render", "nodes": [
    {"id": "floor", "type": "plane", "params": {"normal": [0.0, 1.0, 0.0], "height": 0.0}},
    {"id": "roof", "type": "plane", "params": {"normal": [0.0, -1.0, 0.0], "height": -2.0}},
    {"id": "both", "type": "union"},
    {"id": "albedo", "type": "solid_color", "params": {"color": [0.5, 0.5, 0.5]}},
    {"id": "lamp", )" +
         light + R"(},
    {"id": "render", "type": "render", "params": {"gamma": 1.0, "tonemap": "none", "exposure": 1.0,
     "camera_position": [0.0, 1.0, -0.001], "camera_target": [0.0, 0.0, 0.0], "fov": 10.0,
     "bounces": 0, "specular": 0.0, "max_distance": 100.0, "integrator": ")" +
         integrator + R"("}}],
    "links": [{"from": "floor.out", "to": "both.a"}, {"from": "roof.out", "to": "both.b"},
              {"from": "both.out", "to": "render.scene"}, {"from": "albedo.out", "to": "render.color"},
              {"from": "lamp.out", "to": "render.light"}]})";
}

double mean_red(const std::string& json) {
  const fx::Image image = fx::test::render_shader(fx::test::shader_for_graph(json), 8, 8, 4);
  return fx::test::red_sum(image, 0, 0, 8, 8) / 64.0;
}

const std::string kSun = R"("type": "directional_light", "params": {"direction": [0.0, 1.0, 0.0], "intensity": 1.0,
     "ambient": 0.0, "specular": 0.0, "shadows": "hard", "shadow_strength": 1.0, "shadow_steps": 1})";
const std::string kLamp = R"("type": "sphere_light", "params": {"position": [0.0, 6.0, 0.0], "radius": 1.0,
     "intensity": 20.0, "specular": 0.0, "shadows": "soft", "shadow_strength": 1.0, "shadow_steps": 1})";

TEST(RenderPathtraceShadows, ARayOutOfStepsUnderTheRoofIsInShadow) {
  EXPECT_LT(mean_red(roofed_floor(kSun, "path")), 1e-4);
  EXPECT_LT(mean_red(roofed_floor(kLamp, "path")), 1e-4);
  // The direct integrator keeps the seed's hard shadow, lit when out of steps (golden images):
  // the floor shows its Lambert term, albedo times the sun.
  EXPECT_NEAR(mean_red(roofed_floor(kSun, "direct")), 0.5, 0.01);
}

// The fog below the roof: every sample's shadow ray to the sun above lands on the roof at its one
// step (a plane's distance is exact) and ends before testing it. Lit fog would gather I (1 - exp(-sigma D)) = 0.8 (1 -
// e^-1); in shadow only the ambient (0).
TEST(RenderPathtraceShadows, FogUnderTheRoofOutOfStepsIsInShadow) {
  const std::string json = R"({"format": "fxplorer-graph", "version": 1, "title": "fog", "output": "render", "nodes": [
    {"id": "roof", "type": "plane", "params": {"normal": [0.0, -1.0, 0.0], "height": -1.0}},
    {"id": "fog", "type": "volumetric_fog", "params": {"density": 0.2, "direction": [0.0, 1.0, 0.0],
     "intensity": 0.8, "ambient": [0.0, 0.0, 0.0], "anisotropy": 0.0, "distance": 5.0, "steps": 8,
     "shadow_steps": 1}},
    {"id": "render", "type": "render", "params": {"gamma": 1.0, "tonemap": "none", "exposure": 1.0,
     "camera_position": [0.0, 0.0, 0.0], "camera_target": [0.0, 0.0, 1.0], "fov": 10.0, "max_distance": 8.0}}],
    "links": [{"from": "roof.out", "to": "render.scene"}, {"from": "fog.out", "to": "render.effect"}]})";
  EXPECT_LT(mean_red(json), 1e-3);
}

}  // namespace
