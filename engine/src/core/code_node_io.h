// SPDX-License-Identifier: MIT
#pragma once
// The JSON side of code nodes (fx/code_node.h), kept apart from the graph reader, writer and
// validation, which call these as one hook each.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "fx/code_node.h"
#include "fx/diagnostics.h"

namespace fx {

// A node's "code" object at `at` ("/nodes/3/code"): the shape, with the node file's metadata
// readers for inputs and params. Problems go to `error(pointer, message)`.
std::shared_ptr<const NodeDef> read_code(const nlohmann::json& j, const std::string& at,
                                         const std::function<void(const std::string&, const std::string&)>& error);
// The canonical object: output, doc, inputs, params, bound (when set), body.
nlohmann::ordered_json code_to_json(const NodeDef& def);

// validate_graph's hook for a node of type "code" or with a "code" object: its definition,
// checked as a node file's would be (names, defaults, placeholders in the body at their body
// line) and within the bounds; null when it is unusable (reported).
const NodeDef* resolve_code_def(
    const Node& node, const std::string& at,
    const std::function<void(DiagnosticKind, const std::string&, const std::string&, const std::string&)>& error);

}  // namespace fx
