// SPDX-License-Identifier: MIT
// The Library panel's model (editor/model/library_index.h), without GL: thumbnail keys follow
// what a thumbnail shows and nothing else, cached PNG headers are checked before a read, graph
// folders and the node library are listed, and the search filters by name, doc and category.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>

#include <unistd.h>

#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "model/library_index.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using namespace fx::editor;

const fx::NodeLibrary& library() { return fx::test::builtin_library(); }
const fs::path kBulb = fs::path(FX_SOURCE_DIR) / "graphs" / "examples" / "mandelbulb.json";

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("fx_library_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(LibraryIndex, GraphKeyFollowsTheContentNotTheFileLayout) {
  const fx::Graph bulb = fx::load_graph_file(kBulb, library());
  const std::string key = graph_thumbnail_key(bulb, 128, 96);
  EXPECT_EQ(key.size(), 32u);
  // The same graph written again (another layout) keys the same; a param or the size does not.
  const fx::Graph again = fx::parse_graph(fx::serialize_graph(bulb), "again.json", library());
  EXPECT_EQ(graph_thumbnail_key(again, 128, 96), key);
  EXPECT_NE(graph_thumbnail_key(bulb, 96, 128), key);
  fx::Graph edited = bulb;
  for (fx::Node& n : edited.nodes)
    if (n.type == "mandelbulb") n.params["power"] = 5.0;
  EXPECT_NE(graph_thumbnail_key(edited, 128, 96), key);
  EXPECT_EQ(thumbnail_path("/c", key), fs::path("/c/" + key + ".png"));
}

TEST(LibraryIndex, NodeKeyFollowsTheNodeFile) {
  const auto entries = list_node_entries(library(), 128, 96);
  const LibraryEntry* bulb = nullptr;
  for (const auto& e : entries)
    if (e.node_type == "mandelbulb") bulb = &e;
  ASSERT_NE(bulb, nullptr);
  fx::NodeDef def = *library().find("mandelbulb");
  EXPECT_EQ(node_thumbnail_key(*bulb->graph, def, 128, 96), bulb->key);
  def.instance_glsl += "\n// changed";
  EXPECT_NE(node_thumbnail_key(*bulb->graph, def, 128, 96), bulb->key);
  def = *library().find("mandelbulb");
  def.params.front().default_value = 3.0;
  EXPECT_NE(node_thumbnail_key(*bulb->graph, def, 128, 96), bulb->key);
}

std::string png_header(std::uint32_t w, std::uint32_t h) {
  std::string s = "\x89PNG\r\n\x1a\n";
  auto be32 = [&](std::uint32_t v) {
    for (int i = 3; i >= 0; --i) s += static_cast<char>((v >> (8 * i)) & 0xff);
  };
  be32(13);
  s += "IHDR";
  be32(w);
  be32(h);
  s += std::string("\x08\x06\x00\x00\x00", 5);
  return s;
}

TEST(LibraryIndex, PngHeaderCheckRefusesWhatIsNotTheThumbnail) {
  EXPECT_TRUE(png_header_matches(png_header(128, 96), 128, 96));
  EXPECT_FALSE(png_header_matches(png_header(96, 128), 128, 96));
  EXPECT_FALSE(png_header_matches(png_header(1u << 30, 1u << 30), 128, 96));  // a bomb behind a small file
  EXPECT_FALSE(png_header_matches(png_header(128, 96).substr(0, 20), 128, 96));
  EXPECT_FALSE(png_header_matches("", 128, 96));
  std::string not_png = png_header(128, 96);
  not_png[1] = 'J';
  EXPECT_FALSE(png_header_matches(not_png, 128, 96));
}

