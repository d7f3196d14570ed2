// SPDX-License-Identifier: MIT
// The Shadertoy export, run the way Shadertoy runs it (mainImage called per pixel with
// iResolution, iTime, iFrame, iMouse set by the host), must draw what the native renderer draws.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fx/animation.h"
#include "fx/graph_io.h"
#include "image_compare.h"
#include "render_test_support.h"

namespace {

// A tiny Shadertoy-style host on desktop GL 4.5: declares Shadertoy's inputs and calls
// mainImage once per pixel. It speaks the renderer's contract (fx_mode 0 samples, 1 resolves)
// so the same renderer can draw it; one sample per pixel, at the pixel centre, as Shadertoy does.
fx::GeneratedShader shadertoy_host(const std::string& body) {
  fx::GeneratedShader host;
  host.source = R"(#version 450 core
uniform vec3 iResolution;
uniform float iTime;
uniform int iFrame;
uniform vec4 iMouse;
uniform vec2 fx_resolution;
uniform vec2 fx_offset;
uniform int fx_mode;
uniform sampler2D fx_accum;
layout(location = 0) out vec4 fx_out;
#line 1
)" + body + R"(
void main() {
  if (fx_mode == 1) {
    vec4 sum = texelFetch(fx_accum, ivec2(gl_FragCoord.xy), 0);
    fx_out = vec4(sum.rgb / sum.a, 1.0);
    return;
  }
  vec4 colour;
  mainImage(colour, gl_FragCoord.xy + fx_offset);
  fx_out = vec4(colour.rgb, 1.0);
}
)";
  host.hash = std::hash<std::string>{}(host.source);
  return host;
}

// One sample per pixel at the pixel centre, as Shadertoy draws.
fx::RenderSettings one_sample(int width, int height) {
  fx::RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.samples = 1;
  return settings;
}

TEST(RenderShadertoy, ExportRunByAShadertoyHostMatchesTheNativeRender) {
  constexpr int kWidth = 128, kHeight = 72;
  const fx::Graph graph =
      fx::load_graph_file(std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json", fx::test::builtin_library());
  const fx::GeneratedShader native = fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Glsl, false});
  const fx::GeneratedShader exported =
      fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Shadertoy, true});
  ASSERT_NE(exported.source.find("mainImage"), std::string::npos);

  fx::test::gl_context();
  fx::Renderer renderer;
  fx::RenderSettings settings = one_sample(kWidth, kHeight);

  renderer.set_shader(native);
  const fx::Image expected = renderer.render(settings);

  renderer.set_shader(shadertoy_host(exported.source));
  ASSERT_TRUE(renderer.set_param("iResolution", {double(kWidth), double(kHeight), 1.0}));
  renderer.set_param("iTime", {0.0});
  renderer.set_param("iFrame", {0.0});
  renderer.set_param("iMouse", {0.0, 0.0, 0.0, 0.0});
  const fx::Image actual = renderer.render(settings);

  // Baked constants and uniforms may round differently in the driver; the picture must agree.
  EXPECT_TRUE(fx::test::images_similar(actual, expected, "shadertoy_vs_native", {0.005, 0.1, 0.005}));
}

