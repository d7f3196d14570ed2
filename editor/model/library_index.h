// SPDX-License-Identifier: MIT
#pragma once
// The library browser's data without a window (viewer: Library panel; CLI: fxplorer thumbnails):
// what it lists (example graphs, the user's graphs, every node type that previews), the search
// filter, and the on-disk thumbnail cache: each thumbnail is a PNG named by a content hash of
// what it shows, so an unchanged graph or node is never rendered twice and a changed one gets a
// new file.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::editor {

// The panel's sections, in tab order.
enum class LibrarySection { Examples, MyGraphs, Nodes };

struct LibraryEntry {
  LibrarySection section = LibrarySection::Examples;
  std::string name;            // the file's stem, or the node type
  std::filesystem::path path;  // a graph entry's file
  std::string node_type;       // a node entry's type
  std::string category, doc;   // searched; for a graph, its folder and title
  std::string key;             // the thumbnail's content hash (32 hex digits); "" when none
  std::optional<Graph> graph;  // what the thumbnail renders (a node's preview graph)
  std::string error;           // why a graph has no thumbnail (it did not load): one line
};

// Thumbnails are this size unless told otherwise (fxplorer thumbnails --size, the panel).
inline constexpr int kThumbnailWidth = 128, kThumbnailHeight = 96;

// The thumbnail folder: $XDG_CACHE_HOME/fxplorer/thumbnails, else ~/.cache/fxplorer/thumbnails;
// "" when neither is set.
std::filesystem::path thumbnail_cache_dir();
// The folder of the user's own graphs: $XDG_DATA_HOME/fxplorer/graphs, else
// ~/.local/share/fxplorer/graphs; "" when neither is set.
std::filesystem::path user_graphs_dir();
// The example graphs' folder, searched from the executable's folder up to four folders up: the
// source tree of a development build (build/<preset>/editor/fxplorer: <clone>/graphs) or an
// installed prefix (<prefix>/bin, <prefix>/libexec/fxplorer: <prefix>/share/fxplorer/graphs),
// the first that holds examples/. "" when there is none.
std::filesystem::path find_examples_dir(const std::filesystem::path& executable_dir);

// 32 hex digits (two 64-bit FNV-1a with different seeds) of the bytes: a file name, not a secret.
std::string content_hash(std::string_view bytes);
// The key of a graph's thumbnail: its canonical JSON (serialize_graph, so formatting and key
// order in the file do not matter), the generator version and the size.
std::string graph_thumbnail_key(const Graph& graph, int width, int height);
// The key of a node type's thumbnail: its preview graph, what the node's file says (metadata,
// code, defaults; a group's content hash), the generator version and the size.
std::string node_thumbnail_key(const Graph& preview, const NodeDef& def, int width, int height);
// cache_dir / "<key>.png".
std::filesystem::path thumbnail_path(const std::filesystem::path& cache_dir, const std::string& key);

// Whether `bytes` start as a PNG whose header says width x height: a cached file that does not
// (truncated, corrupt, another size, not a PNG, a huge picture behind a small file) is ignored
// and rendered again, before an image reader allocates anything for it.
bool png_header_matches(std::string_view bytes, int width, int height);

// The graph files under `dir` (recursively, *.json but the schema), sorted by path, each loaded
// and keyed; one that does not load keeps its error and no key. A missing folder lists nothing.
// What cannot be read (a folder without permission, a link to itself, a link loop) is skipped,
// one warning each in `skipped` (when given), and the rest is listed.
std::vector<LibraryEntry> list_graph_entries(const std::filesystem::path& dir, LibrarySection section,
                                             const NodeLibrary& library, int width, int height,
                                             std::vector<Diagnostic>* skipped = nullptr);
// The recent files that still exist and are graphs (.json), as My graphs entries, in their order,
// skipping `except` (the user graphs folder, listed on its own).
std::vector<LibraryEntry> list_recent_entries(const std::vector<std::string>& recent,
                                              const std::filesystem::path& except, const NodeLibrary& library,
                                              int width, int height);
// Every node type that previews (an sdf, colour or fold output whose preview graph validates
// with the node alone, its inputs left to their defaults), sorted by category then name.
std::vector<LibraryEntry> list_node_entries(const NodeLibrary& library, int width, int height);

// Whether every word of `query` (case-insensitive) is in the entry's name, doc or category.
bool entry_matches(const LibraryEntry& entry, std::string_view query);
// The indices of `entries` that match `query`, in order.
std::vector<size_t> filter_entries(const std::vector<LibraryEntry>& entries, std::string_view query);

}  // namespace fx::editor