TEST(LibraryIndex, ListsGraphsRecursivelyWithTheBadOneNamed) {
  const fs::path dir = scratch("list");
  fs::create_directories(dir / "sub");
  fs::copy_file(kBulb, dir / "b.json");
  fs::copy_file(kBulb, dir / "sub" / "a.json");
  std::ofstream(dir / "bad.json") << "{ \"format\": ";
  std::ofstream(dir / "notes.txt") << "not a graph";
  std::ofstream(dir / "x.schema.json") << "{}";
  const auto entries = list_graph_entries(dir, LibrarySection::Examples, library(), 128, 96);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].name, "b");
  EXPECT_EQ(entries[1].name, "bad");
  EXPECT_EQ(entries[2].name, "a");
  EXPECT_EQ(entries[2].category, "sub");
  EXPECT_EQ(entries[0].key, entries[2].key) << "the same graph in two files shares a thumbnail";
  EXPECT_TRUE(entries[0].graph.has_value());
  EXPECT_FALSE(entries[0].doc.empty()) << "the graph's title is searched";
  EXPECT_TRUE(entries[1].key.empty());
  EXPECT_NE(entries[1].error.find("bad.json"), std::string::npos) << entries[1].error;
  EXPECT_TRUE(list_graph_entries(dir / "missing", LibrarySection::Examples, library(), 128, 96).empty());

  // Recent files: the graphs that still exist, in order, without those in the user graphs folder.
  const auto recent = list_recent_entries({(dir / "sub" / "a.json").string(), (dir / "gone.json").string(),
                                           (dir / "notes.txt").string(), (dir / "b.json").string()},
                                          dir / "sub", library(), 128, 96);
  ASSERT_EQ(recent.size(), 1u);
  EXPECT_EQ(recent[0].name, "b");
  EXPECT_EQ(recent[0].section, LibrarySection::MyGraphs);
  fs::remove_all(dir);
}

TEST(LibraryIndex, NodeEntriesAreTheTypesThatPreviewAloneAndTheirGraphsGenerate) {
  const auto entries = list_node_entries(library(), 128, 96);
  std::set<std::string> names;
  for (const auto& e : entries) {
    SCOPED_TRACE(e.name);
    names.insert(e.name);
    EXPECT_EQ(e.section, LibrarySection::Nodes);
    ASSERT_TRUE(e.graph.has_value());
    EXPECT_NO_THROW(fx::generate_shader(*e.graph, library()));
    EXPECT_EQ(e.key.size(), 32u);
  }
  for (const char* shown : {"mandelbulb", "box_fold", "rainbow", "sphere", "mandelbox_step"})
    EXPECT_TRUE(names.count(shown)) << shown;
  for (const char* hidden : {"union", "render", "directional_light", "iterate"})
    EXPECT_FALSE(names.count(hidden)) << hidden << " has nothing to show alone";
}

TEST(LibraryIndex, SearchMatchesNameDocAndCategoryEveryWord) {
  LibraryEntry e;
  e.name = "mandelbulb";
  e.doc = "The power-8 Mandelbulb, distance estimated";
  e.category = "fractal";
  EXPECT_TRUE(entry_matches(e, ""));
  EXPECT_TRUE(entry_matches(e, "BULB"));
  EXPECT_TRUE(entry_matches(e, "distance"));
  EXPECT_TRUE(entry_matches(e, "fract bulb"));
  EXPECT_FALSE(entry_matches(e, "fract box"));
  LibraryEntry box = e;
  box.name = "mandelbox";
  box.doc = "folds";
  EXPECT_EQ(filter_entries({e, box}, "mandel"), (std::vector<size_t>{0, 1}));
  EXPECT_EQ(filter_entries({e, box}, "fold"), (std::vector<size_t>{1}));
}

TEST(LibraryIndex, FoldersComeFromXdgAndTheExamplesFromBesideTheExecutable) {
  const char* old_cache = std::getenv("XDG_CACHE_HOME");
  const std::string saved = old_cache ? old_cache : "";
  ::setenv("XDG_CACHE_HOME", "/tmp/xdg-cache", 1);
  EXPECT_EQ(thumbnail_cache_dir(), fs::path("/tmp/xdg-cache/fxplorer/thumbnails"));
  old_cache ? ::setenv("XDG_CACHE_HOME", saved.c_str(), 1) : ::unsetenv("XDG_CACHE_HOME");

  const fs::path source(FX_SOURCE_DIR);
  EXPECT_EQ(find_examples_dir(source / "build" / "release" / "editor"), source / "graphs");
  const fs::path dir = scratch("nowhere");
  EXPECT_EQ(find_examples_dir(dir), fs::path());
  fs::create_directories(dir / "bin");
  fs::create_directories(dir / "graphs" / "examples");
  EXPECT_EQ(find_examples_dir(dir / "bin"), dir / "graphs");
  fs::remove_all(dir);
}

}  // namespace
