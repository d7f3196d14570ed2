// SPDX-License-Identifier: MIT
// The graph saver: canonical bytes (stable key order and formatting), load -> save -> load is
// the identity, and writes are atomic.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fx/graph_io.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

const fx::NodeLibrary& library() {
  static const fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  return lib;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A fresh, empty folder per test, removed afterwards.
class GraphSaver : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("fx_saver_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignore;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ignore);
    fs::remove_all(dir_, ignore);
  }
  fs::path dir_;
};

void expect_same_graph(const fx::Graph& a, const fx::Graph& b, const std::string& what) {
  EXPECT_EQ(a.title, b.title) << what;
  EXPECT_EQ(a.description, b.description) << what;
  EXPECT_EQ(a.author, b.author) << what;
  EXPECT_EQ(a.generator, b.generator) << what;
  EXPECT_EQ(a.output, b.output) << what;
  ASSERT_EQ(a.nodes.size(), b.nodes.size()) << what;
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].id, b.nodes[i].id) << what;
    EXPECT_EQ(a.nodes[i].type, b.nodes[i].type) << what;
    EXPECT_EQ(a.nodes[i].position, b.nodes[i].position) << what << " node " << a.nodes[i].id;
    EXPECT_EQ(a.nodes[i].params, b.nodes[i].params) << what << " node " << a.nodes[i].id;
  }
  EXPECT_EQ(a.links, b.links) << what;
}

// A graph using every kind of value, awkward numbers and text that needs escaping.
fx::Graph awkward_graph() {
  fx::Graph g;
  g.title = "Bulb \"quoted\" \\ ü — tab\there";
  g.description = "line one\nline two";
  g.author = "";
  g.output = "render";
  fx::Node bulb{"bulb", "mandelbulb", {}, {-12.5, 0.1}};
  bulb.params["power"] = 8.3;
  bulb.params["iterations"] = 12.0;
  bulb.params["trap"] = std::string("shell");
  bulb.params["trap_shape"] = std::vector<double>{0.1, -0.0000001, 1e-7, 7.0};
  fx::Node move{"move", "translate", {}, {1e6, -3}};
  move.params["offset"] = std::vector<double>{1.0 / 3.0, 2.0 / 3.0, -0.7};
  fx::Node sun{"sun", "phong", {}, {0, 400}};
  fx::Node render{"render", "render", {}, {400, 200}};
  render.params["fov"] = 45.25;
  g.nodes = {bulb, move, sun, render};
  g.links = {
      {{"bulb", "out"}, {"move", "in"}}, {{"move", "out"}, {"render", "scene"}}, {{"sun", "out"}, {"render", "light"}}};
  return g;
}

TEST_F(GraphSaver, LoadSaveLoadIsTheIdentity) {
  fx::Graph g = awkward_graph();
  fs::path file = dir_ / "g.json";
  fx::save_graph_file(g, file);
  fx::Graph back = fx::load_graph_file(file, library());
  expect_same_graph(g, back, "awkward graph");
  EXPECT_EQ(fx::serialize_graph(back), fx::test::read_file_bytes(file));
}

// The generator field: kept when a graph has one (after author), absent when it has none, so
// graphs that never met the viewer's save stay byte for byte as they were.
TEST_F(GraphSaver, TheGeneratorIsWrittenOnlyWhenTheGraphNamesOne) {
  fx::Graph g = awkward_graph();
  const std::string without = fx::serialize_graph(g);
  EXPECT_EQ(without.find("generator"), std::string::npos) << without;
  g.generator = "fxplorer 9.8.7";
  const std::string with = fx::serialize_graph(g);
  ASSERT_NE(with.find("\"generator\": \"fxplorer 9.8.7\""), std::string::npos) << with;
  EXPECT_LT(with.find("\"author\""), with.find("\"generator\""));
  EXPECT_LT(with.find("\"generator\""), with.find("\"output\""));
  fs::path file = dir_ / "g.json";
  fx::save_graph_file(g, file);
  expect_same_graph(g, fx::load_graph_file(file, library()), "with a generator");
}

