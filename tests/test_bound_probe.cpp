// SPDX-License-Identifier: MIT
// The probed scene bound (fx/bound_probe.h, issue 12): where no node declares a bound, shells of
// field samples on the GPU give a sphere that holds the surface (a known answer: a code sphere
// without "bound"), refuse fields that are near everywhere (a plane, a repetition), keep the hit
// mask of every composed and bench scene, and reach what `fxplorer compile --target shadertoy`
// and `fxplorer render` write. The arithmetic is tested without GL in tests/core/test_scene_bound.cpp.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <regex>

#include "code_node_scene.h"
#include "fx/bound_probe.h"
#include "render_cli_test.h"
#include "render_test_support.h"

namespace {

namespace fs = std::filesystem;

fx::Graph parse(const std::string& json) { return fx::parse_graph(json, "probe.json", fx::test::builtin_library()); }

// A code sphere of radius 1.1 whose node declares no bound.
std::string unbounded_code_sphere() {
  return fx::test::scene(fx::test::replace(fx::test::kCodeSphere, R"x("bound": "vec4(0.0, 0.0, 0.0, $radius)",)x", ""));
}

fx::ProbedBound probe(const fx::Graph& graph) {
  fx::test::gl_context();
  return fx::probe_scene_bound(graph, fx::test::builtin_library());
}

TEST(BoundProbe, ACodeSphereWithoutABoundComesBackJustAboveItsRadius) {
  const fx::ProbedBound b = probe(parse(unbounded_code_sphere()));
  ASSERT_EQ(b.kind, fx::ProbedBound::Kind::Probed) << b.line();
  EXPECT_GE(b.radius, 1.1);
  EXPECT_LE(b.radius, 1.1 + 0.05);
  EXPECT_GE(b.shells, 2);  // the first shell, 50 out, leaves a chord margin a second one removes
  EXPECT_NE(b.line().find("bound: probed, radius 1.1"), std::string::npos) << b.line();
  // With the bound declared, or the probe off, nothing is probed.
  EXPECT_EQ(probe(parse(fx::test::scene(fx::test::kCodeSphere))).kind, fx::ProbedBound::Kind::Automatic);
  fx::test::gl_context();
  EXPECT_EQ(fx::probe_scene_bound(parse(unbounded_code_sphere()), fx::test::builtin_library(), false).kind,
            fx::ProbedBound::Kind::Unbounded);
}

TEST(BoundProbe, APlaneOrARepetitionStaysUnbounded) {
  const std::string plane = R"({"format": "fxplorer-graph", "version": 1, "output": "render", "nodes": [
    {"id": "floor", "type": "plane"}, {"id": "ball", "type": "sphere"}, {"id": "both", "type": "union"},
    {"id": "render", "type": "render", "params": {"camera_position": [0, 1, -5]}}],
    "links": [{"from": "floor.out", "to": "both.a"}, {"from": "ball.out", "to": "both.b"},
              {"from": "both.out", "to": "render.scene"}]})";
  const fx::ProbedBound p = probe(parse(plane));
  EXPECT_EQ(p.kind, fx::ProbedBound::Kind::Unbounded) << p.line();
  EXPECT_NE(p.line().find("a plane, a repetition"), std::string::npos) << p.line();
  const std::string repeated = R"({"format": "fxplorer-graph", "version": 1, "output": "render", "nodes": [
    {"id": "ball", "type": "sphere", "params": {"radius": 0.3}}, {"id": "grid", "type": "repeat"},
    {"id": "render", "type": "render", "params": {"camera_position": [0, 1, -5]}}],
    "links": [{"from": "ball.out", "to": "grid.in"}, {"from": "grid.out", "to": "render.scene"}]})";
  const fx::ProbedBound r = probe(parse(repeated));
  EXPECT_EQ(r.kind, fx::ProbedBound::Kind::Unbounded) << r.line();
}

// debug = hit as a constant (glsl-live, as the march-settings tests draw it): quick to compile.
fx::Image hit_mask(fx::Graph graph) {
  graph.find(graph.output)->params["debug"] = std::string("hit");
  const fx::GeneratedShader shader =
      fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::GlslLive, false});
  return fx::test::render_shader(shader, 96, 54, 1);
}

TEST(BoundProbe, KeepsTheHitMaskOfEveryComposedAndBenchScene) {
  std::vector<fs::path> files;
  for (const char* dir : {"bench/scenes", "graphs/composed"})
    for (const auto& e : fs::directory_iterator(fs::path(FX_SOURCE_DIR) / dir))
      if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  int probed = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const fx::Graph graph = fx::load_graph_file(file, fx::test::builtin_library());
    fx::Graph bounded = graph;
    fx::test::gl_context();
    const fx::ProbedBound b = fx::apply_probed_bound(bounded, fx::test::builtin_library());
    if (b.kind != fx::ProbedBound::Kind::Probed) continue;
    ++probed;
    fx::Graph unbounded = graph;
    unbounded.find(unbounded.output)->params["bound_radius"] = -1.0;
    const fx::Image a = hit_mask(bounded), o = hit_mask(unbounded);
    int agree = 0, hits = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        agree += (a.pixel(x, y)[0] > 0.5f) == (o.pixel(x, y)[0] > 0.5f);
        hits += o.pixel(x, y)[0] > 0.5f;
      }
    EXPECT_GE(double(agree) / (a.width * a.height), 0.995) << b.line();
    EXPECT_GT(hits, 0) << "a scene the probe bounded shows nothing";
  }
  // twisted_box, bulb_box_hybrid and the composed hybrids built from fold steps.
  EXPECT_GE(probed, 8);
}

