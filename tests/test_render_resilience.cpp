// SPDX-License-Identifier: MIT
// Renders that survive the GPU: draws kept under a time budget by cutting tiles into smaller
// pieces, a failed draw recovered from with the same picture, a render stepped a little at a
// time, cancelled, checkpointed and resumed, and the progressive path advanced by a budget.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "fx/render_checkpoint.h"
#include "image_compare.h"
#include "render_test_support.h"

namespace {

using fx::test::contract_shader;

const char* const kPatternShade = R"(
uniform float u_scale;
vec3 shade(vec2 p, vec2 res) {
  vec2 c = p - 0.5 * res;
  float disc = length(c) < 0.3 * res.y ? 1.0 : 0.0;
  return vec3(0.5 + 0.5 * sin(p.x * 0.37 * u_scale) * cos(p.y * 0.23), disc, fract(p.x * 0.01));
}
)";

// A pixel whose cost is u_iterations trips round a loop the compiler cannot fold away.
const char* const kCostlyShade = R"(
uniform int u_iterations;
vec3 shade(vec2 p, vec2 res) {
  float v = p.x * 0.001 + p.y * 0.0007;
  for (int i = 0; i < u_iterations; ++i) v = fract(sin(v * 12.9898 + float(i)) * 43758.5453);
  return vec3(v, p.x / res.x, p.y / res.y);
}
)";

fx::GeneratedShader pattern() { return contract_shader(kPatternShade); }

fx::RenderSettings settings_for(int w, int h, int samples, int tile, double draw_budget) {
  fx::RenderSettings s;
  s.width = w;
  s.height = h;
  s.samples = samples;
  s.tile_size = tile;
  s.draw_budget = draw_budget;
  return s;
}

bool identical(const fx::Image& a, const fx::Image& b) {
  return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

fx::Image clean_render(const fx::GeneratedShader& shader, const fx::RenderSettings& settings) {
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(shader);
  renderer.set_param("u_scale", {1.0});
  return renderer.render(settings);
}

TEST(RenderResilience, InjectedDrawFailuresRecoverWithTheSamePicture) {
  const fx::RenderSettings clean = settings_for(100, 70, 4, 32, 0.5);
  const fx::Image reference = clean_render(pattern(), clean);

  fx::Renderer renderer;
  renderer.set_shader(pattern());
  renderer.set_param("u_scale", {1.0});
  fx::RenderSettings failing = clean;
  int injected = 0;
  // Four draws a tile: draw 5 fails in the second tile, draw 23 in the sixth, after others were finished.
  failing.fail_draw = [&](long long draw) { return (draw == 5 || draw == 23) && ++injected > 0; };
  fx::RenderJob job(renderer, failing);
  while (!job.step(1e9)) {
  }
  EXPECT_EQ(injected, 2);
  EXPECT_EQ(job.stats().recoveries, 2);
  EXPECT_TRUE(identical(job.image(), reference)) << "the redrawn tiles are the same bits";
  // The rebuilt renderer kept the param set before the failure.
  EXPECT_TRUE(identical(renderer.render(clean), reference));
}

TEST(RenderResilience, AFreshContextAfterAFailureGivesTheSamePicture) {
  const fx::RenderSettings settings = settings_for(64, 48, 2, 32, 0.0);  // untimed: caught at the tile's end
  const fx::Image reference = clean_render(pattern(), settings);
  {
    auto context = std::make_unique<fx::HeadlessGlContext>();
    fx::Renderer renderer;
    int resets = 0;
    renderer.set_context_reset([&] {
      ++resets;
      context.reset();
      context = std::make_unique<fx::HeadlessGlContext>();
    });
    renderer.set_shader(pattern());
    renderer.set_param("u_scale", {1.0});
    fx::RenderSettings failing = settings;
    failing.fail_draw = [](long long draw) { return draw == 3; };
    const fx::Image image = renderer.render(failing);
    EXPECT_EQ(resets, 1);
    EXPECT_TRUE(identical(image, reference));
  }
  fx::test::gl_context();  // the shared context is current again for the next tests
}

TEST(RenderResilience, ATileThatKeepsFailingIsAGlError) {
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(pattern());
  fx::RenderSettings settings = settings_for(32, 32, 1, 32, 0.5);
  settings.fail_draw = [](long long) { return true; };
  EXPECT_THROW(renderer.render(settings), fx::GlError);
}

TEST(RenderResilience, CostlyScenePiecesShrinkUntilEveryDrawFitsTheBudget) {
  constexpr int kSize = 64;
  constexpr double kBudget = 0.004;
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(contract_shader(kCostlyShade));
  // Make a whole-tile draw cost many budgets on this machine, whatever its speed.
  const fx::RenderSettings untimed = settings_for(kSize, kSize, 1, kSize, 0.0);
  int iterations = 256;
  renderer.set_param("u_iterations", {1.0});
  renderer.render(untimed);  // the driver compiles on the first draw: not part of any timing
  for (;; iterations *= 2) {
    renderer.set_param("u_iterations", {static_cast<double>(iterations)});
    const auto start = std::chrono::steady_clock::now();
    renderer.render(untimed);
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > 10 * kBudget ||
        iterations >= (1 << 22))
      break;
  }
  const fx::RenderSettings timed = settings_for(kSize, kSize, 3, kSize, kBudget);
  fx::RenderJob job(renderer, timed);
  while (!job.step(1e9)) {
  }
  const fx::DrawStats& stats = job.stats();
  ASSERT_GE(stats.sides.size(), 2u) << "the first draw ran over the budget, so the pieces shrank";
  const int final_side = stats.sides.back();
  EXPECT_LT(final_side, kSize);
  EXPECT_GT(stats.draws, 3) << "three samples of one tile, cut into more draws";
  // The side stops shrinking only when a draw at it fits (a wall-clock matter, DrawSizer's unit
  // tests hold the rule); the smallest side is the floor.
  EXPECT_GE(final_side, fx::kMinDrawSide);
  // Cutting a tile into pieces changes no pixel.
  fx::RenderSettings whole = timed;
  whole.draw_budget = 0.0;
  EXPECT_TRUE(identical(job.image(), renderer.render(whole)));
}