TEST_F(GraphSaver, SavingTwiceGivesTheSameBytes) {
  fs::path a = dir_ / "a.json", b = dir_ / "b.json";
  fx::save_graph_file(awkward_graph(), a);
  fx::save_graph_file(fx::load_graph_file(a, library()), b);
  EXPECT_EQ(fx::test::read_file_bytes(a), fx::test::read_file_bytes(b));
  fx::save_graph_file(fx::load_graph_file(b, library()), a);
  EXPECT_EQ(fx::test::read_file_bytes(a), fx::test::read_file_bytes(b));
  EXPECT_EQ(fx::serialize_graph(awkward_graph()), fx::serialize_graph(awkward_graph()));
}

TEST_F(GraphSaver, CanonicalKeyOrderAndFormatting) {
  const std::string text = fx::serialize_graph(awkward_graph());
  auto at = [&](const std::string& s, size_t from = 0) {
    size_t p = text.find(s, from);
    EXPECT_NE(p, std::string::npos) << s;
    return p;
  };
  // Top level: format, version, title, description, author, output, nodes, links.
  size_t last = 0;
  for (const char* key : {"\"format\"", "\"version\"", "\"title\"", "\"description\"", "\"author\"", "\"output\"",
                          "\"nodes\"", "\"links\""}) {
    size_t p = at(key);
    EXPECT_GE(p, last) << key << " out of order";
    last = p;
  }
  EXPECT_TRUE(text.starts_with("{\n  \"format\": \"fxplorer-graph\",\n  \"version\": 1,\n")) << text.substr(0, 80);
  EXPECT_TRUE(text.ends_with("}\n"));
  // A node: id, type, position, params; params sorted by name whatever order they were set in.
  size_t node = at("\"id\": \"bulb\"");
  EXPECT_LT(node, at("\"type\": \"mandelbulb\"", node));
  EXPECT_LT(at("\"type\": \"mandelbulb\"", node), at("\"position\"", node));
  EXPECT_LT(at("\"position\"", node), at("\"params\"", node));
  EXPECT_LT(at("\"iterations\"", node), at("\"power\"", node));
  EXPECT_LT(at("\"power\"", node), at("\"trap\"", node));
  EXPECT_LT(at("\"trap\"", node), at("\"trap_shape\"", node));
  // Whole numbers are written without a fraction (ints stay ints); others exactly.
  EXPECT_NE(text.find("\"iterations\": 12,"), std::string::npos);
  EXPECT_NE(text.find("\"power\": 8.3,"), std::string::npos);
  // A link: from, then to, on one line; a node's short params too; a node too long for a line opens up.
  EXPECT_NE(text.find("\n    {\"from\": \"bulb.out\", \"to\": \"move.in\"}"), std::string::npos) << text;
  EXPECT_NE(text.find("\n    {\"id\": \"sun\", \"type\": \"phong\", \"position\": [0, 400], \"params\": {}}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n      \"id\": \"bulb\",\n"), std::string::npos) << text;
  // No trailing spaces anywhere.
  EXPECT_EQ(text.find(" \n"), std::string::npos);
}

TEST_F(GraphSaver, KeyOrderDoesNotDependOnTheInputOrder) {
  const std::string a = R"({"links": [{"to": "render.scene", "from": "ball.out"}], "nodes": [
    {"params": {"radius": 2}, "type": "sphere", "id": "ball", "position": [1, 2]},
    {"type": "render", "id": "render", "params": {"max_steps": 64, "fov": 50}}],
    "version": 1, "format": "fxplorer-graph"})";
  const std::string b = R"({"format": "fxplorer-graph", "version": 1, "nodes": [
    {"id": "ball", "type": "sphere", "position": [1.0, 2.0], "params": {"radius": 2.0}},
    {"id": "render", "type": "render", "params": {"fov": 50.0, "max_steps": 64}}],
    "links": [{"from": "ball.out", "to": "render.scene"}]})";
  EXPECT_EQ(fx::serialize_graph(fx::parse_graph(a, "a.json", library())),
            fx::serialize_graph(fx::parse_graph(b, "b.json", library())));
}

