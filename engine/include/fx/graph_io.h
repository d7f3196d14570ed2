// SPDX-License-Identifier: MIT
#pragma once
// Reading and writing graph files (docs/graph-format.md): the reader is graph_reader.cpp, the
// writer graph_writer.cpp. The semantic checks have their own header (graph_validation.h,
// included here for the loader's callers); write_file_atomically is atomic_write.h.
#include <filesystem>
#include <string>
#include <string_view>

#include "fx/atomic_write.h"
#include "fx/graph.h"
#include "fx/graph_validation.h"
#include "fx/node_library.h"

namespace fx {

// Largest graph file accepted; bigger files are refused before parsing.
inline constexpr std::uintmax_t kMaxGraphFileBytes = 64ull * 1024 * 1024;

// Parses and validates a graph against the library: every problem found is reported, each
// naming `filename`, the node and the JSON pointer. Throws InputError.
Graph parse_graph(std::string_view text, const std::string& filename, const NodeLibrary& library);
// The same reader for a piece of a graph (the editor's clipboard): the header is optional and
// nothing semantic is checked (no output node needed); validate the graph it is merged into.
Graph parse_graph_fragment(std::string_view text, const std::string& filename);
// The reader's own checks alone (JSON within the nesting limit, format, header, fields), no node
// library: what `extract` asks of a graph taken out of a file, so that a graph naming a node type
// this machine lacks still comes out. Throws InputError.
Graph parse_graph_structure(std::string_view text, const std::string& filename);
Graph load_graph_file(const std::filesystem::path& path, const NodeLibrary& library);

// Canonical JSON: stable key order and formatting, so equal graphs give equal bytes.
std::string serialize_graph(const Graph& graph);
// The same JSON on one line (and its newline): what images embed (ImageMetadata::graph_json),
// so a frame carries the graph in the fewest bytes. Read back by the same parse_graph.
std::string serialize_graph_compact(const Graph& graph);
// Writes atomically (write_file_atomically). Throws std::runtime_error.
void save_graph_file(const Graph& graph, const std::filesystem::path& path);

}  // namespace fx
