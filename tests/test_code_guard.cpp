// SPDX-License-Identifier: MIT
// A shared graph's code node cannot hang the GPU or go silent (docs/code-node.md, "What a shared
// graph's code can and cannot do"): each loop form that never ends renders in bounded time with
// its guard's flag naming the node, the picture drawn past the loop; `render` says so and exits
// 1; arrays over the cap and clashing top-level code are glslang errors at the body line. How each
// loop form is rewritten and directives refused: tests/core/test_code_guard.cpp.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "code_node_scene.h"
#include "fx/code_node.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/image_io.h"
#include "render_cli_test.h"
#include "render_test_support.h"

namespace {

using fx::test::builtin_library;
using fx::test::kCodeSphere;
using fx::test::replace;
using fx::test::scene;

const std::string kSphereBody = R"(return Sdf(length(p) - $radius, fx_trap_update(fx_trap_init(), p));\n)";

fx::Graph with_body(const std::string& body) {
  return fx::parse_graph(replace(scene(kCodeSphere), kSphereBody, body), "g.json", builtin_library());
}

struct Drawn {
  fx::Image image;
  std::vector<fx::LoopGuardHit> hits;
};

Drawn draw(const fx::Graph& graph, int width = 24, int height = 16) {
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(fx::generate_shader(graph, builtin_library(), {fx::Target::Glsl, true}));
  fx::RenderSettings settings;
  settings.width = width;
  settings.height = height;
  Drawn drawn;
  drawn.image = renderer.render(settings);
  drawn.hits = renderer.loop_guard_hits();
  return drawn;
}

size_t lit_pixels(const fx::Image& image) {
  size_t n = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4) n += image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2] > 0.05f;
  return n;
}

TEST(CodeGuard, EveryLoopFormThatNeverEndsIsCutAndNamesItsNode) {
  const Drawn reference = draw(fx::parse_graph(scene(kCodeSphere), "g.json", builtin_library()));
  ASSERT_TRUE(reference.hits.empty());
  ASSERT_GT(lit_pixels(reference.image), 40u);
  for (const std::string loop :
       {R"(for(;;){}\n)", R"(while (true) {}\n)", R"(float d = 0.0;\ndo { d += 1.0; } while (true);\n)",
        R"(float d = 0.0;\nfor (int i = 0; i < 1000000000; i++) d += 1e-9;\n)",
        R"(for (int i = 0; i < 4; i++)\n  for (int j = 0; ; j++) continue;\n)"}) {
    SCOPED_TRACE(loop);
    const auto t0 = std::chrono::steady_clock::now();
    const Drawn drawn = draw(with_body(loop + kSphereBody));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
    EXPECT_EQ(drawn.hits, (std::vector<fx::LoopGuardHit>{{"ball", false}}));
    // Never a silent black picture: past the cut loop the body returns its sphere.
    EXPECT_EQ(lit_pixels(drawn.image), lit_pixels(reference.image));
  }
}

TEST(CodeGuard, ALoopThatEndsByItselfDrawsAsWithoutTheGuard) {
  const Drawn reference = draw(fx::parse_graph(scene(kCodeSphere), "g.json", builtin_library()));
  const Drawn looped = draw(with_body(R"(float r = 0.0;\nfor (int i = 0; i < 10; i++) r += 0.1 * $radius;\n)"
                                      R"(return Sdf(length(p) - r, fx_trap_update(fx_trap_init(), p));\n)"));
  EXPECT_TRUE(looped.hits.empty());
  ASSERT_EQ(looped.image.rgba.size(), reference.image.rgba.size());
  size_t differing = 0;
  for (size_t i = 0; i < looped.image.rgba.size(); ++i)
    differing += std::abs(looped.image.rgba[i] - reference.image.rgba[i]) > 1e-3f;
  EXPECT_EQ(differing, 0u);
}

std::vector<std::string> glslang_errors(const fx::Graph& graph, fx::Target target = fx::Target::Glsl) {
  const fx::GeneratedShader shader = fx::generate_shader(graph, builtin_library(), {target});
  std::vector<std::string> out;
  for (const fx::Diagnostic& d : fx::shader_error_diagnostics(shader, fx::validate_generated(shader), "g.json"))
    out.push_back(d.to_string());
  return out;
}

