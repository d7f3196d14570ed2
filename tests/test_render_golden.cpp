// Golden images: every example graph rendered small and compared with its reference under
// tests/golden/. Regenerate deliberately with FX_UPDATE_GOLDEN=1 (then look at the images).
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "fx/graph_io.h"
#include "image_compare.h"
#include "render_test_support.h"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> example_graphs() {
  std::vector<fs::path> graphs;
  for (const auto& entry : fs::directory_iterator(fs::path(FX_SOURCE_DIR) / "graphs" / "examples"))
    if (entry.path().extension() == ".json") graphs.push_back(entry.path());
  std::sort(graphs.begin(), graphs.end());
  return graphs;
}

TEST(RenderGolden, EveryExampleMatchesItsReference) {
  const std::vector<fs::path> graphs = example_graphs();
  ASSERT_FALSE(graphs.empty());
  fx::test::gl_context();
  fx::Renderer renderer;
  fx::RenderSettings settings;
  settings.width = 128;
  settings.height = 72;
  settings.samples = 4;
  for (const fs::path& path : graphs) {
    SCOPED_TRACE(path.string());
    const fx::Graph graph = fx::load_graph_file(path, fx::test::builtin_library());
    renderer.set_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Glsl, false}));
    EXPECT_TRUE(fx::test::matches_golden(renderer.render(settings), "example_" + path.stem().string()));
  }
}

TEST(RenderGolden, ToleranceRejectsASlightlyWrongPicture) {
  const fx::Graph graph =
      fx::load_graph_file(fs::path(FX_SOURCE_DIR) / "graphs" / "examples" / "mandelbulb.json", fx::test::builtin_library());
  fx::test::gl_context();
  fx::Renderer renderer;
  renderer.set_shader(fx::generate_shader(graph, fx::test::builtin_library(), {fx::Target::Glsl, false}));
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
