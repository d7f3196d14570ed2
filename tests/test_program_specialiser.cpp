// SPDX-License-Identifier: MIT
// The viewer's specialised program (issue 12) without a window: the schedule of bakes and swaps
// (editor/model/bake_schedule.h), the glsl-baked target (params constants, the camera and
// animated params uniforms) drawing the uniform program's picture, a program prepared on a
// context swapped into a renderer, and the renderer's program cache staying bounded.
// The swap in the real viewer, with a replayed drag, is tests/test_editor_viewer.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "image_compare.h"
#include "model/bake_schedule.h"
#include "render_test_support.h"

namespace {

namespace fs = std::filesystem;
using fx::editor::BakeSchedule;

TEST(BakeSchedule, BakesOnlyOnceStillAndSwapsBackOnEveryEdit) {
  BakeSchedule s(0.4);
  s.graph_changed(10.0);
  EXPECT_FALSE(s.start(10.2)) << "not still long enough";
  auto ticket = s.start(10.5);
  ASSERT_TRUE(ticket);
  EXPECT_FALSE(s.start(10.6)) << "one bake at a time";
  EXPECT_TRUE(s.finished(ticket->ticket, true));
  EXPECT_EQ(s.active(), BakeSchedule::Program::Baked);
  EXPECT_FALSE(s.start(20.0)) << "already baked: nothing to do while the graph stays still";
  EXPECT_TRUE(s.graph_changed(20.0)) << "the baked program was active: swap back";
  EXPECT_EQ(s.active(), BakeSchedule::Program::Uniform);
  EXPECT_FALSE(s.graph_changed(20.1)) << "already uniform";
  EXPECT_EQ(s.counts().back_to_uniform, 1);
}

TEST(BakeSchedule, AnEditDuringABakeMakesItStale) {
  BakeSchedule s(0.4);
  s.graph_changed(0.0);
  auto first = s.start(1.0);
  ASSERT_TRUE(first);
  s.graph_changed(1.1);  // the drag goes on while the worker compiles
  EXPECT_FALSE(s.finished(first->ticket, true)) << "the old values must not be swapped in";
  EXPECT_EQ(s.active(), BakeSchedule::Program::Uniform);
  EXPECT_EQ(s.counts().stale, 1);
  EXPECT_FALSE(s.start(1.3));
  auto second = s.start(1.6);
  ASSERT_TRUE(second);
  EXPECT_NE(first->ticket, second->ticket);
  EXPECT_TRUE(second->live.empty()) << "still: the baked program";
  EXPECT_TRUE(s.finished(second->ticket, true));
}

TEST(BakeSchedule, AFailedBakeWaitsForTheNextEdit) {
  BakeSchedule s(0.4);
  auto t = s.start(1.0);
  ASSERT_TRUE(t);
  EXPECT_FALSE(s.finished(t->ticket, false));
  EXPECT_FALSE(s.start(5.0)) << "no retry loop on a graph that does not bake";
  s.graph_changed(5.0);
  EXPECT_TRUE(s.start(5.5));
  EXPECT_EQ(s.counts().failed, 1);
}

fx::Graph example(const char* name) {
  return fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "graphs" / name, fx::test::builtin_library());
}

TEST(GlslBakedTarget, BakesParamsButKeepsTheCameraAndAnimatedParamsUniform) {
  fx::Graph g = example("examples/mandelbulb.json");
  fx::AnimationTrack track;
  track.node = "bulb";
  track.param = "power";
  track.keys = {fx::AnimationKey{0.0, 8.0}, fx::AnimationKey{1.0, 9.0}};
  fx::Animation animation;
  animation.tracks.push_back(track);
  g.animation = animation;
  const fx::GeneratedShader s = fx::generate_shader(g, fx::test::builtin_library(), {fx::Target::GlslBaked, false});
  const std::string out = g.output;
  EXPECT_NE(s.find_param(out, "camera_position"), nullptr);
  EXPECT_NE(s.find_param(out, "camera_target"), nullptr);
  EXPECT_NE(s.find_param("bulb", "power"), nullptr) << "animated: the host sets it per frame";
  EXPECT_EQ(s.find_param(out, "max_steps"), nullptr) << "baked";
  EXPECT_NE(s.source.find("const int u_render_max_steps = "), std::string::npos);
  EXPECT_NE(s.source.find("uniform vec3 u_render_camera_position = "), std::string::npos);
  EXPECT_EQ(s.params.size(), 3u);
}

