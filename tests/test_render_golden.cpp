// SPDX-License-Identifier: MIT
// Golden images: every graph under graphs/ rendered small and compared with its reference under
// tests/golden/. Regenerate deliberately with FX_UPDATE_GOLDEN=1 (then look at the images).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "fx/graph_io.h"
#include "image_compare.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

// A picture with no contrast (all black, all background) would make a golden test pass nothing.
::testing::AssertionResult has_contrast(const fx::Image& image) {
  double sum = 0.0, sum2 = 0.0;
  const int n = image.width * image.height;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* px = image.pixel(x, y);
      const double l = (px[0] + px[1] + px[2]) / 3.0;
      if (!std::isfinite(l)) return ::testing::AssertionFailure() << "non-finite pixel at " << x << "," << y;
      sum += l;
      sum2 += l * l;
    }
  const double mean = sum / n;
  const double deviation = std::sqrt(std::max(sum2 / n - mean * mean, 0.0));
  if (deviation > 0.01) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "flat picture: mean " << mean << ", deviation " << deviation;
}

// "graphs/seed/fig04-silhouette.json" -> "seed-fig04-silhouette".
TEST(RenderGolden, EveryExampleMatchesItsReference) {
  const std::vector<fs::path> graphs = fx::test::example_graph_files();
  ASSERT_GE(graphs.size(), 25u);
  fx::test::gl_context();
  fx::Renderer renderer;
  fx::RenderSettings settings;
  settings.width = 96;
  settings.height = 54;
  settings.samples = 2;
  for (const fs::path& path : graphs) {
    SCOPED_TRACE(path.string());
    const fx::Graph graph = fx::load_graph_file(path, fx::test::builtin_library());
    // glsl-live (enums constants, as the viewer draws): a path integrator or a debug view that a graph
    // does not choose is left out of its shader, so each compiles and draws in a fraction of the time.
    renderer.set_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::GlslLive, false}));
    const fx::Image image = renderer.render(settings);
    EXPECT_TRUE(has_contrast(image));
    EXPECT_TRUE(fx::test::matches_golden(image, fx::test::example_golden_name(path)));
  }
}

TEST(RenderGolden, ToleranceRejectsASlightlyWrongPicture) {
  const fx::Graph graph = fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "graphs" / "examples" / "mandelbulb.json",
                                              fx::test::builtin_library());
  fx::test::gl_context();
  fx::Renderer renderer;
  // glsl-live (enums constants, as the viewer draws): a path integrator or a debug view that a graph
  // does not choose is left out of its shader, so each compiles and draws in a fraction of the time.
  renderer.set_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::GlslLive, false}));
  fx::RenderSettings settings;
  settings.width = 128;
  settings.height = 72;
  settings.samples = 4;
  const fx::Image right = renderer.render(settings);
  // A 5% zoom: the kind of mistake (camera, projection) a golden test exists to catch.
  ASSERT_TRUE(renderer.set_param("u_" + graph.output + "_fov", {57.0}));
  EXPECT_FALSE(fx::test::images_similar(renderer.render(settings), right, "deliberately_wrong"));
}

}  // namespace