TEST_F(GraphSaver, WriteIsAtomicAndLeavesNoTemporaryFile) {
  fs::path file = dir_ / "g.json";
  fx::save_graph_file(awkward_graph(), file);
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"g.json"});
  // Replacing a longer file leaves exactly the new bytes.
  { std::ofstream(file) << std::string(100000, 'x'); }
  fx::save_graph_file(awkward_graph(), file);
  EXPECT_EQ(fx::test::read_file_bytes(file), fx::serialize_graph(awkward_graph()));
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"g.json"});
  // A relative path (no folder part) is written in the current folder.
  fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  fx::save_graph_file(awkward_graph(), "here.json");
  fs::current_path(cwd);
  EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"g.json", "here.json"}));
}

TEST_F(GraphSaver, UnwritablePathThrowsAndLeavesNothing) {
  // A folder that does not exist.
  EXPECT_THROW(fx::save_graph_file(awkward_graph(), dir_ / "missing" / "g.json"), std::runtime_error);
  EXPECT_TRUE(names_in(dir_).empty());
  // The target is a folder: the temporary file is written, the rename fails, the file is removed.
  fs::create_directories(dir_ / "taken.json");
  try {
    fx::save_graph_file(awkward_graph(), dir_ / "taken.json");
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("taken.json: cannot write"), std::string::npos) << e.what();
  }
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"taken.json"});
  EXPECT_TRUE(fs::is_empty(dir_ / "taken.json"));
  // A read-only folder (root ignores permissions, so only checked for other users).
  if (::geteuid() != 0) {
    fs::path ro = dir_ / "ro";
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(fx::save_graph_file(awkward_graph(), ro / "g.json"), std::runtime_error);
    fs::permissions(ro, fs::perms::owner_all);
    EXPECT_TRUE(fs::is_empty(ro));
  }
}

TEST_F(GraphSaver, EveryExampleGraphRoundTrips) {
  auto graphs = fx::test::example_graph_files();
  ASSERT_FALSE(graphs.empty());
  for (const fs::path& path : graphs) {
    SCOPED_TRACE(path.string());
    fx::Graph g = fx::load_graph_file(path, library());
    fs::path saved = dir_ / path.filename();
    fx::save_graph_file(g, saved);
    fx::Graph back = fx::load_graph_file(saved, library());
    expect_same_graph(g, back, path.string());
    EXPECT_EQ(fx::serialize_graph(back), fx::test::read_file_bytes(saved));
  }
}

}  // namespace

TEST_F(GraphSaver, FilesAreReadableOneNodeAndOneVectorPerLine) {
  // A saved file keeps the shape of the hand-written examples: short objects and arrays on one
  // line, so a load and save does not double its size with one number per line.
  const fs::path example = fs::path(FX_SOURCE_DIR) / "graphs/examples/mandelbulb.json";
  const std::string original = fx::test::read_file_bytes(example);
  const std::string saved = fx::serialize_graph(fx::load_graph_file(example, library()));
  EXPECT_LT(saved.size(), original.size() * 5 / 4) << "one number a line doubled it (1 147 -> 2 377 bytes):\n" << saved;
  EXPECT_NE(saved.find("\"position\": [10, 10, -10]"), std::string::npos) << "a vec3 on one line:\n" << saved;
  std::istringstream lines(saved);
  int count = 0;
  for (std::string line; std::getline(lines, line);) ++count;
  const size_t nodes = fx::load_graph_file(example, library()).nodes.size();
  EXPECT_LT(count, 4 * static_cast<int>(nodes) + 25) << "a few lines a node, not one a number:\n" << saved;
}