// An animation exported to Shadertoy evaluates its tracks in GLSL from iTime; at any frame it
// must draw what the renderer draws with the host's evaluation of the same tracks.
TEST(RenderShadertoy, ExportedTracksAtITimeMatchTheHostsEvaluation) {
  constexpr int kWidth = 96, kHeight = 54;
  const fx::Graph graph = fx::load_graph_file(
      std::string(FX_SOURCE_DIR) + "/graphs/animations/mandelbulb-power-morph.json", fx::test::builtin_library());
  ASSERT_TRUE(graph.animation);
  const fx::GeneratedShader native = fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Glsl, true});
  const fx::GeneratedShader exported =
      fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Shadertoy, true});
  fx::test::gl_context();
  fx::Renderer renderer;
  fx::RenderSettings settings = one_sample(kWidth, kHeight);
  const auto host_frame = [&](double t) {
    renderer.set_shader(native);
    for (const fx::AnimationTrack& track : graph.animation->tracks) {
      const fx::ParamSlot* slot = native.find_param(track.node, track.param);
      EXPECT_NE(slot, nullptr) << track.node << "." << track.param << " stays a uniform when baked";
      if (slot) renderer.set_param(slot->uniform, fx::evaluate_track(track, slot->type, t));
    }
    settings.time = t;
    return renderer.render(settings);
  };
  const auto shadertoy_frame = [&](double t) {
    renderer.set_shader(shadertoy_host(exported.source));
    renderer.set_param("iResolution", {double(kWidth), double(kHeight), 1.0});
    renderer.set_param("iTime", {t});
    renderer.set_param("iFrame", {0.0});
    renderer.set_param("iMouse", {0.0, 0.0, 0.0, 0.0});
    return renderer.render(settings);
  };
  // Frames in the ease segment and between the camera's smooth keys, and the ends.
  for (double t : {0.0, 1.3, 4.0, 6.1, 8.0}) {
    SCOPED_TRACE(t);
    EXPECT_TRUE(fx::test::images_similar(shadertoy_frame(t), host_frame(t),
                                         "shadertoy_track_t" + std::to_string(int(t * 10)), {0.005, 0.1, 0.005}));
  }
  // The comparison can tell frames apart: half a second later is a different picture.
  const fx::test::ImageDifference apart = fx::test::measure_difference(shadertoy_frame(4.5), host_frame(4.0), 0.1);
  EXPECT_GT(apart.fraction_off, 0.05);
}

// Round 5 of issue 12: the export writes the twisted Mandelbox's baked iterate count as
// fx_loop_count(...) (n + min(iFrame, 0), so the driver does not unroll the loop). At any iFrame
// it draws what the export with the plain constant draws, and what the native bake draws.
TEST(RenderShadertoy, ExportWithOpaqueLoopCountsDrawsThePlainExportsPicture) {
  constexpr int kWidth = 128, kHeight = 72;
  const fx::Graph graph =
      fx::load_graph_file(std::string(FX_SOURCE_DIR) + "/bench/scenes/twisted_box.json", fx::test::builtin_library());
  const fx::GeneratedShader opaque =
      fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Shadertoy, true});
  fx::CodegenOptions off{fx::Target::Shadertoy, true};
  off.opaque_loops = false;
  const fx::GeneratedShader plain = fx::generate_shader(graph, fx::test::builtin_library(), off);
  ASSERT_NE(opaque.source.find("fx_loop_count(u_fractal_iterations)"), std::string::npos);
  ASSERT_EQ(plain.source.find("fx_loop_count"), std::string::npos);
  fx::test::gl_context();
  fx::Renderer renderer;
  const fx::RenderSettings settings = one_sample(kWidth, kHeight);
  const auto frame = [&](const fx::GeneratedShader& exported, double iframe) {
    renderer.set_shader(shadertoy_host(exported.source));
    renderer.set_param("iResolution", {double(kWidth), double(kHeight), 1.0});
    renderer.set_param("iTime", {0.0});
    renderer.set_param("iFrame", {iframe});
    renderer.set_param("iMouse", {0.0, 0.0, 0.0, 0.0});
    return renderer.render(settings);
  };
  const fx::Image expected = frame(plain, 0.0);
  for (double iframe : {0.0, 37.0}) {
    SCOPED_TRACE(iframe);
    const fx::test::ImageDifference d = fx::test::measure_difference(frame(opaque, iframe), expected, 1.0 / 255.0);
    EXPECT_LE(d.worst, 1.0 / 255.0) << "at " << d.worst_x << ", " << d.worst_y;
  }
  const fx::Image exported = frame(opaque, 0.0);
  renderer.set_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Glsl, true}));
  const fx::Image native = renderer.render(settings);
  EXPECT_TRUE(fx::test::images_similar(exported, native, "shadertoy_loop_counts", {0.005, 0.1, 0.005}));
}

