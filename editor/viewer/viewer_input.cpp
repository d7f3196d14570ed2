// SPDX-License-Identifier: MIT
// The frame's input: the input queue's next frame handed to ImGui, and where its keys go (the
// panel under the mouse: editor/model/key_routing.h). Escape closes menus and popups.
#include <cfloat>
#include <cstring>

#include "viewer/viewer.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui_internal.h>  // the windows under the mouse, FocusWindow, the popup stack

#include "viewer/viewer_window.h"

namespace fx::viewer {

namespace {

// The topmost panel under `p` as it was drawn last frame (tooltips and windows that take no
// mouse input do not count); null over the picture.
ImGuiWindow* window_under(ImVec2 p) {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  for (int i = g.Windows.Size - 1; i >= 0; --i) {
    ImGuiWindow* w = g.Windows[i];
    if (!w->Active || w->Hidden || (w->Flags & (ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_NoMouseInputs)) ||
        w->RootWindow != w)
      continue;
    if (p.x >= w->Pos.x && p.y >= w->Pos.y && p.x < w->Pos.x + w->Size.x && p.y < w->Pos.y + w->Size.y) return w;
  }
  return nullptr;
}

editor::KeyTarget target_of(const ImGuiWindow* w) {
  if (!w) return editor::KeyTarget::Picture;
  if (std::strcmp(w->Name, "Nodes") == 0) return editor::KeyTarget::Canvas;
  if (std::strcmp(w->Name, "Inspector") == 0) return editor::KeyTarget::Inspector;
  if (std::strcmp(w->Name, "Timeline") == 0) return editor::KeyTarget::Timeline;
  return editor::KeyTarget::Panel;
}

}  // namespace

bool Viewer::camera_key(int key) const {
  return key_owners_.held_for(ViewerWindow::input(), key, editor::KeyTarget::Picture);
}

// After the backends' NewFrame (display size, time), before ImGui::NewFrame: this frame's events
// from the queue into ImGui's io, in place of what the GLFW backend read; then the keys are
// routed, and a key press moves ImGui's focus to the panel it goes to, so ImGui's own keys (Tab
// between fields) follow the mouse too.
void Viewer::begin_input_frame() {
  editor::InputQueue& queue = ViewerWindow::input();
  input_frame_ = queue.take_frame();
  ImGuiIO& io = ImGui::GetIO();
  for (int k = 0; k < editor::InputQueue::kKeys && k < IM_ARRAYSIZE(io.KeysDown); ++k)
    io.KeysDown[k] = queue.key_down(k);
  io.KeyCtrl = queue.key_down(GLFW_KEY_LEFT_CONTROL) || queue.key_down(GLFW_KEY_RIGHT_CONTROL);
  io.KeyShift = queue.key_down(GLFW_KEY_LEFT_SHIFT) || queue.key_down(GLFW_KEY_RIGHT_SHIFT);
  io.KeyAlt = queue.key_down(GLFW_KEY_LEFT_ALT) || queue.key_down(GLFW_KEY_RIGHT_ALT);
  io.KeySuper = queue.key_down(GLFW_KEY_LEFT_SUPER) || queue.key_down(GLFW_KEY_RIGHT_SUPER);
  for (int b = 0; b < editor::InputQueue::kButtons; ++b) io.MouseDown[b] = queue.button_down(b);
  // The cursor where the events taken left it; the backend says -FLT_MAX when it is outside the
  // window (replays have no real cursor).
  if (queue.has_cursor() && (!replay_.empty() || io.MousePos.x > -FLT_MAX))
    io.MousePos = {static_cast<float>(queue.cursor_x()), static_cast<float>(queue.cursor_y())};
  io.MouseWheel += static_cast<float>(input_frame_.wheel_y);
  io.MouseWheelH += static_cast<float>(input_frame_.wheel_x);
  for (unsigned c : input_frame_.chars) io.AddInputCharacter(c);

  ImGuiContext& g = *ImGui::GetCurrentContext();
  ImGuiWindow* under = window_under(io.MousePos);
  editor::RoutingState s;
  s.popup_open = g.OpenPopupStack.Size > 0;
  s.text_field_active = io.WantTextInput;  // last frame's
  s.code_editor_active = code_editor_.editing();
  s.hovered = target_of(under);
  key_target_ = editor::route_keys(s);
  const bool moves_focus = key_target_ != editor::KeyTarget::TextField && key_target_ != editor::KeyTarget::Popup;
  // FocusWindow also ends an edit in another window (the code editor's, left by the mouse).
  if (input_frame_.any_press() && moves_focus && (g.NavWindow ? g.NavWindow->RootWindow : nullptr) != under)
    ImGui::FocusWindow(under);
  key_owners_.update(input_frame_, key_target_);
}

// After ImGui::NewFrame, before the panels: an edit ended above no longer takes text, and Escape
// closes the topmost menu or popup (a prompt answers Escape itself: Cancel).
void Viewer::after_new_frame() {
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::GetActiveID() == 0) io.WantTextInput = false;
  ImGuiContext& g = *ImGui::GetCurrentContext();
  if (key_target_ == editor::KeyTarget::Popup && g.OpenPopupStack.Size > 0 &&
      ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {
    const ImGuiWindow* top = g.OpenPopupStack.back().Window;
    if (!top || !(top->Flags & ImGuiWindowFlags_Modal)) ImGui::ClosePopupToLevel(g.OpenPopupStack.Size - 1, true);
  }
}

}  // namespace fx::viewer
