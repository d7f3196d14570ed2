// SPDX-License-Identifier: MIT
// Keyframe animation (fx/animation.h, docs/animation.md): interpolation, the "animation"
// section's validation (one line each, with the JSON pointer), format migration and canonical
// saving, and the generator keeping animated params as uniforms when it bakes.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fx/animation.h"
#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "render_test_support.h"

namespace {

using fx::Interpolation;

fx::AnimationTrack scalar_track(std::vector<std::pair<double, double>> keys, Interpolation i) {
  fx::AnimationTrack t{"bulb", "power", {}};
  for (auto [time, value] : keys) {
    fx::AnimationKey
        key;  // named, not a braced temporary: GCC 12 warns (falsely) that its variant may be uninitialised
    key.time = time;
    key.value = value;
    key.interpolation = i;
    t.keys.push_back(std::move(key));
  }
  return t;
}

double at(const fx::AnimationTrack& t, double s) { return fx::evaluate_track(t, fx::ParamType::Float, s).at(0); }

TEST(Animation, LinearStepAndEaseBetweenTwoKeys) {
  EXPECT_DOUBLE_EQ(at(scalar_track({{0, 2}, {4, 10}}, Interpolation::Linear), 1.0), 4.0);
  EXPECT_DOUBLE_EQ(at(scalar_track({{0, 2}, {4, 10}}, Interpolation::Step), 3.9), 2.0);
  EXPECT_DOUBLE_EQ(at(scalar_track({{0, 2}, {4, 10}}, Interpolation::Step), 4.0), 10.0);
  // 3s^2 - 2s^3 at s = 1/4 is 0.15625: slow out of the key, not linear.
  EXPECT_NEAR(at(scalar_track({{0, 0}, {4, 1}}, Interpolation::Ease), 1.0), 0.15625, 1e-12);
  // Ease rests at both keys: the slope there is zero.
  const auto ease = scalar_track({{0, 0}, {4, 1}}, Interpolation::Ease);
  EXPECT_NEAR((at(ease, 1e-4) - at(ease, 0)) / 1e-4, 0.0, 1e-3);
}

TEST(Animation, HoldsTheEndValuesOutsideTheKeys) {
  const auto t = scalar_track({{1, 3}, {2, 5}}, Interpolation::Smooth);
  EXPECT_DOUBLE_EQ(at(t, 0.0), 3.0);
  EXPECT_DOUBLE_EQ(at(t, 7.0), 5.0);
  EXPECT_DOUBLE_EQ(at(scalar_track({{1, 3}}, Interpolation::Smooth), 9.0), 3.0);
}

TEST(Animation, SmoothPassesThroughEveryKeyAndNeverOvershoots) {
  // A plateau and a sharp rise: Catmull-Rom would dip below 1 and rise above 1 around it.
  const auto t = scalar_track({{0, 0}, {1, 1}, {2, 1}, {3, 0}, {3.2, 4}, {6, 4.1}}, Interpolation::Smooth);
  for (const auto& k : t.keys) EXPECT_NEAR(at(t, k.time), std::get<double>(k.value), 1e-12);
  for (size_t k = 0; k + 1 < t.keys.size(); ++k) {
    const double a = std::get<double>(t.keys[k].value), b = std::get<double>(t.keys[k + 1].value);
    double previous = a;
    for (int i = 1; i <= 200; ++i) {
      const double time = t.keys[k].time + (t.keys[k + 1].time - t.keys[k].time) * i / 200.0;
      const double v = at(t, time);
      EXPECT_GE(v, std::min(a, b) - 1e-12) << "at " << time;
      EXPECT_LE(v, std::max(a, b) + 1e-12) << "at " << time;
      EXPECT_TRUE(b >= a ? v >= previous - 1e-12 : v <= previous + 1e-12) << "monotone between keys, at " << time;
      previous = v;
    }
  }
  // Not flattened: through a steady rise the middle key keeps the slope (linear data stays linear).
  const auto rise = scalar_track({{0, 0}, {1, 1}, {2, 2}}, Interpolation::Smooth);
  EXPECT_NEAR(at(rise, 0.5), 0.5, 1e-12);
  EXPECT_NEAR(at(rise, 1.25), 1.25, 1e-12);
}

TEST(Animation, VectorsPerComponentAndIntsRounded) {
  fx::AnimationTrack camera{"render", "camera_position", {}};
  camera.keys.push_back({0.0, std::vector<double>{0, 0, -4}, Interpolation::Linear});
  camera.keys.push_back({2.0, std::vector<double>{2, 1, -2}, Interpolation::Linear});
  EXPECT_EQ(fx::evaluate_track(camera, fx::ParamType::Vec3, 1.0), (std::vector<double>{1, 0.5, -3}));
  const auto iterations = scalar_track({{0, 4}, {1, 5}}, Interpolation::Linear);
  EXPECT_EQ(fx::evaluate_track(iterations, fx::ParamType::Int, 0.49).at(0), 4.0);
  EXPECT_EQ(fx::evaluate_track(iterations, fx::ParamType::Int, 0.5).at(0), 5.0);
}

TEST(Animation, FramesAndLooping) {
  fx::Animation a;
  a.duration = 2.0;
  a.fps = 24.0;
  EXPECT_EQ(a.frame_count(), 48);
  EXPECT_DOUBLE_EQ(a.frame_time(12), 0.5);
  EXPECT_DOUBLE_EQ(a.frame_time(60), 2.5);
  a.loop = true;
  EXPECT_DOUBLE_EQ(a.frame_time(60), 0.5);
}

std::string graph_with(const std::string& animation, const std::string& links = "") {
  return R"({"format": "fxplorer-graph", "version": 2, "output": "render", "nodes": [
    {"id": "bulb", "type": "mandelbulb", "params": {}},
    {"id": "wave", "type": "sine", "params": {}},
    {"id": "sun", "type": "phong", "params": {}},
    {"id": "render", "type": "render", "params": {}}],
  "links": [{"from": "bulb.out", "to": "render.scene"})" +
         links + R"(],
  "animation": )" +
         animation + "}";
}