// The track tables (codegen/tracks.cpp) evaluated in GLSL at 2 304 times, key times, between
// keys, after the last, against the host's fx::evaluate_track: a 256-key float track cycling
// through every interpolation, and a 64-key vec3 track.
TEST(RenderShadertoy, TrackTablesEvaluateAsTheHost) {
  constexpr int kWidth = 64, kHeight = 36;
  const char* kinds[] = {"smooth", "linear", "ease", "step"};
  std::string radius, camera;
  for (int k = 0; k < 256; ++k)  // times k / 4 s, exact in a float like every time asked below
    radius += std::string(k ? "," : "") + "{\"time\": " + std::to_string(k * 0.25) +
              ", \"value\": " + std::to_string(1.0 + 0.5 * std::sin(k * 0.7)) + ", \"interpolation\": \"" +
              kinds[(k / 3) % 4] + "\"}";
  for (int k = 0; k < 64; ++k)
    camera += std::string(k ? "," : "") + "{\"time\": " + std::to_string(k) + ", \"value\": [" +
              std::to_string(std::cos(k * 0.3)) + ", " + std::to_string(0.1 * k) + ", -" +
              std::to_string(3.0 + std::sin(k)) + "], \"interpolation\": \"" + kinds[(k / 2) % 4] + "\"}";
  const fx::Graph graph = fx::parse_graph(
      R"({"format": "fxplorer-graph", "version": 1, "output": "render",
          "nodes": [{"id": "ball", "type": "sphere"}, {"id": "render", "type": "render"}],
          "links": [{"from": "ball.out", "to": "render.scene"}],
          "animation": {"duration": 64, "tracks": [{"param": "ball.radius", "keys": [)" +
          radius + R"(]}, {"param": "render.camera_position", "keys": [)" + camera + "]}]}}",
      "tracks.json", fx::test::builtin_library());
  const fx::GeneratedShader exported =
      fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Shadertoy, true});
  ASSERT_NE(exported.source.find("const float fx_track_u_ball_radius_t[256]"), std::string::npos);
  // No chain of segments: one comparison with t in each track's binary search.
  size_t comparisons = 0;
  for (size_t at = exported.source.find("if (t < "); at != std::string::npos;
       at = exported.source.find("if (t < ", at + 1))
    ++comparisons;
  ASSERT_EQ(comparisons, 2u);
  // r: the radius track at t, g: t itself (pixel index / 32); then rgb: the camera track at t.
  const auto host = [&](const std::string& value) {
    fx::GeneratedShader shader = shadertoy_host(exported.source);
    const std::string main = "void main() {";
    shader.source.replace(shader.source.find(main), main.size(),
                          "void main() {\n  ivec2 px = ivec2(gl_FragCoord.xy + fx_offset);\n"
                          "  float t = float(px.x + px.y * " +
                              std::to_string(kWidth) + ") / 32.0;\n  if (fx_mode == 0) { fx_out = " + value +
                              "; return; }");
    shader.hash = std::hash<std::string>{}(shader.source);
    return shader;
  };
  fx::test::gl_context();
  fx::Renderer renderer;
  const fx::RenderSettings settings = one_sample(kWidth, kHeight);
  renderer.set_shader(host("vec4(fx_track_u_ball_radius(t), t, 0.0, 1.0)"));
  const fx::Image radii = renderer.render(settings);
  renderer.set_shader(host("vec4(fx_track_u_render_camera_position(t), 1.0)"));
  const fx::Image positions = renderer.render(settings);
  const fx::AnimationTrack& radius_track = *graph.animation->find("ball", "radius");
  const fx::AnimationTrack& camera_track = *graph.animation->find("render", "camera_position");
  int checked = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const float* r = radii.pixel(x, y);
      const float* c = positions.pixel(x, y);
      const double t = r[1];
      SCOPED_TRACE(t);
      ASSERT_EQ(t * 32.0, std::floor(t * 32.0)) << "t is a pixel index / 32";
      EXPECT_NEAR(r[0], fx::evaluate_track(radius_track, fx::ParamType::Float, t)[0], 2e-5);
      const std::vector<double> expected = fx::evaluate_track(camera_track, fx::ParamType::Vec3, t);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected[k], 2e-5 * std::max(1.0, std::abs(expected[k])));
      ++checked;
    }
  EXPECT_EQ(checked, kWidth * kHeight);
}

}  // namespace
