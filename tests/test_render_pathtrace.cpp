// SPDX-License-Identifier: MIT
// Physics checks of the render node's thin lens and path integrator (nodes/core/pathtrace.glsl)
// against closed forms: the circle of confusion of a thin lens, furnaces whose radiance is a
// geometric series, the irradiance under a sphere light, and the Monte Carlo error falling with
// the sample count. Small pictures, gamma 1, no tone map: a pixel's value is linear radiance.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render_test_support.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string graph(const std::string& nodes, const std::string& links, const std::string& render_params) {
  return R"({"format": "fxplorer-graph", "version": 1, "title": "pathtrace", "output": "render", "nodes": [)" + nodes +
         R"(, {"id": "render", "type": "render", "params": {"gamma": 1.0, "tonemap": "none", "exposure": 1.0, )" +
         render_params + R"(}}], "links": [)" + links + "]}";
}

fx::Image render(const std::string& json, int w, int h, int samples) {
  return fx::test::render_shader(fx::test::shader_for_graph(json), w, h, samples);
}

double mean_red(const fx::Image& image, int x0, int y0, int x1, int y1) {
  return fx::test::red_sum(image, x0, y0, x1, y1) / ((x1 - x0) * (y1 - y0));
}

// ---- depth of field

// A thin white card (a box 0.01 deep: a thick one's side face would show through the lens, from
// the part of it left of the edge) facing the camera at depth `depth`, its left edge on the
// image's vertical centre line, over black: the edge's blur is the lens's.
std::string edge_graph(double depth, const std::string& lens) {
  const std::string box = R"({"id": "box", "type": "box", "params": {"size": [5.0, 5.0, 0.005]}},
    {"id": "move", "type": "translate", "params": {"offset": [5.0, 0.0, )" +
                          std::to_string(depth - 5.0 + 0.005) + R"(]}},
    {"id": "white", "type": "solid_color", "params": {"color": [1.0, 1.0, 1.0]}})";
  return graph(box, R"({"from": "box.out", "to": "move.in"}, {"from": "move.out", "to": "render.scene"},
                       {"from": "white.out", "to": "render.color"})",
               R"("camera_position": [0.0, 0.0, -5.0], "camera_target": [0.0, 0.0, 0.0], "fov": 40.0,
                  "threshold": "absolute", "epsilon": 0.0001, "max_steps": 256)" +
                   lens);
}

// The integral of |profile - ideal step| across the edge, in pixels, averaged over the rows:
// for an edge blurred by a kernel it is the kernel's mean |x| across the edge.
double edge_spread(const fx::Image& image) {
  double total = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double ideal = x >= image.width / 2 ? 1.0 : 0.0;
      total += std::abs(image.pixel(x, y)[0] - ideal);
    }
  return total / image.height;
}

TEST(RenderPathtrace, ApertureZeroIsThePinholePicture) {
  const std::string pinhole = edge_graph(3.0, "");
  const std::string closed = edge_graph(3.0, R"(, "aperture": 0.0, "focus_distance": 9.0, "blades": 6)");
  const fx::Image a = render(pinhole, 48, 32, 4), b = render(closed, 48, 32, 4);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  for (size_t i = 0; i < a.rgba.size(); ++i) ASSERT_EQ(a.rgba[i], b.rgba[i]) << "at float " << i;
}

