// SPDX-License-Identifier: MIT
#pragma once
// The node-file metadata vocabulary (docs/node-format.md) for metadata that lives elsewhere: a
// code node's object inside a graph (code_node.cpp) reads its inputs and params with the node
// file's own readers, so both declare exactly the same things with the same messages.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "fx/diagnostics.h"
#include "fx/node_library.h"

namespace fx {

// (JSON pointer inside the metadata, message)
using MetadataSink = std::function<void(const std::string&, const std::string&)>;

// "inputs" and "params" of `meta` into `def`: each entry checked as in a node file (types,
// ranges, the default against them, "did you mean"), names identifier-safe and unique.
void read_metadata_ports_and_params(const nlohmann::json& meta, NodeDef& def, const MetadataSink& sink);

// The problems of the $param / @input( / @input.bound placeholders in `glsl` (the lines counted
// from `first_line`), as for a node file's instance body or (`bound_expression`) its bound.
std::vector<Diagnostic> placeholder_problems(const NodeDef& def, std::string_view glsl, int first_line,
                                             bool bound_expression);

}  // namespace fx