// The one problem a bad animation section gets, as the command line prints it.
std::string problem(const std::string& text) {
  try {
    fx::parse_graph(text, "a.json", fx::test::builtin_library());
  } catch (const fx::InputError& e) {
    EXPECT_EQ(e.diagnostics().size(), 1u) << e.what();
    return e.diagnostics().at(0).to_string();
  }
  return "(no error)";
}

TEST(Animation, ValidGraphLoadsAndSavesCanonically) {
  const std::string text = graph_with(R"({"fps": 24, "duration": 4, "tracks": [
      {"keys": [{"time": 0, "value": 2}, {"value": 8, "time": 4, "interpolation": "smooth"}], "param": "bulb.power"},
      {"param": "render.camera_position", "keys": [{"time": 1, "value": [0, 0, -3], "interpolation": "ease"}]}]})");
  const fx::Graph g = fx::parse_graph(text, "a.json", fx::test::builtin_library());
  ASSERT_TRUE(g.animation);
  EXPECT_EQ(g.animation->fps, 24.0);
  EXPECT_FALSE(g.animation->loop);
  ASSERT_EQ(g.animation->tracks.size(), 2u);
  EXPECT_EQ(g.animation->tracks[1].node, "render");
  EXPECT_EQ(g.animation->tracks[1].keys[0].interpolation, Interpolation::Ease);
  const std::string saved = fx::serialize_graph(g);
  EXPECT_NE(saved.find(R"("version": 2)"), std::string::npos);
  EXPECT_NE(saved.find(R"("animation": {
    "duration": 4,
    "fps": 24,
    "loop": false,
    "tracks": [
      {
        "param": "bulb.power",
        "keys": [
          {"time": 0, "value": 2, "interpolation": "linear"},
          {"time": 4, "value": 8, "interpolation": "smooth"}
        ]
      },
      {"param": "render.camera_position", "keys": [{"time": 1, "value": [0, 0, -3], "interpolation": "ease"}]}
    ]
  })"),
            std::string::npos)
      << saved;
  EXPECT_EQ(fx::serialize_graph(fx::parse_graph(saved, "b.json", fx::test::builtin_library())), saved);
}

TEST(Animation, OlderFilesLoadThroughTheMigrationAndStayVersionOne) {
  const std::string v1 = R"({"format": "fxplorer-graph", "version": 1, "nodes": [
    {"id": "bulb", "type": "mandelbulb"}, {"id": "render", "type": "render"}],
    "links": [{"from": "bulb.out", "to": "render.scene"}]})";
  const std::string v0 = R"({"format": "fxplorer-graph", "version": 0, "nodes": [
    {"id": "bulb", "type": "mandelbulb"}, {"id": "render", "type": "render"}],
    "links": [{"from_node": "bulb", "from_port": "out", "to_node": "render", "to_port": "scene"}]})";
  for (const std::string& text : {v1, v0}) {
    const fx::Graph g = fx::parse_graph(text, "old.json", fx::test::builtin_library());
    EXPECT_FALSE(g.animation);
    ASSERT_EQ(g.links.size(), 1u);
    // Nothing in it needs version 2, so older builds can still read what this one saves.
    EXPECT_NE(fx::serialize_graph(g).find(R"("version": 1,)"), std::string::npos);
  }
  EXPECT_EQ(problem(R"({"format": "fxplorer-graph", "version": 5, "nodes": []})"),
            "a.json: at /version: written by a newer fxplorer (format version 5); this build reads versions up to 4");
}