TEST(RenderJob, StepsKeepTheirOwnParamsAndLeaveTheRenderersAlone) {
  const fx::RenderSettings settings = settings_for(80, 60, 2, 32, 0.5);
  const fx::Image reference = clean_render(pattern(), settings);
  fx::Renderer renderer;
  renderer.set_shader(pattern());
  renderer.set_param("u_scale", {1.0});
  fx::RenderJob job(renderer, settings);
  int steps = 0;
  while (!job.step(0.0)) {                         // one draw a step, as the viewer would between frames
    renderer.set_param("u_scale", {2.0 + steps});  // the user drags a slider meanwhile
    ++steps;
  }
  EXPECT_GT(steps, 4);
  EXPECT_TRUE(identical(job.image(), reference)) << "the job draws with the values it started with";
  renderer.set_param("u_scale", {3.0});
  const fx::Image moved = renderer.render(settings);
  EXPECT_FALSE(identical(moved, reference)) << "the renderer's own value is still in effect";
  EXPECT_TRUE(identical(moved, [&] {
    renderer.set_param("u_scale", {3.0});
    return renderer.render(settings);
  }()));
}

// A stepped render of a scene with the cone pre-pass, the viewer's progressive picture drawn
// between its steps (as F12's job is), is the whole render's picture: the progressive path binds
// its own cones where the tile's samples read theirs, so each step binds the tile's cones again.
// Before, the samples of a tile after a step's end read the other cones: wrong starts (a ray
// could start past a thin feature), and renders differed from run to run with the step timing.
TEST(RenderJob, ASteppedConeRenderBesideTheProgressivePictureIsTheWholeRender) {
  const fx::Graph graph = fx::load_graph_file(
      std::filesystem::path(FX_SOURCE_DIR) / "graphs" / "examples" / "mandelbulb.json", fx::test::builtin_library());
  const fx::GeneratedShader shader = fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::GlslBaked});
  fx::RenderSettings settings = settings_for(320, 180, 2, 128, 0.0);  // cones that save steps
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(shader);
  const fx::Image whole = renderer.render(settings);
  fx::RenderJob job(renderer, settings);
  renderer.begin_accumulation(160, 90);  // another size: other cones
  int steps = 0;
  while (!job.step(0.0)) {  // one draw a step
    renderer.advance_accumulation(1e9, 10.0, 1);
    ++steps;
  }
  EXPECT_GT(steps, 8);
  EXPECT_GT(renderer.accumulated_samples(), 0);
  EXPECT_TRUE(identical(job.image(), whole)) << fx::test::measure_difference(job.image(), whole, 0.1).mean_abs_error;
}

TEST(RenderJob, CancelStopsIt) {
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(pattern());
  fx::RenderJob job(renderer, settings_for(64, 64, 4, 16, 0.5));
  EXPECT_FALSE(job.step(0.0));
  job.cancel();
  EXPECT_TRUE(job.step(1e9)) << "nothing left to do";
  EXPECT_TRUE(job.cancelled());
  EXPECT_FALSE(job.done());
  EXPECT_LT(job.progress().tile, job.progress().tiles);
}

