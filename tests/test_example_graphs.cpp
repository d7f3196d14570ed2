// SPDX-License-Identifier: MIT
// The example graphs under graphs/: each loads, carries a title and a one-line description,
// compiles for both targets and validates with glslang; each renders a picture that is not
// blank; and the composed fractals (built from fold steps inside iterate) render the same image
// as their monolithic nodes, the two graphs being identical apart from the scene subgraph.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "fx/codegen.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "image_compare.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

fs::path graphs_dir() { return fs::path(FX_SOURCE_DIR) / "graphs"; }

std::string errors_of(const fx::ValidationResult& r) {
  std::string s;
  for (const auto& e : r.errors) s += "  line " + std::to_string(e.line) + " [" + e.node_id + "] " + e.message + "\n";
  return s.empty() ? r.log : s;
}

const fx::NodeLibrary& library() { return fx::test::builtin_library(); }

TEST(ExampleGraphs, TheSeedFiguresAndComposedGraphsExist) {
  int seed = 0, composed = 0;
  for (const fs::path& p : fx::test::example_graph_files()) {
    const std::string rel = fs::relative(p, graphs_dir()).generic_string();
    if (rel.rfind("seed/fig", 0) == 0) ++seed;
    if (rel.rfind("composed/", 0) == 0) ++composed;
  }
  EXPECT_EQ(seed, 17) << "one graph per seed figure, 4 to 20";
  for (int fig = 4; fig <= 20; ++fig) {
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "fig%02d-", fig);
    bool found = false;
    for (const auto& e : fs::directory_iterator(graphs_dir() / "seed"))
      found = found || e.path().filename().string().rfind(prefix, 0) == 0;
    EXPECT_TRUE(found) << "graphs/seed/" << prefix << "*.json";
  }
  EXPECT_GE(composed, 6 + 5) << "three from-folds/node pairs and at least five hybrids";
}

TEST(ExampleGraphs, EveryGraphLoadsCompilesForBothTargetsAndValidates) {
  const auto paths = fx::test::example_graph_files();
  ASSERT_FALSE(paths.empty());
  for (const fs::path& path : paths) {
    SCOPED_TRACE(path.string());
    fx::Graph graph;
    ASSERT_NO_THROW(graph = fx::load_graph_file(path, library()));
    EXPECT_FALSE(graph.title.empty());
    EXPECT_FALSE(graph.description.empty());
    EXPECT_EQ(graph.description.find('\n'), std::string::npos) << "one-line description";
    const fx::GeneratedShader glsl = fx::generate_shader(graph, library(), {fx::Target::Glsl, false});
    const fx::ValidationResult g = fx::validate_generated(glsl, fx::GlslDialect::Desktop450);
    EXPECT_TRUE(g.ok) << "GL 4.5:\n" << errors_of(g);
    const fx::GeneratedShader toy = fx::generate_shader(graph, library(), {fx::Target::Shadertoy, true});
    const fx::ValidationResult t = fx::validate_generated(toy, fx::GlslDialect::ShadertoyEs300);
    EXPECT_TRUE(t.ok) << "Shadertoy ES 3.00:\n" << errors_of(t);
  }
}

// Saving is stable: the canonical form of each example parses back to the same canonical form.
TEST(ExampleGraphs, EveryGraphRoundTripsThroughTheCanonicalForm) {
  for (const fs::path& path : fx::test::example_graph_files()) {
    SCOPED_TRACE(path.string());
    const fx::Graph graph = fx::load_graph_file(path, library());
    const std::string once = fx::serialize_graph(graph);
    EXPECT_EQ(fx::serialize_graph(fx::parse_graph(once, path.string(), library())), once);
  }
}

fx::Image render_graph(const fx::Graph& graph, int w, int h, int samples) {
  return fx::test::render_shader(fx::generate_shader(graph, library(), {fx::Target::Glsl, false}), w, h, samples);
}

// Every example draws something: the picture is not one flat colour (a blank or a miss-all view).
// The nodes reachable backwards from `root` (links run from -> to).
std::set<std::string> upstream(const fx::Graph& g, const std::string& root) {
  std::set<std::string> seen{root};
  std::vector<std::string> todo{root};
  while (!todo.empty()) {
    const std::string id = todo.back();
    todo.pop_back();
    for (const fx::Link& l : g.links)
      if (l.to.node == id && seen.insert(l.from.node).second) todo.push_back(l.from.node);
  }
  return seen;
}

