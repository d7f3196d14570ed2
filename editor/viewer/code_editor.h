// SPDX-License-Identifier: MIT
#pragma once
// The inspector's code editor for a selected code node (fx/code_node.h, docs/code-node.md): a
// multi-line, monospace text field sized to the panel, checked with glslang as you type on a
// worker thread (0.3 s after the last keystroke, never on the UI thread), its errors listed
// under it by body line; its float params declared, added and removed. Only a body that
// compiles reaches the document (one undo step per editing burst), so the viewer keeps drawing
// the last valid shader while the text in the field has errors.
#include <imgui.h>

#include <chrono>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "model/editor_document.h"
#include "viewer/inspector.h"

namespace fx::viewer {

class CodeEditor {
 public:
  CodeEditor() = default;
  ~CodeEditor();  // waits for a check in flight
  CodeEditor(const CodeEditor&) = delete;
  CodeEditor& operator=(const CodeEditor&) = delete;

  // Draws the editor when one code node is selected; the edits it makes leave as commands.
  // `mono`: the font of the text field (CanvasFonts::mono()).
  InspectorResult draw(const editor::EditorDocument& doc, ImFont* mono);
  // Whether the text field is being edited (ImGui's active item), for the viewer's key routing.
  bool editing() const;

  // One glslang error inside the body: its line there (0: no line, e.g. a missing return).
  struct BodyError {
    int line = 0;
    std::string message;
  };
  struct Check {
    std::string node_id;
    std::string body;
    bool ok = false;
    std::vector<BodyError> errors;
  };

 private:
  void start_check(const editor::EditorDocument& doc);
  void draw_params(const editor::EditorDocument& doc, InspectorResult& result);

  std::string node_id_;
  std::shared_ptr<const NodeDef> shown_;  // the definition the text was loaded from
  std::string text_;
  bool edited_ = false;  // text_ differs from the document's body and waits for a check
  std::chrono::steady_clock::time_point last_edit_{};
  std::future<Check> pending_;
  bool field_active_ = false;  // the text field has the keyboard (an editing burst goes on)
  ImGuiID field_id_ = 0;       // the text field's ImGui id, once drawn
  bool restart_ = false;       // typed again while a check ran: check again when it ends
  Check last_;                 // the last check's result (for the text it checked)
  std::string param_problem_;
  char new_param_[64] = "amount";
};

// A body checked off the UI thread: `graph` with node `id`'s body replaced, generated and
// validated with glslang; errors on lines of that body (others by their message only).
CodeEditor::Check check_code_body(Graph graph, const NodeLibrary& library, const std::string& id, std::string body);

}  // namespace fx::viewer