TEST(GlslLiveTarget, EnumsAreConstantsAndEveryOtherParamAUniform) {
  fx::Graph g = example("examples/mandelbulb.json");
  const auto& lib = fx::test::builtin_library();
  const fx::GeneratedShader s = fx::generate_shader(g, lib, {fx::Target::GlslLive, false});
  EXPECT_EQ(s.find_param(g.output, "threshold"), nullptr) << "an enum picks code: a constant";
  EXPECT_NE(s.source.find("const int u_render_threshold = 1;"), std::string::npos);
  EXPECT_NE(s.find_param(g.output, "max_steps"), nullptr) << "an int slider stays a uniform";
  EXPECT_EQ(s.find_param("bulb", "power"), nullptr) << "at its fast value 8: a constant";
  EXPECT_NE(s.find_param("bulb", "bailout"), nullptr) << "2 is no fast value of it";
  EXPECT_NE(s.find_param(g.output, "camera_position"), nullptr);
  // What the viewer compares to know that an edit needs the program generated again.
  const auto before = fx::editor::enum_choices(g, lib);
  EXPECT_EQ(before.at("render.threshold"), fx::Value(std::string("footprint"))) << "the default, unset in the file";
  for (fx::Node& n : g.nodes)
    if (n.id == "bulb") n.params["power"] = 7.0;
  EXPECT_EQ(fx::editor::enum_choices(g, lib), before) << "a float edit is not a choice";
  for (fx::Node& n : g.nodes)
    if (n.id == "render") n.params["normals"] = std::string("central");
  EXPECT_NE(fx::editor::enum_choices(g, lib), before);
}

// A param at one of its node file's fast values (the Mandelbulb's power 8, the render node's
// aperture and bound radius 0, relaxation 1) is a constant of the uniform program, listed with
// its value; off its fast value, or with fast values off (the viewer's general uniform program),
// or kept live, it is a uniform. A group's exposed param is named as the graph names it.
TEST(GlslLiveTarget, ParamsAtAFastValueAreConstantsAndListed) {
  const auto& lib = fx::test::builtin_library();
  fx::Graph g = example("examples/mandelbulb.json");
  const fx::GeneratedShader fast = fx::generate_shader(g, lib, {fx::Target::GlslLive, false});
  std::set<std::string> listed;
  for (const fx::ParamSlot& c : fast.fast_constants) {
    listed.insert(c.node_id + "." + c.param);
    EXPECT_EQ(fast.find_param(c.node_id, c.param), nullptr) << c.uniform << " is a constant, not a uniform";
    EXPECT_NE(fast.source.find("const float " + c.uniform + " = "), std::string::npos) << c.uniform;
  }
  EXPECT_EQ(listed,
            (std::set<std::string>{"bulb.power", "render.aperture", "render.bound_radius", "render.relaxation"}));
  EXPECT_EQ(fast.fast_constants.front().value, std::vector<double>{8.0});

  fx::CodegenOptions general{fx::Target::GlslLive, false};
  general.fast_values = false;
  const fx::GeneratedShader all = fx::generate_shader(g, lib, general);
  EXPECT_TRUE(all.fast_constants.empty());
  EXPECT_NE(all.find_param("bulb", "power"), nullptr);
  EXPECT_NE(all.hash, fast.hash);
  fx::CodegenOptions kept{fx::Target::GlslLive, false};
  kept.live_params = {{"bulb", "power"}};
  EXPECT_NE(fx::generate_shader(g, lib, kept).find_param("bulb", "power"), nullptr) << "live: a uniform";
  g.find("bulb")->params["power"] = 7.5;
  const fx::GeneratedShader moved = fx::generate_shader(g, lib, {fx::Target::GlslLive, false});
  EXPECT_NE(moved.find_param("bulb", "power"), nullptr) << "off its fast value: a uniform";
  EXPECT_EQ(moved.fast_constants.size(), 3u);
  EXPECT_TRUE(fx::generate_shader(g, lib, {fx::Target::GlslBaked, false}).fast_constants.empty())
      << "a bake lists nothing: every param is a constant there";
}

