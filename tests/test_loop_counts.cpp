// SPDX-License-Identifier: MIT
// Loop counts the bake does not unroll (issue 12, round 5; the codegen: tests/core/test_loop_counts.cpp):
// every target that bakes validates with the marked counts wrapped, a bad mark in a user node
// file is a warning naming it and `check` exits 2, and the baked picture is the plain bake's.
// (The Shadertoy export's picture: test_render_shadertoy.cpp.)
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "image_compare.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

// The graphs of the repository and the bench scenes, where the shipped marks are used.
std::vector<fs::path> graphs() {
  std::vector<fs::path> out = fx::test::example_graph_files();
  for (const auto& e : fs::directory_iterator(fs::path(FX_SOURCE_DIR) / "bench" / "scenes"))
    if (e.path().extension() == ".json") out.push_back(e.path());
  return out;
}

TEST(LoopCounts, EveryTargetThatBakesValidatesWithTheCountsWrapped) {
  int wrapped = 0;
  for (const fs::path& path : graphs()) {
    const fx::Graph graph = fx::load_graph_file(path, fx::test::builtin_library());
    // The Shadertoy export, the viewer's baked program, `render` (glsl + bake), the mesh export's
    // field sampler, and the remaining targets forced to bake.
    for (fx::Target target : {fx::Target::Shadertoy, fx::Target::GlslBaked, fx::Target::Glsl, fx::Target::Field,
                              fx::Target::Probe, fx::Target::Web}) {
      SCOPED_TRACE(path.string() + " [" + std::string(fx::target_info(target).name) + "]");
      const fx::GeneratedShader shader = fx::generate_shader(graph, fx::test::builtin_library(), {target, true});
      wrapped += shader.source.find("fx_loop_count(") != std::string::npos;
      const fx::ValidationResult r = fx::validate_generated(shader);
      EXPECT_TRUE(r.ok) << r.log;
    }
  }
  EXPECT_GT(wrapped, 50) << "the shipped marks reach the graphs";
}

TEST(LoopCounts, ABadMarkInAUserNodeFileIsNamedAndCheckExitsTwo) {
  const fs::path dir = fs::temp_directory_path() / ("fx_loop_mark_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "counted.glsl") << R"(/* fxnode
{"name": "counted", "category": "primitive", "output": "sdf", "doc": "d",
 "params": [{"name": "n", "type": "int", "default": 2, "min": 1, "max": 8, "loop": "yes", "doc": "d"}]}
*/
//--- instance
return Sdf(length(p) - 1.0, 0.0);
)";
  const std::string command = std::string(FX_BINARY) + " --nodes " + dir.string() + " check " + FX_SOURCE_DIR +
                              "/graphs/examples/mandelbulb.json 2>" + (dir / "err.txt").string() + " >/dev/null";
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream err(dir / "err.txt");
  std::string line;
  std::getline(err, line);
  EXPECT_EQ(line, "warning: " + (dir / "counted.glsl").string() +
                      ":3:84: at /params/0/loop: param 'n': \"loop\" must be true or false, not a string "
                      "(node file skipped)");
  fs::remove_all(dir);
}

// The box scene (a twisted Mandelbox of fold steps, iterate's count marked) drawn by the renderer from the viewer's
// baked program with the counts wrapped and with them plain constants.
TEST(LoopCounts, TheBakedPictureIsThePlainBakesPicture) {
  const fx::Graph graph =
      fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "bench/scenes/twisted_box.json", fx::test::builtin_library());
  fx::CodegenOptions plain{fx::Target::GlslBaked, false};
  plain.opaque_loops = false;
  const fx::GeneratedShader opaque =
      fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::GlslBaked, false});
  const fx::GeneratedShader constant = fx::generate_shader(graph, fx::test::builtin_library(), plain);
  ASSERT_NE(opaque.source.find("fx_loop_count(u_fractal_iterations)"), std::string::npos);
  ASSERT_EQ(constant.source.find("fx_loop_count"), std::string::npos);
  fx::test::gl_context();
  const fx::Image a = fx::test::render_shader(opaque, 160, 90, 1);
  const fx::Image b = fx::test::render_shader(constant, 160, 90, 1);
  const fx::test::ImageDifference d = fx::test::measure_difference(a, b, 1.0 / 255.0);
  EXPECT_LE(d.worst, 1.0 / 255.0) << "at " << d.worst_x << ", " << d.worst_y;
  // Not an empty picture: the box covers a good part of it (the sky is one colour).
  int box = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) box += std::abs(a.pixel(x, y)[0] - a.pixel(0, 0)[0]) > 0.05f;
  EXPECT_GT(box, a.width * a.height / 10);
}

}  // namespace