TEST(RenderPathtrace, ThinLensBlursByTheCircleOfConfusion) {
  constexpr int kW = 96, kH = 64, kSamples = 48;
  constexpr double kAperture = 1.0, kFocus = 5.0, kNear = 3.0;
  const std::string lens = R"(, "aperture": 1.0, "focus_distance": 5.0)";
  // In focus: only the pixel's own box filter (a one-pixel ramp: 1/4 px).
  const double sharp = edge_spread(render(edge_graph(kFocus, lens), kW, kH, kSamples));
  EXPECT_LT(sharp, 0.45);
  // In front of the focus: the lens point u sends the ray through the plane in focus, so a point
  // at depth D is seen spread over a disc of radius (A/2)|D - F|/D on that plane; in pixels
  // (F away the image's half height is F / focal) the radius is that * focal / F * H / 2. An edge
  // blurred by a uniform disc of radius R has mean |x| = 4R / (3 pi).
  const double focal = 1.0 / std::tan(20.0 * kPi / 180.0);
  const double radius_px = 0.5 * kAperture * std::abs(kNear - kFocus) / kNear * focal / kFocus * kH / 2.0;
  const double predicted = 4.0 * radius_px / (3.0 * kPi);
  const double blurred = edge_spread(render(edge_graph(kNear, lens), kW, kH, kSamples));
  EXPECT_NEAR(blurred, predicted, 0.08 * predicted) << "CoC radius " << radius_px << " px";
  // Autofocus: the centre ray hits the card at its edge, kNear away, so the card is sharp again.
  const double refocused = edge_spread(
      render(edge_graph(kNear, R"(, "aperture": 1.0, "focus_distance": 5.0, "autofocus": true)"), kW, kH, kSamples));
  EXPECT_LT(refocused, 0.45);
  // A hexagonal aperture inscribed in the same circle has less area: less blur, still blurred.
  const double hexagon = edge_spread(
      render(edge_graph(kNear, R"(, "aperture": 1.0, "focus_distance": 5.0, "blades": 6)"), kW, kH, kSamples));
  EXPECT_LT(hexagon, blurred);
  EXPECT_GT(hexagon, 0.8 * blurred);
}

// ---- path integrator

// Inside a hollow sphere of albedo a whose wall emits e, with no other light: a path gathers e
// at each of its 1 + N vertices, weighted by a^k after k bounces: L = e (1 - a^(N+1)) / (1 - a).
std::string cavity_graph(double albedo, double emission, int bounces) {
  const auto grey = [](double v) {
    const std::string s = std::to_string(v);
    return "[" + s + ", " + s + ", " + s + "]";
  };
  return graph(R"({"id": "outer", "type": "sphere", "params": {"radius": 10.0}},
      {"id": "inner", "type": "sphere", "params": {"radius": 2.0}},
      {"id": "hollow", "type": "subtraction"},
      {"id": "albedo", "type": "solid_color", "params": {"color": )" +
                   grey(albedo) + R"(}},
      {"id": "glow", "type": "solid_color", "params": {"color": )" +
                   grey(emission) + R"(}})",
               R"({"from": "outer.out", "to": "hollow.a"}, {"from": "inner.out", "to": "hollow.b"},
                  {"from": "hollow.out", "to": "render.scene"}, {"from": "albedo.out", "to": "render.color"},
                  {"from": "glow.out", "to": "render.emission"})",
               R"("camera_position": [0.0, 0.0, -0.5], "camera_target": [0.0, 0.0, 1.0], "fov": 60.0,
                  "threshold": "absolute", "epsilon": 0.0001, "max_steps": 400, "integrator": "path",
                  "specular": 0.0, "firefly_clamp": 0.0, "bounces": )" +
                   std::to_string(bounces));
}

TEST(RenderPathtrace, ClosedFurnaceIsAGeometricSeries) {
  constexpr double kAlbedo = 0.7, kEmission = 0.2;
  for (int bounces : {0, 1, 3, 8}) {
    const double expected = kEmission * (1.0 - std::pow(kAlbedo, bounces + 1)) / (1.0 - kAlbedo);
    const fx::Image image = render(cavity_graph(kAlbedo, kEmission, bounces), 24, 16, 64);
    EXPECT_NEAR(mean_red(image, 0, 0, 24, 16), expected, 0.01 * expected + 0.002) << bounces << " bounces";
  }
}

