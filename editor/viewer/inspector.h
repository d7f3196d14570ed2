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

InspectorResult draw_inspector(const editor::EditorDocument& doc);

}  // namespace fx::viewer
