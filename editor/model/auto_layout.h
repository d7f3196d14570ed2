// SPDX-License-Identifier: MIT
#pragma once
// Edit > Tidy layout: a layered layout (Sugiyama-style, kept simple). Each node's column is its
// longest path to a sink (the render node on the right, its inputs to the left); within a column
// nodes are ordered by the barycentre of their neighbours to reduce crossings, and placed level
// with the port they feed, pushed down only to avoid overlaps.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "fx/graph.h"
#include "fx/node_library.h"
#include "model/editor_document.h"

namespace fx::editor {

// New positions for every node of `graph`; the output node keeps its place.
std::map<std::string, std::array<double, 2>> tidy_layout(const Graph& graph, const NodeLibrary& library);

// The MoveNodes that take every node to its tidy position (apply them as one undo group); empty
// when the layout is already tidy.
std::vector<Command> tidy_layout_commands(const Graph& graph, const NodeLibrary& library);

// Pairs of links whose straight from-to segments cross, with positions as in `graph` (a measure for
// tests and for the ordering passes).
int count_link_crossings(const Graph& graph, const NodeLibrary& library);

}  // namespace fx::editor
