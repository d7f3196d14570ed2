// SPDX-License-Identifier: MIT
#pragma once
// Where a new document comes from: File > New (Ctrl+N) and `fxplorer view missing.json` start
// from a small template graph, and the shipped example graphs open as templates too — read-only,
// so Ctrl+S goes to Save As (in the user's graphs folder) instead of writing over an example.
#include <filesystem>
#include <vector>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::editor {

// A lit sphere on a gradient sky, with a camera looking at it: a graph that renders at once, to
// build on. Valid for the built-in library (tests check it); nodes laid out like the examples.
Graph new_graph_template();

// Whether `path` is one of the shipped graphs: inside `examples_dir` (library_index.h's
// find_examples_dir), comparing real paths so a symlink or a relative path is recognised.
bool is_shipped_graph(const std::filesystem::path& path, const std::filesystem::path& examples_dir);

// Where Save As suggests keeping a graph begun from the shipped `source`: its file name in the
// user's graphs folder (listed by the Library as My graphs), or in the working folder when
// there is none; "untitled.json" for a new graph.
std::filesystem::path suggested_save_path(const std::filesystem::path& source, const std::filesystem::path& user_dir);

}  // namespace fx::editor