// A small picture with two samples: enough to see any difference in the code drawn.
fx::Image draw(fx::Renderer& r) {
  fx::RenderSettings settings;
  settings.width = 96;
  settings.height = 54;
  settings.samples = 2;
  return r.render(settings);
}

double mean_abs_diff(const fx::Image& a, const fx::Image& b) {
  return fx::test::measure_difference(a, b, 0.1).mean_abs_error;
}

// The baked program, prepared (here on the same context; the viewer uses a worker's), draws the
// uniform program's picture, and moving the camera moves it without a compile.
TEST(GlslBakedTarget, APreparedBakedProgramDrawsTheUniformPictureAndOrbitsWithoutACompile) {
  for (const char* name : {"examples/mandelbulb.json"}) {
    SCOPED_TRACE(name);
    const fx::Graph g = example(name);
    const auto& lib = fx::test::builtin_library();
    const fx::GeneratedShader uniform = fx::generate_shader(g, lib, {fx::Target::Glsl, false});
    const fx::GeneratedShader baked = fx::generate_shader(g, lib, {fx::Target::GlslBaked, false});
    ASSERT_NE(uniform.hash, baked.hash);
    fx::test::gl_context();
    fx::Renderer r;
    r.set_shader(uniform);
    const fx::Image a = draw(r);
    r.set_shader(baked, fx::prepare_program(baked));
    EXPECT_EQ(r.compiled_programs(), 1) << "the prepared program is not compiled again";
    const fx::Image b = draw(r);
    EXPECT_LT(mean_abs_diff(a, b), 0.002);
    const std::string camera = baked.find_param(g.output, "camera_position")->uniform;
    ASSERT_TRUE(r.set_param(camera, {0.3, 0.4, -2.6}));
    const fx::Image moved = draw(r);
    EXPECT_GT(mean_abs_diff(b, moved), 0.01) << "the camera is a uniform of the baked program";
    r.set_shader(uniform);
    EXPECT_EQ(r.compiled_programs(), 1) << "back to the uniform program: cached";
  }
}

// A small scene, for the tests of the cache rather than the compiler: its program for `target`,
// and for variant i >= 0 with another radius (a user who edits and pauses again and again makes
// a baked variant per set of values).
fx::GeneratedShader ball_program(fx::Target target, int variant = -1) {
  fx::Graph g = fx::parse_graph(R"({"format": "fxplorer-graph", "version": 1,
    "nodes": [{"id": "ball", "type": "sphere"}, {"id": "render", "type": "render"}],
    "links": [{"from": "ball.out", "to": "render.scene"}]})",
                                "g.json", fx::test::builtin_library());
  if (variant >= 0) g.find("ball")->params["radius"] = 0.5 + 0.1 * variant;
  return fx::generate_shader(g, fx::test::builtin_library(), {target, false});
}

TEST(GlslBakedTarget, TheProgramCacheStaysBounded) {
  const fx::GeneratedShader uniform = ball_program(fx::Target::GlslLive);
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(uniform);
  for (int i = 0; i < static_cast<int>(fx::kMaxCachedPrograms) + 3; ++i) {
    const fx::GeneratedShader baked = ball_program(fx::Target::GlslBaked, i);
    r.set_shader(baked, fx::prepare_program(baked));
    r.set_shader(uniform);  // every edit draws with the uniform program first
    EXPECT_LE(r.cached_programs(), fx::kMaxCachedPrograms);
  }
  EXPECT_EQ(r.cached_programs(), fx::kMaxCachedPrograms) << "the recent ones are kept";
  EXPECT_EQ(r.compiled_programs(), 1) << "the uniform program stays cached (most recently used)";
}

