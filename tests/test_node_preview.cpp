// SPDX-License-Identifier: MIT
// Node previews (editor/model/node_preview.h): every previewable node of the example graphs
// gets a preview graph that validates, generates and passes glslang; the cache key follows the
// node's upstream params and ignores the rest of the graph; the bulb's preview draws a picture.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fx/codegen.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "model/node_preview.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

using fx::editor::build_node_preview;

const fx::NodeLibrary& library() { return fx::test::builtin_library(); }

fx::Graph example(const std::string& relative) {
  return fx::load_graph_file(std::filesystem::path(FX_SOURCE_DIR) / "graphs" / relative, library());
}

TEST(NodePreview, EveryPreviewableNodeOfTheExamplesValidatesAndGenerates) {
  std::set<fx::PortType> kinds;
  std::set<std::uint64_t> validated;
  for (const auto& path : fx::test::example_graph_files()) {
    const fx::Graph graph = fx::load_graph_file(path, library());
    for (const fx::Node& node : graph.nodes) {
      SCOPED_TRACE(path.filename().string() + ": " + node.id);
      const fx::NodeDef* def = library().find(node.type);
      ASSERT_NE(def, nullptr);
      const auto preview = build_node_preview(graph, library(), node.id);
      const bool previewable =
          def->output == fx::PortType::Sdf || def->output == fx::PortType::Color || def->output == fx::PortType::Fold;
      ASSERT_EQ(preview.has_value(), previewable);
      if (!preview) continue;
      kinds.insert(def->output);
      EXPECT_TRUE(fx::validate_graph(preview->graph, library()).empty()) << fx::serialize_graph(preview->graph);
      // Equal previews share one shader: glslang once per key keeps the test short.
      if (!validated.insert(preview->hash).second) continue;
      const fx::GeneratedShader shader = fx::generate_shader(preview->graph, library(), {fx::Target::Glsl, false});
      EXPECT_TRUE(fx::validate_generated(shader, fx::GlslDialect::Desktop450).ok);
    }
  }
  EXPECT_EQ(kinds.size(), 3u) << "the examples hold sdf, colour and fold nodes";
}

TEST(NodePreview, NodesWithoutAPictureHaveNoPreview) {
  const fx::Graph graph = example("examples/mandelbulb.json");
  EXPECT_FALSE(build_node_preview(graph, library(), "render"));  // the output itself
  EXPECT_FALSE(build_node_preview(graph, library(), "sun"));     // a light
  EXPECT_FALSE(build_node_preview(graph, library(), "nowhere"));
}

TEST(NodePreview, TheKeyFollowsUpstreamParamsOnly) {
  fx::Graph graph = example("composed/mandelbox-from-folds.json");
  // A fold step with a step before it: its key must see that step, not the rest.
  std::string step, before;
  for (const fx::Link& l : graph.links) {
    const fx::Node* to = graph.find(l.to.node);
    if (to && to->type != "iterate" && l.to.port == "prev") step = l.to.node, before = l.from.node;
  }
  ASSERT_FALSE(step.empty());
  const auto base = build_node_preview(graph, library(), step);
  ASSERT_TRUE(base);

  fx::Graph upstream_edit = graph;
  const fx::NodeDef* def = library().find(upstream_edit.find(before)->type);
  ASSERT_FALSE(def->params.empty());
  const fx::ParamDef& p = def->params.front();
  std::vector<double> c = fx::value_components(p.default_value, p.options);
  c[0] = c[0] + (p.has_range && c[0] + 0.25 > p.max ? -0.25 : 0.25);
  upstream_edit.find(before)->params[p.name] = c.size() == 1 ? fx::Value(c[0]) : fx::Value(c);
  EXPECT_NE(build_node_preview(upstream_edit, library(), step)->hash, base->hash) << before << "." << p.name;

  fx::Graph unrelated_edit = graph;
  unrelated_edit.find(graph.output)->params["fov"] = 33.0;
  unrelated_edit.find(step)->position = {999.0, -5.0};  // moving a node is not a change either
  EXPECT_EQ(build_node_preview(unrelated_edit, library(), step)->hash, base->hash);
}

