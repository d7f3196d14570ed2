// SPDX-License-Identifier: MIT
#pragma once
// The graph file's "exposed" list: the params its author offers as sliders in the page that
// `fxplorer export` writes (docs/graph-format.md, docs/web-export.md). Read, written and checked
// here; the graph reader, writer and validate_graph call these as one hook each.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx {

// (node id or "", JSON pointer, message)
using ExposedError = std::function<void(const std::string&, const std::string&, const std::string&)>;

// Structure only: an array of "node.param" strings.
std::vector<std::string> read_exposed(const nlohmann::json& j, const ExposedError& error);
nlohmann::ordered_json exposed_to_json(const std::vector<std::string>& exposed);
// Each entry names an existing node's param (with "did you mean"), once. A param a link drives
// is left to the exporter to refuse: the editor checks a new link with validate_graph, and a
// link to an exposed param is a fine edit (the page then has no slider to offer for it).
void validate_exposed(const Graph& graph, const NodeLibrary& library, const ExposedError& error);

}  // namespace fx