// The viewer's warm drag programs: keep_program caches a prepared program without drawing it (a
// later set_shader compiles nothing), and the pinned uniform program outlives any number of them.
TEST(ProgramCache, KeptProgramsWaitInTheCacheAndThePinnedOneStays) {
  const fx::GeneratedShader uniform = ball_program(fx::Target::GlslLive);
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(uniform);
  r.pin_program(uniform.hash);
  r.begin_accumulation(16, 16);
  r.add_sample();
  for (int i = 0; i < static_cast<int>(fx::kMaxCachedPrograms) + 3; ++i) {
    const fx::GeneratedShader baked = ball_program(fx::Target::GlslBaked, i);
    r.keep_program(baked, fx::prepare_program(baked));
    EXPECT_TRUE(r.has_program(baked.hash));
    EXPECT_LE(r.cached_programs(), fx::kMaxCachedPrograms);
    if (i == 0) {
      r.set_shader(baked);  // from the cache
      EXPECT_EQ(r.compiled_programs(), 1) << "a kept program compiles nothing when drawn";
    }
  }
  EXPECT_EQ(r.accumulated_samples(), 1) << "keeping programs draws nothing";
  EXPECT_TRUE(r.has_program(uniform.hash)) << "the pinned uniform program was pushed out";
  r.set_shader(uniform);
  EXPECT_EQ(r.compiled_programs(), 1);
  EXPECT_THROW(r.keep_program(uniform, fx::PreparedProgram{}), std::invalid_argument);
}

// A drag program (glsl-baked but the dragged param, CodegenOptions::live_params) draws the uniform
// program's picture at the value its uniform is given, not the one it was generated with; a
// second drag of the same param, the others unchanged, is the same program: the renderer's cache
// holds it (what the viewer reuses without its worker).
TEST(GlslBakedTarget, ADragProgramDrawsItsUniformsValueAndIsReusedForTheSameDrag) {
  const auto& lib = fx::test::builtin_library();
  fx::Graph g = example("examples/mandelbulb.json");
  fx::CodegenOptions options{fx::Target::GlslBaked, false};
  options.live_params = {{"bulb", "power"}};
  const fx::GeneratedShader drag = fx::generate_shader(g, lib, options);
  const fx::ParamSlot* power = drag.find_param("bulb", "power");
  ASSERT_NE(power, nullptr);
  fx::Graph moved = g;
  moved.find("bulb")->params["power"] = 5.5;
  const fx::GeneratedShader uniform = fx::generate_shader(moved, lib, {fx::Target::GlslLive, false});
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(uniform);  // its table holds 5.5
  const fx::Image want = draw(r);
  EXPECT_FALSE(r.has_program(drag.hash));
  r.set_shader(drag, fx::prepare_program(drag));
  EXPECT_TRUE(r.has_program(drag.hash));
  const fx::Image at_8 = draw(r);
  EXPECT_GT(mean_abs_diff(want, at_8), 0.005) << "power 8 and 5.5 look different";
  ASSERT_TRUE(r.set_param(power->uniform, {5.5}));
  EXPECT_LT(mean_abs_diff(want, draw(r)), 0.002) << "the dragged value as a uniform";
  EXPECT_FALSE(r.set_param("u_bulb_iterations", {3.0})) << "a baked param is no uniform of it";
  // The same drag later, power elsewhere: the program the cache holds, its uniform set from the
  // new table (the source differs only in the uniform's default: fx::same_program).
  const fx::GeneratedShader again = fx::generate_shader(moved, lib, options);
  EXPECT_EQ(again.hash, drag.hash);
  EXPECT_NE(again.source, drag.source);
  r.set_shader(again);
  EXPECT_EQ(r.compiled_programs(), 1) << "reused, not compiled";
  EXPECT_LT(mean_abs_diff(want, draw(r)), 0.002) << "at the new table's 5.5";
  moved.find("bulb")->params["bailout"] = 3.0;
  EXPECT_FALSE(r.has_program(fx::generate_shader(moved, lib, options).hash)) << "another baked value";
  r.set_shader(uniform);
  EXPECT_EQ(r.compiled_programs(), 1) << "only the uniform program compiled here";
}

