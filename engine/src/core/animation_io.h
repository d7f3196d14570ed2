// SPDX-License-Identifier: MIT
#pragma once
// The graph file's "animation" section: read, written and checked. Kept apart from graph_io.cpp,
// which calls these three functions as hooks.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "fx/animation.h"
#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx {

// (node id or "", JSON pointer, message)
using AnimationError = std::function<void(const std::string&, const std::string&, const std::string&)>;

// Structure only (fields, types, finite numbers); names and values are checked by validate_animation.
Animation read_animation(const nlohmann::json& j, const AnimationError& error);
nlohmann::ordered_json animation_to_json(const Animation& animation);
// Semantic checks against the graph and its node types: every track names an existing node's
// animatable param not driven by a link, once; keys in time order within the duration, values
// of the param's type and range.
void validate_animation(const Graph& graph, const NodeLibrary& library, const AnimationError& error);

}  // namespace fx