// A diffuse sphere under a uniform sky of radiance 1, no light: every bounce off a convex body
// escapes to the sky, so the sphere's radiance is its albedo a, whatever N >= 1.
TEST(RenderPathtrace, WhiteFurnaceSphereShowsItsAlbedo) {
  const std::string json = graph(R"({"id": "ball", "type": "sphere", "params": {"radius": 1.0}},
      {"id": "albedo", "type": "solid_color", "params": {"color": [0.6, 0.6, 0.6]}},
      {"id": "sky", "type": "background_solid", "params": {"color": [1.0, 1.0, 1.0]}})",
                                 R"({"from": "ball.out", "to": "render.scene"},
                                    {"from": "albedo.out", "to": "render.color"},
                                    {"from": "sky.out", "to": "render.background"})",
                                 R"("camera_position": [0.0, 0.0, -3.0], "fov": 40.0, "integrator": "path",
                                    "specular": 0.0, "bounces": 3)");
  const fx::Image image = render(json, 32, 32, 16);
  EXPECT_NEAR(mean_red(image, 12, 12, 20, 20), 0.6, 0.01);
  EXPECT_NEAR(mean_red(image, 0, 0, 3, 3), 1.0, 1e-4);  // the sky itself
}

// A white Lambert plane below a sphere light of radius r, h above it, radiance Le, lit only by
// it: right below the light the irradiance is pi Le (r / h)^2 (the sphere's view factor), so
// the radiance is a Le (r / h)^2.
TEST(RenderPathtrace, SphereLightIrradianceIsItsViewFactor) {
  constexpr double kRadius = 0.5, kHeight = 2.0, kRadiance = 8.0, kAlbedo = 0.5;
  const std::string json =
      graph(R"({"id": "floor", "type": "plane", "params": {"normal": [0.0, 1.0, 0.0], "height": 0.0}},
      {"id": "albedo", "type": "solid_color", "params": {"color": [0.5, 0.5, 0.5]}},
      {"id": "lamp", "type": "sphere_light", "params": {"position": [0.0, 2.0, 0.0], "radius": 0.5,
       "color": [1.0, 1.0, 1.0], "intensity": 8.0}})",
            R"({"from": "floor.out", "to": "render.scene"},
                                    {"from": "albedo.out", "to": "render.color"},
                                    {"from": "lamp.out", "to": "render.light"})",
            R"("camera_position": [0.0, 1.0, -0.001], "camera_target": [0.0, 0.0, 0.0],
                                    "fov": 10.0, "integrator": "path", "specular": 0.0, "bounces": 0,
                                    "max_distance": 100.0)");
  const fx::Image image = render(json, 16, 16, 64);
  const double expected = kAlbedo * kRadiance * (kRadius / kHeight) * (kRadius / kHeight);
  EXPECT_NEAR(mean_red(image, 6, 6, 10, 10), expected, 0.02 * expected);
}

// With no bounces, no ambient and no highlight, the path integrator's estimate of a directional
// light is the direct integrator's Lambert term: the light's params keep their meaning.
TEST(RenderPathtrace, DirectionalLightMatchesTheDirectIntegrator) {
  const auto scene = [](const std::string& integrator) {
    return graph(R"({"id": "ball", "type": "sphere", "params": {"radius": 1.0}},
      {"id": "albedo", "type": "solid_color", "params": {"color": [0.9, 0.7, 0.5]}},
      {"id": "sun", "type": "directional_light", "params": {"direction": [0.3, 0.8, -0.5], "intensity": 0.9,
       "ambient": 0.0, "specular": 0.0, "shadows": "hard"}})",
                 R"({"from": "ball.out", "to": "render.scene"}, {"from": "albedo.out", "to": "render.color"},
                    {"from": "sun.out", "to": "render.light"})",
                 R"("camera_position": [0.0, 0.0, -3.0], "fov": 45.0, "bounces": 0, "specular": 0.0,
                    "integrator": ")" +
                     integrator + "\"");
  };
  const fx::Image direct = render(scene("direct"), 32, 32, 1), path = render(scene("path"), 32, 32, 1);
  double worst = 0.0;
  for (size_t i = 0; i < direct.rgba.size(); ++i)
    worst = std::max(worst, static_cast<double>(std::abs(direct.rgba[i] - path.rgba[i])));
  EXPECT_LT(worst, 2e-3);
}

