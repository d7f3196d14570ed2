// SPDX-License-Identifier: MIT
// The Library panel's window (library_panel.*): where it sits, when its thumbnails may render,
// and what a click does (open through the unsaved-changes prompt, or add the node as the add
// menu does).
#include <algorithm>

#include "viewer/viewer.h"

namespace fx::viewer {

const fs::path& examples_dir() {
  static const fs::path dir = [] {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path{} : editor::find_examples_dir(exe.parent_path());
  }();
  return dir;
}

void Viewer::toggle_library() {
  show_library_ = !show_library_;
  library_appearing_ = show_library_;
}

void Viewer::draw_library_panel(float menu_h) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({10, menu_h + 10}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({std::min(620.0f, display.x * 0.5f), std::min(520.0f, display.y * 0.55f)},
                           ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.92f);
  if (library_appearing_) ImGui::SetNextWindowFocus();
  if (ImGui::Begin("Library", &show_library_)) {  // floating: it does not move the render's frame
    if (!library_panel_) library_panel_ = std::make_unique<LibraryPanel>(window_);
    const auto choice = library_panel_->draw(doc_->library(), recent_, examples_dir(),
                                             library_appearing_ || ImGui::IsWindowAppearing());
    library_appearing_ = false;
    // Thumbnails render as the node previews do: only while the main view is still.
    const bool popup = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
    library_panel_->update(doc_->library(), !shot_ && !popup && !camera_gesture_ && progressive_->scale() >= 1.0);
    if (choice && !choice->open.empty()) request_open(choice->open);
    if (choice && !choice->add_node.empty()) {
      // Right of the graph's nodes, level with its top one: in view once the canvas frames all.
      double x = 0.0, y = 0.0;
      bool first = true;
      for (const Node& n : doc_->graph().nodes) {
        x = first ? n.position[0] : std::max(x, n.position[0]);
        y = first ? n.position[1] : std::min(y, n.position[1]);
        first = false;
      }
      const std::string id = doc_->fresh_id(choice->add_node);
      apply({editor::AddNode{choice->add_node, {first ? 0.0 : x + 220.0, y}, id}}, false, "");
      if (doc_->graph().find(id)) {
        doc_->select_only(id);
        canvas_.frame_selected_on_next_draw();
        set_status("added " + id + " (" + choice->add_node + ")", false);
      }
    }
  }
  ImGui::End();
}

}  // namespace fx::viewer