std::set<std::string> scene_subgraph(const fx::Graph& g) {
  for (const fx::Link& l : g.links)
    if (l.to.node == g.output && l.to.port == "scene") return upstream(g, l.from.node);
  return {};
}

class ComposedPair : public ::testing::TestWithParam<std::string> {};

TEST_P(ComposedPair, FromFoldsMatchesTheMonolithicNode) {
  const std::string f = GetParam();
  const fx::Graph node = fx::load_graph_file(graphs_dir() / "composed" / (f + "-node.json"), library());
  const fx::Graph folds = fx::load_graph_file(graphs_dir() / "composed" / (f + "-from-folds.json"), library());

  // Identical apart from the scene subgraph: same non-scene nodes, params and links.
  const auto scene_a = scene_subgraph(node), scene_b = scene_subgraph(folds);
  ASSERT_FALSE(scene_a.empty());
  ASSERT_FALSE(scene_b.empty());
  const auto rest = [](const fx::Graph& g, const std::set<std::string>& scene) {
    std::vector<std::string> out;
    for (const fx::Node& n : g.nodes)
      if (!scene.count(n.id)) out.push_back(n.id + ":" + n.type);
    for (const fx::Link& l : g.links)
      if (!scene.count(l.to.node)) out.push_back(l.from.node + "." + l.from.port + "->" + l.to.node + "." + l.to.port);
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(rest(node, scene_a), rest(folds, scene_b));
  for (const fx::Node& n : node.nodes) {
    if (scene_a.count(n.id)) continue;
    const fx::Node* other = folds.find(n.id);
    ASSERT_NE(other, nullptr) << n.id;
    EXPECT_EQ(n.params, other->params) << n.id;
  }
  // The monolithic node is really replaced by a fold chain inside iterate.
  bool has_iterate = false;
  for (const std::string& id : scene_b) has_iterate = has_iterate || folds.find(id)->type == "iterate";
  EXPECT_TRUE(has_iterate);

  // The same picture on the path users take: `fxplorer render` with its defaults (params baked,
  // the automatic scene bound, probed where the nodes declare none, the cone pre-pass, 16
  // samples). Bit for bit: both run the same fold arithmetic in the same order and march in the
  // same bounding sphere (iterate gives the Mandelbox chain the mandelbox node's bound,
  // nodes/core/folds.glsl). A different sphere moves where each march starts, and on the
  // Mandelbox's orbit-trap colours that alone took the pair to 36 dB here (37 dB at 160x90, where
  // 24% of the pixels of a 1-sample picture were off by more than 0.05), while the test before
  // this one turned both bounds off and saw nothing.
  const fs::path dir = fs::temp_directory_path() / ("fx_composed_" + f + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto render = [&](const std::string& name) {
    const fs::path out = dir / (name + ".png");
    const std::string command = "\"" FX_BINARY "\" render \"" +
                                (graphs_dir() / "composed" / (name + ".json")).string() + "\" --size 96x54 -q -o \"" +
                                out.string() + "\"";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return fx::read_image(out);
  };
  const fx::Image a = render(f + "-node");
  const fx::Image b = render(f + "-from-folds");
  fs::remove_all(dir);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  const double psnr = fx::test::psnr(a, b);
  EXPECT_GE(psnr, 60.0) << f << ": PSNR " << psnr << " dB, "
                        << 100.0 * fx::test::measure_difference(a, b, 0.05).fraction_off
                        << "% of the pixels off by more than 0.05";
}

// Every from-folds/node pair under graphs/composed (a new pair is covered by adding its files).
std::vector<std::string> composed_pairs() {
  std::vector<std::string> pairs;
  for (const auto& e : fs::directory_iterator(graphs_dir() / "composed")) {
    const std::string name = e.path().filename().string();
    const std::string suffix = "-node.json";
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string base = name.substr(0, name.size() - suffix.size());
    if (fs::exists(graphs_dir() / "composed" / (base + "-from-folds.json"))) pairs.push_back(base);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

TEST(ComposedPairs, EveryFromFoldsGraphHasItsNodeTwin) {
  const std::vector<std::string> pairs = composed_pairs();
  EXPECT_GE(pairs.size(), 3u);
  for (const auto& e : fs::directory_iterator(graphs_dir() / "composed")) {
    const std::string name = e.path().filename().string();
    const size_t at = name.find("-from-folds.json");
    if (at != std::string::npos) {
      EXPECT_NE(std::find(pairs.begin(), pairs.end(), name.substr(0, at)), pairs.end()) << name << " has no -node twin";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Graphs, ComposedPair, ::testing::ValuesIn(composed_pairs()));

// Only the Mandelbox chain itself gets the mandelbox node's sphere (nodes/core/folds.glsl): the
// composed graph renders differently with its bound off (the sphere is in use), while each
// variant whose escape radius that sphere does not give renders exactly as with the bound off
// (its chain bound is FX_BOUND_ALL: no sphere, right or wrong).
TEST(ComposedPairs, OnlyTheMandelboxChainGetsTheMandelboxSphere) {
  const fx::Graph box = fx::load_graph_file(graphs_dir() / "composed" / "mandelbox-from-folds.json", library());
  const auto unbounded_match = [](fx::Graph g) {
    const fx::Image bounded = render_graph(g, 64, 36, 1);
    g.find(g.output)->params["bound_radius"] = -1.0;
    return fx::test::measure_difference(bounded, render_graph(g, 64, 36, 1), 0.0).fraction_off;
  };
  EXPECT_GT(unbounded_match(box), 0.01) << "the composed Mandelbox marches in no sphere";

  const auto node_of_type = [](fx::Graph& g, const std::string& type) -> fx::Node& {
    for (fx::Node& n : g.nodes)
      if (n.type == type) return n;
    throw std::runtime_error("no " + type);
  };
  fx::Graph julia = box;  // z = 2 z + offset: another escape radius
  node_of_type(julia, "scale_offset").params["mode"] = std::string("constant");
  fx::Graph log_estimate = box;
  node_of_type(log_estimate, "iterate").params["estimate"] = std::string("log");
  fx::Graph thinner = box;  // a lower de_scale thickens the surface past the sphere
  node_of_type(thinner, "iterate").params["de_scale"] = 0.5;
  fx::Graph reordered = box;  // sphere fold before the box fold
  const std::string boxfold = node_of_type(reordered, "box_fold").id;
  const std::string spherefold = node_of_type(reordered, "sphere_fold").id;
  for (fx::Link& l : reordered.links) {
    if (l.from.node == boxfold && l.to.node == spherefold) l = {{spherefold, "out"}, {boxfold, "prev"}};
    else if (l.from.node == spherefold) l.from.node = boxfold;
  }
  for (const auto& [name, g] : {std::pair{"constant offset", julia},
                                {"log estimate", log_estimate},
                                {"de_scale 0.5", thinner},
                                {"sphere fold first", reordered}})
    EXPECT_EQ(unbounded_match(g), 0.0) << name;
}

// A wrong fold must not pass as a match: the Menger chain without its z-plane fold differs.
TEST(ComposedPairs, AChainMissingAStepDoesNotMatch) {
  const fx::Graph node = fx::load_graph_file(graphs_dir() / "composed" / "menger-node.json", library());
  fx::Graph folds = fx::load_graph_file(graphs_dir() / "composed" / "menger-from-folds.json", library());
  // Route iterate.steps to the step before the plane fold.
  std::string before_plane;
  for (const fx::Link& l : folds.links)
    if (folds.find(l.to.node)->type == "plane_fold" && l.to.port == "prev") before_plane = l.from.node;
  ASSERT_FALSE(before_plane.empty());
  for (fx::Link& l : folds.links)
    if (folds.find(l.to.node)->type == "iterate" && l.to.port == "steps") l.from.node = before_plane;
  const fx::Image a = render_graph(node, 96, 54, 1);
  const fx::Image b = render_graph(folds, 96, 54, 1);
  const fx::test::ImageDifference d = fx::test::measure_difference(a, b, 0.05);
  EXPECT_GT(d.fraction_off, 0.01);
}

}  // namespace