TEST(NodePreview, AFoldStepRunsThroughTheIterateItFeeds) {
  const fx::Graph graph = example("composed/mandelbox-from-folds.json");
  const fx::Node* iterate = nullptr;
  std::string last_step;
  for (const fx::Link& l : graph.links)
    if (const fx::Node* to = graph.find(l.to.node); to && to->type == "iterate") iterate = to, last_step = l.from.node;
  ASSERT_NE(iterate, nullptr);
  const auto preview = build_node_preview(graph, library(), last_step);
  ASSERT_TRUE(preview);
  const fx::Node* copy = preview->graph.find("preview_iterate");
  ASSERT_NE(copy, nullptr);
  EXPECT_EQ(copy->params, iterate->params);
}

double camera_distance(const fx::Graph& preview) {
  const auto& p = std::get<std::vector<double>>(preview.find(preview.output)->params.at("camera_position"));
  return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
}

// The preview camera stands as far as the document's (in steps): orbiting keeps every key, a
// big scene is viewed from further away.
TEST(NodePreview, TheCameraFollowsTheDocumentsViewingDistanceOnly) {
  fx::Graph graph = example("examples/mandelbulb.json");
  const auto base = build_node_preview(graph, library(), "bulb");
  ASSERT_TRUE(base);
  auto& render = graph.find("render")->params;
  const auto& from = std::get<std::vector<double>>(render.at("camera_position"));
  const double r = std::sqrt(from[0] * from[0] + from[1] * from[1] + from[2] * from[2]);
  render["camera_position"] = std::vector<double>{0.0, 0.0, -r};  // orbited
  EXPECT_EQ(build_node_preview(graph, library(), "bulb")->hash, base->hash);
  const fx::Graph box = example("composed/mandelbox-node.json");
  std::string fractal;
  for (const fx::Link& l : box.links)
    if (l.to.port == "scene") fractal = l.from.node;
  EXPECT_GT(camera_distance(build_node_preview(box, library(), fractal)->graph), 2.0 * camera_distance(base->graph));
}

class PreviewPicture : public ::testing::TestWithParam<const char*> {};

// The scene's sdf previews as a lit shape in the frame, not a flat colour (camera inside the
// fractal, or missing it), for a small and a large fractal.
TEST_P(PreviewPicture, TheScenesPreviewIsALitSilhouette) {
  const fx::Graph graph = example(GetParam());
  std::string scene;
  for (const fx::Link& l : graph.links)
    if (l.to.port == "scene") scene = l.from.node;
  const auto preview = build_node_preview(graph, library(), scene);
  ASSERT_TRUE(preview);
  fx::test::gl_context();
  const fx::Image image = fx::test::render_shader(fx::generate_shader(preview->graph, library()), 96, 64, 1);
  double sum = 0, sum2 = 0;
  const double n = image.width * image.height;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* px = image.pixel(x, y);
      const double l = (px[0] + px[1] + px[2]) / 3.0;
      sum += l, sum2 += l * l;
    }
  const double variance = sum2 / n - (sum / n) * (sum / n);
  EXPECT_GT(variance, 0.002) << "flat thumbnail";
  // The corner is the background: the shape sits inside the frame.
  const float* corner = image.pixel(1, 1);
  EXPECT_NEAR(corner[0], image.pixel(94, 62)[0], 0.02);
  EXPECT_NE(image.pixel(48, 32)[0], corner[0]);
}

INSTANTIATE_TEST_SUITE_P(Graphs, PreviewPicture,
                         ::testing::Values("examples/mandelbulb.json", "composed/mandelbox-from-folds.json"));

}  // namespace