// The Monte Carlo error against a many-sample reference falls like 1 / sqrt(samples): four
// times the samples, about half the RMS error.
TEST(RenderPathtrace, ErrorFallsWithTheSampleCount) {
  const std::string json = graph(R"({"id": "ball", "type": "sphere", "params": {"radius": 0.6}},
      {"id": "lift", "type": "translate", "params": {"offset": [0.0, 0.6, 0.0]}},
      {"id": "floor", "type": "plane", "params": {"normal": [0.0, 1.0, 0.0], "height": 0.0}},
      {"id": "both", "type": "union"},
      {"id": "albedo", "type": "solid_color", "params": {"color": [0.8, 0.8, 0.8]}},
      {"id": "sky", "type": "background_solid", "params": {"color": [0.3, 0.35, 0.4]}},
      {"id": "lamp", "type": "sphere_light", "params": {"position": [1.5, 3.0, -1.0], "radius": 0.8, "intensity": 4.0}})",
                                 R"({"from": "ball.out", "to": "lift.in"}, {"from": "lift.out", "to": "both.a"},
                                    {"from": "floor.out", "to": "both.b"}, {"from": "both.out", "to": "render.scene"},
                                    {"from": "albedo.out", "to": "render.color"},
                                    {"from": "sky.out", "to": "render.background"},
                                    {"from": "lamp.out", "to": "render.light"})",
                                 R"("camera_position": [0.0, 1.2, -3.0], "camera_target": [0.0, 0.4, 0.0], "fov": 50.0,
                                    "integrator": "path", "bounces": 2, "max_distance": 30.0)");
  constexpr int kW = 24, kH = 16;
  const fx::Image reference = render(json, kW, kH, 512);
  const auto rms = [&](int samples) {
    const fx::Image image = render(json, kW, kH, samples);
    double sum = 0.0;
    for (size_t i = 0; i < image.rgba.size(); i += 4) sum += std::pow(image.rgba[i] - reference.rgba[i], 2.0);
    return std::sqrt(sum / (kW * kH));
  };
  const double coarse = rms(8), fine = rms(32);
  EXPECT_GT(coarse, 0.0);
  EXPECT_LT(fine, 0.7 * coarse) << "8 samples: " << coarse << ", 32 samples: " << fine;
  EXPECT_GT(fine, 0.3 * coarse);  // and no faster than Monte Carlo can: the samples differ
}

// ---- volumetric fog

// Fog of density sigma out to distance D, lit by a sun of intensity I, isotropic (phase 1 after
// its 4 pi), nothing hit: each pixel gathers I (1 - exp(-sigma D)). With an opaque roof between
// the fog and the sun every shadow ray is blocked and only the (zero) ambient remains.
std::string fog_graph(bool roof) {
  const std::string scene =
      roof ? R"({"id": "scene", "type": "plane", "params": {"normal": [0.0, -1.0, 0.0], "height": -1.0}})"
           : R"({"id": "far", "type": "sphere", "params": {"radius": 0.5}},
      {"id": "scene", "type": "translate", "params": {"offset": [0.0, 0.0, -60.0]}})";
  const std::string links =
      roof ? R"({"from": "scene.out", "to": "render.scene"})"
           : R"({"from": "far.out", "to": "scene.in"}, {"from": "scene.out", "to": "render.scene"})";
  return graph(
      scene + R"(, {"id": "fog", "type": "volumetric_fog", "params": {"density": 0.2, "color": [1.0, 1.0, 1.0],
       "direction": [0.0, 1.0, 0.0], "light_color": [1.0, 1.0, 1.0], "intensity": 0.8, "ambient": [0.0, 0.0, 0.0],
       "anisotropy": 0.0, "distance": 5.0, "steps": 8}})",
      links + R"(, {"from": "fog.out", "to": "render.effect"})",
      R"("camera_position": [0.0, 0.0, 0.0], "camera_target": [0.0, 0.0, 1.0], "fov": 10.0, "max_distance": 8.0)");
}

TEST(RenderPathtrace, VolumetricFogScattersTheSunAndItsShadow) {
  const double expected = 0.8 * (1.0 - std::exp(-0.2 * 5.0));
  EXPECT_NEAR(mean_red(render(fog_graph(false), 16, 16, 2), 0, 0, 16, 16), expected, 0.01 * expected);
  EXPECT_LT(mean_red(render(fog_graph(true), 16, 16, 2), 0, 0, 16, 16), 1e-3);
}

}  // namespace