TEST(Animation, BadTracksGetOneLineEachWithTheirPointer) {
  const auto track = [](const std::string& param, const std::string& keys) {
    return graph_with(R"({"duration": 4, "tracks": [{"param": ")" + param + R"(", "keys": )" + keys + "}]}");
  };
  EXPECT_EQ(problem(track("blub.power", R"([{"time": 0, "value": 2}])")),
            "a.json: node 'blub' at /animation/tracks/0/param: track of missing node 'blub' (did you mean 'bulb'?)");
  EXPECT_EQ(
      problem(track("bulb.powr", R"([{"time": 0, "value": 2}])")),
      "a.json: node 'bulb' at /animation/tracks/0/param: node type 'mandelbulb' has no param 'powr' (did you mean "
      "'power'?); animatable: power, iterations, bailout or trap_shape");
  EXPECT_EQ(
      problem(track("sun.shadows", R"([{"time": 0, "value": "hard"}])")),
      "a.json: node 'sun' at /animation/tracks/0/param: param sun.shadows is enum and cannot be animated (numbers "
      "and vectors can)");
  EXPECT_EQ(problem(track("bulb.power", R"([{"time": 2, "value": 2}, {"time": 1, "value": 3}])")),
            "a.json: node 'bulb' at /animation/tracks/0/keys/1/time: key at 1 s is not after the previous key (2 s): "
            "keys go in time order, one per time");
  EXPECT_EQ(problem(track("bulb.power", R"([{"time": 1, "value": 2}, {"time": 1, "value": 3}])")),
            "a.json: node 'bulb' at /animation/tracks/0/keys/1/time: key at 1 s is not after the previous key (1 s): "
            "keys go in time order, one per time");
  EXPECT_EQ(problem(track("bulb.power", R"([{"time": 0, "value": [1, 2, 3]}])")),
            "a.json: node 'bulb' at /animation/tracks/0/keys/0/value: key value for bulb.power: expected a number, "
            "not an array of 3 numbers");
  EXPECT_EQ(problem(track("bulb.power", R"([{"time": 0, "value": 99}])")),
            "a.json: node 'bulb' at /animation/tracks/0/keys/0/value: key value for bulb.power: 99.0 is out of "
            "range [1.0, 16.0]");
  EXPECT_EQ(problem(track("bulb.power", R"([{"time": 9, "value": 2}])")),
            "a.json: node 'bulb' at /animation/tracks/0/keys/0/time: key at 9 s is outside the animation (0 to 4 s)");
  EXPECT_EQ(problem(track("bulb.power", R"([{"time": 0, "value": 2, "interpolation": "smoth"}])")),
            "a.json: node 'bulb' at /animation/tracks/0/keys/0/interpolation: interpolation must be step, linear, "
            "smooth or ease, not \"smoth\" (did you mean 'smooth'?)");
  EXPECT_EQ(
      problem(graph_with(R"({"duration": 4, "tracks": [{"param": "bulb.power", "keys": [{"time": 0, "value": 2}]}]})",
                         R"(, {"from": "wave.out", "to": "bulb.power"})")),
      "a.json: node 'bulb' at /animation/tracks/0/param: param bulb.power is driven by a link; a track cannot "
      "animate it too");
  EXPECT_EQ(
      problem(graph_with(R"({"duration": -1})")),
      "a.json: at /animation/duration: \"duration\" must be a positive number of seconds (at most 86400), not -1");
  EXPECT_EQ(problem(graph_with(R"({"fsp": 24})")),
            "a.json: at /animation/fsp: unknown field 'fsp' (did you mean 'fps'?)");
}

TEST(Animation, BakingKeepsOnlyAnimatedParamsAsUniforms) {
  const fx::Graph g = fx::parse_graph(
      graph_with(
          R"({"duration": 4, "tracks": [{"param": "bulb.power", "keys": [{"time": 0, "value": 2}, {"time": 4, "value": 8}]}]})"),
      "a.json", fx::test::builtin_library());
  const fx::GeneratedShader baked = fx::generate_shader(g, fx::test::builtin_library(), {fx::Target::Glsl, true});
  ASSERT_EQ(baked.params.size(), 1u);
  EXPECT_EQ(baked.params[0].uniform, "u_bulb_power");
  EXPECT_NE(baked.source.find("uniform float u_bulb_power"), std::string::npos);
  EXPECT_NE(baked.source.find("const int u_bulb_iterations"), std::string::npos);
  const fx::GeneratedShader toy = fx::generate_shader(g, fx::test::builtin_library(), {fx::Target::Shadertoy, true});
  EXPECT_TRUE(toy.params.empty());
  EXPECT_NE(toy.source.find("#define u_bulb_power fx_track_u_bulb_power(iTime)"), std::string::npos) << toy.source;
}

}  // namespace