// Any drag program draws the baked program's picture (same values, some of them uniforms): the
// params whose drag programs bench_viewer_programs times as faster or slower than the bake.
TEST(GlslBakedTarget, DragProgramsDrawTheBakedPicture) {
  const auto& lib = fx::test::builtin_library();
  const std::vector<std::pair<const char*, std::pair<std::string, std::string>>> cases = {
      {"examples/mandelbulb.json", {"bulb", "power"}},
      {"examples/mandelbulb.json", {"sun", "color"}},
      {"composed/mandelbox-from-folds.json", {"fractal", "iterations"}},
      {"composed/mandelbox-from-folds.json", {"fractal", "bailout"}}};
  fx::test::gl_context();
  fx::Renderer r;
  for (const auto& [name, param] : cases) {
    SCOPED_TRACE(std::string(name) + " " + param.first + "." + param.second);
    const fx::Graph g = example(name);
    fx::CodegenOptions options{fx::Target::GlslBaked, false};
    options.live_params = {param};
    const fx::GeneratedShader drag = fx::generate_shader(g, lib, options);
    ASSERT_NE(drag.find_param(param.first, param.second), nullptr);
    r.set_shader(fx::generate_shader(g, lib, {fx::Target::GlslBaked, false}));
    const fx::Image baked = draw(r);
    r.set_shader(drag);
    EXPECT_LT(mean_abs_diff(baked, draw(r)), 0.002);
  }
}

}  // namespace

// What the viewer asks before an edit is drawn by the uniform program: a fast constant moved by
// the edit (its value, or a track that animates it now) needs the general program.
TEST(GlslLiveTarget, AFastConstantMovesWithItsValueOrATrack) {
  const auto& lib = fx::test::builtin_library();
  const fx::Graph g = example("examples/mandelbulb.json");
  const std::vector<fx::ParamSlot> fast = fx::generate_shader(g, lib, {fx::Target::GlslLive, false}).fast_constants;
  ASSERT_FALSE(fast.empty());
  EXPECT_EQ(fx::editor::moved_fast_constant(g, lib, fast), "");
  fx::Graph edited = g;
  edited.find("bulb")->params["bailout"] = 3.0;  // no fast constant
  edited.find("bulb")->params["power"] = 8.0;    // set, to the value it had
  EXPECT_EQ(fx::editor::moved_fast_constant(edited, lib, fast), "");
  edited.find("bulb")->params["power"] = 7.5;
  EXPECT_EQ(fx::editor::moved_fast_constant(edited, lib, fast), "bulb.power");
  fx::Graph animated = g;
  animated.animation = fx::Animation{};
  animated.animation->tracks.push_back({"bulb", "power", {{0.0, fx::Value(8.0)}, {1.0, fx::Value(9.0)}}});
  EXPECT_EQ(fx::editor::moved_fast_constant(animated, lib, fast), "bulb.power") << "a track sets a uniform";
  EXPECT_NE(fx::generate_shader(animated, lib, {fx::Target::GlslLive, false}).find_param("bulb", "power"), nullptr);
}

// The uniform program with its fast constants draws the general one's picture (same values).
TEST(GlslLiveTarget, FastConstantsDrawTheGeneralProgramsPicture) {
  const auto& lib = fx::test::builtin_library();
  for (const char* name : {"examples/mandelbulb.json", "composed/sierpinski-node.json", "composed/bulb-box.json",
                           "composed/menger-from-folds.json", "composed/marble-marcher.json"}) {
    SCOPED_TRACE(name);
    const fx::Graph g = example(name);
    const fx::GeneratedShader fast = fx::generate_shader(g, lib, {fx::Target::GlslLive, false});
    ASSERT_FALSE(fast.fast_constants.empty());
    fx::CodegenOptions general{fx::Target::GlslLive, false};
    general.fast_values = false;
    fx::test::gl_context();
    fx::Renderer r;
    r.set_shader(fast);
    const fx::Image a = draw(r);
    r.set_shader(fx::generate_shader(g, lib, general));
    EXPECT_LT(mean_abs_diff(a, draw(r)), 1e-4);
  }
}
