// SPDX-License-Identifier: MIT
#pragma once
// Helpers every kind of test shares: the example graph files and reading a file whole.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::test {

// The built-in node library, built once per test binary (parsing it is the slow part of a test
// that only needs a graph).
inline const NodeLibrary& builtin_library() {
  static const NodeLibrary library = NodeLibrary::builtin();
  return library;
}

// A render node fed by a `first` node (id "ball", of that type) through translate nodes with
// these ids, in order: the long chains of the hardening and scene-bound tests.
inline Graph translate_chain(const std::string& first, const std::vector<std::string>& ids) {
  Graph g;
  g.nodes.push_back({"ball", first, {}, {0, 0}});
  std::string prev = "ball";
  for (const auto& id : ids) {
    g.nodes.push_back({id, "translate", {}, {0, 0}});
    g.links.push_back({{prev, "out"}, {id, "in"}});
    prev = id;
  }
  g.nodes.push_back({"render", "render", {}, {0, 0}});
  g.links.push_back({{prev, "out"}, {"render", "scene"}});
  g.output = "render";
  return g;
}

// Every example graph: graphs/**/*.json except the JSON Schema, sorted.
inline std::vector<std::filesystem::path> example_graph_files() {
  namespace fs = std::filesystem;
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(FX_SOURCE_DIR) / "graphs"))
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        e.path().filename().string().find(".schema.") == std::string::npos)
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The names of what a folder holds, sorted (to check that nothing, a temporary included, is left).
inline std::vector<std::string> file_names_in(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace fx::test
