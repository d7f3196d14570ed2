// SPDX-License-Identifier: MIT
#pragma once
// The inspector: the selected node's params as sliders, drags, checkboxes, colour pickers and
// enum combos with the node metadata's ranges, and its doc line. Edits leave as commands.
#include <string>
#include <vector>

#include "model/editor_document.h"

namespace fx::viewer {

struct InspectorResult {
  std::vector<editor::Command> commands;
  bool merge = false;  // a slider drag in progress: one undo step per drag
  bool seal = false;   // the drag ended
};

// `seconds`: the timeline's time. An animatable param has a key button (a diamond: hollow when
// not animated, half-lit when animated between keys, lit on a key) that sets or replaces its key
// at that time; an animated param shows its value at that time, and editing it keys it there.
// With no node selected and `graph_info`, it edits the graph's title, description and author
// (editor::SetGraphInfo); inside a group (`graph_info` false) it says to select a node.
InspectorResult draw_inspector(const editor::EditorDocument& doc, double seconds = 0.0, bool graph_info = true);

}  // namespace fx::viewer