// `fxplorer compile --target shadertoy` (the light binary hands a graph that needs a probe to
// fxplorer-gl) writes what the probe gives in process; --no-probe-bound the unprobed shader.
class BoundProbeCli : public fx::test::RenderCliTest {};

TEST_F(BoundProbeCli, CompileForShadertoyCarriesTheProbedRadius) {
  const fs::path twisted = fs::path(FX_SOURCE_DIR) / "bench/scenes/twisted_box.json";
  const fx::Graph graph = fx::load_graph_file(twisted, fx::test::builtin_library());
  fx::Graph bounded = graph;
  fx::test::gl_context();
  const fx::ProbedBound b = fx::apply_probed_bound(bounded, fx::test::builtin_library());
  ASSERT_EQ(b.kind, fx::ProbedBound::Kind::Probed);
  EXPECT_LT(b.radius, 12.0);
  const fx::GeneratedShader expected =
      fx::generate_shader(bounded, fx::test::builtin_library(), {fx::Target::Shadertoy, true});
  std::smatch baked;
  ASSERT_TRUE(std::regex_search(expected.source, baked, std::regex("const float u_render_bound_radius = ([0-9.]+);")));
  EXPECT_NEAR(std::stod(baked[1].str()), b.radius, 1e-6 * b.radius);

  const fx::test::CliOutcome with =
      fxplorer("compile \"" + twisted.string() + "\" --target shadertoy -o \"" + path("probed.glsl").string() + "\"");
  EXPECT_EQ(with.code, 0) << with.err;
  EXPECT_EQ(with.err, "");
  EXPECT_EQ(fx::test::read_file_bytes(path("probed.glsl")), expected.source);

  const fx::test::CliOutcome without =
      fxplorer("compile \"" + twisted.string() + "\" --target shadertoy --no-probe-bound -o \"" +
               path("plain.glsl").string() + "\"");
  EXPECT_EQ(without.code, 0) << without.err;
  EXPECT_EQ(fx::test::read_file_bytes(path("plain.glsl")),
            fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Shadertoy, true}).source);

  // --params says where the bound came from.
  const fx::test::CliOutcome params = fxplorer("compile \"" + twisted.string() +
                                               "\" --target shadertoy --params -o \"" + path("p.glsl").string() + "\"");
  EXPECT_NE(params.err.find("bound: probed, radius "), std::string::npos) << params.err;
}

// A light fxplorer with no fxplorer-gl beside it: one note, and the shader without the probe.
TEST_F(BoundProbeCli, WithoutTheGlExecutableCompileNotesItAndWritesTheUnboundedShader) {
  const fs::path twisted = fs::path(FX_SOURCE_DIR) / "bench/scenes/twisted_box.json";
  fs::copy_file(FX_BINARY, path("fxplorer"));
  const std::string command = "\"" + path("fxplorer").string() + "\" compile \"" + twisted.string() +
                              "\" --target shadertoy -o \"" + path("alone.glsl").string() + "\" 2> \"" +
                              path("err.txt").string() + "\"";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const std::string err = fx::test::read_file_bytes(path("err.txt"));
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.rfind(twisted.string() + ": note: no GL context for the bound probe (cannot start ", 0), 0u) << err;
  EXPECT_NE(err.find("the shader marches unbounded"), std::string::npos) << err;
  const fx::Graph graph = fx::load_graph_file(twisted, fx::test::builtin_library());
  EXPECT_EQ(fx::test::read_file_bytes(path("alone.glsl")),
            fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Shadertoy, true}).source);
}

TEST_F(BoundProbeCli, ABadGraphIsStillOneLineAndExitTwo) {
  // An iterate chain (it would need a probe) with a misspelt param: refused before any GL.
  const std::string bad = graph_file("bad.json", R"({"format": "fxplorer-graph", "version": 1, "output": "render",
    "nodes": [{"id": "step", "type": "box_fold"}, {"id": "chain", "type": "iterate", "params": {"iteratons": 3}},
              {"id": "render", "type": "render"}],
    "links": [{"from": "step.out", "to": "chain.steps"}, {"from": "chain.out", "to": "render.scene"}]})");
  for (const std::string& command :
       {"compile \"" + bad + "\" --target shadertoy -o \"" + path("x.glsl").string() + "\"",
        "render \"" + bad + "\" -o \"" + path("x.png").string() + "\" --size 16x16"}) {
    SCOPED_TRACE(command);
    const fx::test::CliOutcome out = fxplorer(command);
    EXPECT_EQ(out.code, 2);
    EXPECT_EQ(std::count(out.err.begin(), out.err.end(), '\n'), 1) << out.err;
    EXPECT_NE(out.err.find("bad.json"), std::string::npos) << out.err;
    EXPECT_NE(out.err.find("iteratons"), std::string::npos) << out.err;
  }
  EXPECT_FALSE(fs::exists(path("x.glsl")));
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(BoundProbeCli, RenderBenchSaysWhereTheBoundCameFrom) {
  const fs::path twisted = fs::path(FX_SOURCE_DIR) / "bench/scenes/twisted_box.json";
  const fs::path out = path("bench.txt");
  const auto run = [&](const std::string& extra) {
    const std::string command = "\"" FX_BINARY "\" render \"" + twisted.string() +
                                "\" --bench 1 --size 32x18 --samples 1 " + extra + " > \"" + out.string() + "\" 2>&1";
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    return fx::test::read_file_bytes(out);
  };
  EXPECT_TRUE(std::regex_search(run(""), std::regex("bound: probed, radius [0-9.]+ \\(\\d+ shells")));
  EXPECT_NE(run("--no-probe-bound").find("bound: unbounded (no node declares one; probe off)"), std::string::npos);
}

}  // namespace