TEST(CodeGuard, ArraysOverTheCapAreRefusedAtTheirBodyLine) {
  const std::string use =
      R"(a[0] = 1.0;\nreturn Sdf(length(p) - $radius + a[0] * 0.0, fx_trap_update(fx_trap_init(), p));\n)";
  EXPECT_EQ(glslang_errors(with_body(R"(float a[100000000];\n)" + use)),
            std::vector<std::string>{"g.json: node 'ball': (code) body line 2: 'a' holds 100000000 elements; an array "
                                     "in a shader holds at most 4096"});
  // Dimensions multiply, struct members count, sizes may be constant expressions; every target.
  for (fx::Target target : {fx::Target::Glsl, fx::Target::Shadertoy, fx::Target::Web}) {
    EXPECT_EQ(
        glslang_errors(
            with_body(
                R"(const int n = 64;\nfloat a[n][n * 2];\na[0][0] = 1.0;\nreturn Sdf(length(p) - $radius + a[0][0] * 0.0, fx_trap_update(fx_trap_init(), p));\n)"),
            target)
            .size(),
        1u);
    EXPECT_EQ(
        glslang_errors(
            with_body(
                R"(struct S { float v[100]; };\nS a[100];\na[0].v[0] = 1.0;\nreturn Sdf(length(p) - $radius + a[0].v[0] * 0.0, fx_trap_update(fx_trap_init(), p));\n)"),
            target)
            .front(),
        "g.json: node 'ball': (code) body line 3: 'a' holds 10000 elements; an array in a shader holds at most 4096");
  }
  EXPECT_TRUE(glslang_errors(with_body(R"(float a[4096];\n)" + use)).empty());
  // Whoever builds the program checks it (render, thumbnails, the viewer), not only `check`.
  fx::test::gl_context();
  fx::Renderer renderer;
  try {
    renderer.set_shader(fx::generate_shader(with_body(R"(float a[100000000];\n)" + use), builtin_library()));
    ADD_FAILURE() << "the driver was given an array of 1e8 floats";
  } catch (const fx::ShaderBuildError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    EXPECT_EQ(e.diagnostics().front().node_id, "ball");
    EXPECT_NE(e.diagnostics().front().message.find("body line 2: 'a' holds 100000000 elements"), std::string::npos);
  }
}

TEST(CodeGuard, ASecondMainIsReportedAtTheBodyLine) {
  // Text that closes the node's function early reaches the top level: its errors are still the
  // node's, at the body line.
  const std::vector<std::string> errors =
      glslang_errors(with_body(R"(return Sdf(length(p), fx_trap_update(fx_trap_init(), p));\n}\nvoid main() {\n)"));
  ASSERT_FALSE(errors.empty());
  for (const std::string& e : errors) EXPECT_TRUE(e.starts_with("g.json: node 'ball': (code) body line ")) << e;
}

class CodeGuardCli : public fx::test::RenderCliTest {};

TEST_F(CodeGuardCli, RenderWarnsNamingTheNodeAndExitsOne) {
  const std::string graph =
      (std::filesystem::path(FX_SOURCE_DIR) / "tests/fuzz/regressions/graph/code-body-unbounded-loops.json").string();
  const std::string out = path("out.png").string();
  const fx::test::CliOutcome rendered = fxplorer("render " + graph + " -o " + out + " --size 24x16 -q");
  EXPECT_EQ(rendered.code, 1) << rendered.err;
  EXPECT_EQ(rendered.err, graph + ": node 'ball': a loop ran past 32768 iterations; the picture is cut short\n");
  // The picture is written, and it is the sphere, not black.
  ASSERT_TRUE(std::filesystem::exists(out));
  EXPECT_GT(lit_pixels(fx::read_image(out)), 40u);
  // `check` has nothing to say: the loops compile; the guard is what bounds them.
  EXPECT_EQ(fxplorer("check " + graph).code, 0);
}

TEST_F(CodeGuardCli, CheckRefusesAHugeArrayAtItsBodyLine) {
  std::string json = replace(
      scene(kCodeSphere), kSphereBody,
      R"(float a[100000000];\na[0] = 1.0;\nreturn Sdf(length(p) - a[0], fx_trap_update(fx_trap_init(), p));\n)");
  const std::string file = graph_file("g.json", json);
  const fx::test::CliOutcome checked = fxplorer("check " + file);
  EXPECT_EQ(checked.code, 2);
  EXPECT_NE(checked.err.find(file + ": node 'ball': [glsl] (code) body line 2: 'a' holds 100000000 elements"),
            std::string::npos)
      << checked.err;
  const fx::test::CliOutcome rendered = fxplorer("render " + file + " -o " + path("a.png").string() + " --size 8x8 -q");
  EXPECT_EQ(rendered.code, 2) << rendered.err;
  EXPECT_FALSE(std::filesystem::exists(path("a.png")));
}

}  // namespace