TEST(RenderCheckpoint, ResumedRenderGivesTheUninterruptedPicture) {
  const fx::RenderSettings settings = settings_for(90, 50, 3, 32, 0.5);
  const fx::Image reference = clean_render(pattern(), settings);
  fx::Renderer renderer;
  renderer.set_shader(pattern());
  renderer.set_param("u_scale", {1.0});
  std::string bytes;
  {
    fx::RenderJob first(renderer, settings);
    while (first.progress().tile < 3) first.step(0.0);
    first.step(0.0);  // a tile in progress: its partial samples are not kept
    bytes = fx::encode_checkpoint(first.checkpoint());
  }
  const fx::RenderCheckpoint checkpoint = fx::decode_checkpoint(bytes);
  EXPECT_EQ(checkpoint.pending.size(), 6u - 3u);
  fx::RenderJob resumed(renderer, settings);
  resumed.resume(checkpoint);
  EXPECT_EQ(resumed.progress().tiles, 3);
  while (!resumed.step(1e9)) {
  }
  EXPECT_TRUE(identical(resumed.image(), reference));

  // Another picture refuses it: other samples, or another param value.
  fx::RenderSettings other = settings;
  other.samples = 4;
  fx::RenderJob wrong_settings(renderer, other);
  EXPECT_THROW(wrong_settings.resume(checkpoint), std::invalid_argument);
  renderer.set_param("u_scale", {1.5});
  fx::RenderJob wrong_param(renderer, settings);
  EXPECT_THROW(wrong_param.resume(checkpoint), std::invalid_argument);
}

TEST(RenderCheckpoint, DamagedFilesAreRefused) {
  EXPECT_THROW(fx::decode_checkpoint("hello"), std::invalid_argument);
  fx::RenderCheckpoint c;
  c.image = fx::Image(4, 4);
  c.pending.push_back({0, 0, 4, 4});
  const std::string good = fx::encode_checkpoint(c);
  EXPECT_EQ(fx::decode_checkpoint(good).pending.size(), 1u);
  EXPECT_THROW(fx::decode_checkpoint(good.substr(0, good.size() - 1)), std::invalid_argument);
  EXPECT_THROW(fx::decode_checkpoint(good + "x"), std::invalid_argument);
  c.pending[0].width = 5;  // outside the image
  EXPECT_THROW(fx::decode_checkpoint(fx::encode_checkpoint(c)), std::invalid_argument);
}

TEST(RenderProgressiveBudget, BudgetedPassesAccumulateTheSameImageAsWholePasses) {
  constexpr int kW = 300, kH = 200, kSamples = 3;  // wider than a 256 tile: several pieces a pass
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(pattern());
  renderer.set_param("u_scale", {1.0});
  renderer.begin_accumulation(kW, kH);
  for (int i = 0; i < kSamples; ++i) renderer.add_sample();
  const fx::Image whole_passes = fx::test::resolve_progressive(renderer, kW, kH);

  renderer.begin_accumulation(kW, kH);
  int calls = 0;
  bool seen_partial = false;
  while (renderer.accumulated_samples() < kSamples) {
    renderer.advance_accumulation(0.0, 0.5, kSamples);  // one piece a call
    seen_partial = seen_partial || (renderer.pass_fraction() > 0.0 && renderer.pass_fraction() < 1.0);
    ++calls;
  }
  EXPECT_TRUE(seen_partial) << "a pass spans several calls";
  EXPECT_GT(calls, kSamples);
  EXPECT_TRUE(identical(fx::test::resolve_progressive(renderer, kW, kH), whole_passes));
  EXPECT_EQ(renderer.advance_accumulation(1.0, 0.5, kSamples), 0.0) << "no work past the cap";
}

TEST(RenderProgressiveBudget, AHalfDonePassResolvesEachPixelToItsOwnMean) {
  constexpr int kW = 300, kH = 200;
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(pattern());
  renderer.set_param("u_scale", {1.0});
  renderer.begin_accumulation(kW, kH);
  renderer.add_sample();
  const fx::Image one = fx::test::resolve_progressive(renderer, kW, kH);
  renderer.add_sample();
  const fx::Image two = fx::test::resolve_progressive(renderer, kW, kH);

  renderer.begin_accumulation(kW, kH);
  renderer.add_sample();
  renderer.advance_accumulation(0.0, 0.5, 2);  // the first piece of pass 2: the top-left tile
  const fx::Image half = fx::test::resolve_progressive(renderer, kW, kH);
  // The first piece covers the top rows from the left: those pixels have 2 samples, the rest 1.
  EXPECT_EQ(half.pixel(0, 0)[0], two.pixel(0, 0)[0]);
  EXPECT_EQ(half.pixel(kW - 1, kH - 1)[0], one.pixel(kW - 1, kH - 1)[0]);
  EXPECT_NE(one.pixel(0, 0)[0], two.pixel(0, 0)[0]) << "the second sample moved that pixel";
}

}  // namespace
