// SPDX-License-Identifier: MIT
#pragma once
// The group parts of the canvas and the inspector (model/group_commands.h does the edits): the
// breadcrumb bar inside a group, the "Save group as node" name popup, and the inspector's expose
// boxes. Each returns what the user did; the callers turn it into commands.
#include <imgui.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "model/group_commands.h"
#include "viewer/inspector.h"

namespace fx::viewer {

// The text field of a popup or menu that has the keyboard as it opens, keeping what is typed
// before ImGui gives it the keyboard: on the frame the window appears and on the next (where
// the focus request activates it), the characters typed are appended to `buf` by hand (control
// characters and space, the key that opens the add menu, left out) and taken out of ImGui's
// queue, and the cursor goes after them (ImGui would select them all, so the next key replaced
// the first). `active`: the caller's flag, kept between frames. Returns what
// ImGui::InputTextWithHint returns.
bool focused_text_field(const char* id, const char* hint, char* buf, size_t size, bool& active,
                        ImGuiInputTextFlags flags = 0);

// "graph > hybrid > fold1" over the canvas, each part above the current one a button; returns the
// depth clicked (0 = the graph) or nullopt.
std::optional<size_t> draw_breadcrumb(const editor::GroupPath& path);

// The name popup of "Save group as node": open(id) from the node menu, draw() every frame in the
// same ImGui window; returns the name once Save or Enter is pressed (the group is for_id()).
class SaveGroupPopup {
 public:
  void open(const std::string& group_id);
  std::optional<std::string> draw();
  const std::string& for_id() const { return id_; }

 private:
  std::string id_;
  bool want_open_ = false;
  char name_[64] = "";
  bool active_ = false;
};

// F2's popup: a node's new id, the old one selected so typing at once replaces it (even keys typed
// in the frame before the field takes the keyboard); Enter or OK returns it, Escape cancels.
class RenamePopup {
 public:
  void open(const std::string& node_id);
  std::optional<std::string> draw();
  const std::string& for_id() const { return id_; }

 private:
  std::string id_;
  bool want_open_ = false, typed_ = false, active_ = false;
  char name_[72] = "";
};

// The inspector at the canvas's level: inside a group it edits the inner node the canvas selected
// (its commands lifted to `top` as one step), and adds the expose boxes: on an inline group node a
// box per inner param, inside a group a box per param of the selected inner node (exposed on the
// group entered). Refusals go to `message`.
InspectorResult draw_inspector_in_scope(editor::EditorDocument& top, editor::GroupScope& scope, double seconds,
                                        std::string& message);

}  // namespace fx::viewer
