#pragma once
// Reading and writing graph files (docs/graph-format.md).
#include <filesystem>
#include <string>
#include <string_view>

#include "fx/graph.h"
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
Graph load_graph_file(const std::filesystem::path& path, const NodeLibrary& library);

// Canonical JSON: stable key order and formatting, so equal graphs give equal bytes.
std::string serialize_graph(const Graph& graph);
// Writes atomically (temporary file in the same folder, then rename). Throws std::runtime_error.
void save_graph_file(const Graph& graph, const std::filesystem::path& path);
// Writes any bytes atomically; shared by every writer of user files.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace fx

namespace fx {

// Semantic checks shared by the loader and the code generator (so graphs built in memory, by
// the editor, get the same messages): unique identifier-safe ids, known node types, known params
// of the right type and range, links between existing ports of compatible types, one link per
// input, exactly one output node. Pointers assume nodes[i] <-> /nodes/i, links[k] <-> /links/k.
// With `omitted` given, at most kMaxDiagnostics are returned and the others counted there.
std::vector<Diagnostic> validate_graph(const Graph& graph, const NodeLibrary& library,
                                       const std::string& filename = "", size_t* omitted = nullptr);

}  // namespace fx
