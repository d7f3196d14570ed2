// SPDX-License-Identifier: MIT
// The panels over the fractal, laid out on the window's edges, the status line and the global
// shortcuts.
#include "viewer/viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "model/shortcuts.h"
#include "viewer/group_ui.h"
#include "viewer/inspector.h"

namespace fx::viewer {

namespace {

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// Camera moves less than this apart (wheel notches, key taps) are one undo step.
constexpr double kCameraMergeSeconds = 0.6;
// An error on the status line fades after this long; the problems panel keeps the current ones.
constexpr double kStatusErrorSeconds = 8.0;

// `text` cut with "..." to fit `width` pixels of the current font.
std::string fit_width(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  size_t lo = 0, hi = text.size();
  while (lo < hi) {
    size_t mid = (lo + hi + 1) / 2;
    if (ImGui::CalcTextSize((text.substr(0, mid) + "...").c_str()).x <= width) lo = mid;
    else hi = mid - 1;
  }
  return text.substr(0, lo) + "...";
}

}  // namespace

// Samples, size, fps, saved state, the problem count (a button to the panel) and the last message:
// an error fades after a while (current problems stay in the panel), a long one is cut to fit.
void Viewer::draw_status_line(float height) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({0, display.y - height});
  ImGui::SetNextWindowSize({display.x, height});
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  const ProgressiveView& view = *progressive_;
  int samples = has_shader_ ? view.samples() : 0;
  ImGui::Text("%s  %dx%d  samples %d/%d  %.1f fps  %s  %s |",
              camera_.mode == editor::Camera::Mode::Orbit ? "orbit" : "fly",
              std::max(1, static_cast<int>(view.target_width() * view.scale())),
              std::max(1, static_cast<int>(view.target_height() * view.scale())), samples, view.sample_cap(), fps_,
              specialiser_->active_name(), doc_->dirty() ? "modified" : "saved");
  if (!problems_.empty()) {
    ImGui::SameLine();
    const std::string count =
        std::to_string(problems_.items().size()) + (problems_.items().size() == 1 ? " problem" : " problems");
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.55f, 0.15f, 0.15f, 1.0f));
    if (ImGui::SmallButton(count.c_str())) show_problems_ = !show_problems_;
    ImGui::PopStyleColor();
  }
  if (status_is_error_ && seconds_since(status_time_) > kStatusErrorSeconds) {
    status_.clear();
    status_is_error_ = false;
  }
  ImGui::SameLine();
  const std::string line = first_line(status_);
  const std::string shown = fit_width(line, ImGui::GetContentRegionAvail().x);
  if (status_is_error_) ImGui::TextColored({1.0f, 0.4f, 0.4f, 1.0f}, "%s", shown.c_str());
  else ImGui::TextDisabled("%s", shown.c_str());
  if (shown != status_ && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", status_.substr(0, 2000).c_str());
  ImGui::End();
}

// The panels drawn each frame, in order; a new panel (a flag in Viewer, a View menu item) draws
// from here and records its rect so F frames the fractal in what the panels leave visible.
void Viewer::draw_ui() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  draw_menu();
  const float menu_h = ImGui::GetFrameHeight();
  const float status_h = show_status_ ? ImGui::GetFrameHeight() + 8 : 0;
  // Panels sized for their content, not in proportion to the window: a large window gives the
  // extra room to the picture (at 1920x1080 the frame is 1580x730; at 960x540 the canvas keeps
  // the 216 rows it needs for a small graph at a readable zoom).
  const float inspector_w = std::min(340.0f, display.x * 0.32f);
  const float nodes_h =
      std::floor(std::clamp(display.y * 0.28f, std::min(216.0f, display.y * 0.40f), display.y * 0.40f));
  // A new window size lays the panels out again on the edges they belong to.
  const ImGuiCond layout =
      display.x != last_display_.x || display.y != last_display_.y ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  last_display_ = display;
  panel_rects_.clear();

  if (show_nodes_) draw_nodes_panel(layout, status_h, inspector_w, nodes_h);
  if (show_inspector_) draw_inspector_panel(layout, menu_h, status_h, inspector_w);
  if (show_problems_) draw_problems_panel(menu_h);
  if (show_library_) draw_library_panel(menu_h);
  if (show_shortcuts_) draw_shortcuts_window(menu_h);
  draw_timeline_panel(layout, status_h, inspector_w, nodes_h);  // plays even when hidden
  if (show_status_) {
    draw_status_line(status_h);
    panel_rects_.push_back({0, display.y - status_h, display.x, display.y});
  }
  draw_popups();
  global_shortcuts();
}

// The current ImGui window's rect, for visible_viewport().
void Viewer::record_panel() {
  const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
  panel_rects_.push_back({p.x, p.y, p.x + sz.x, p.y + sz.y});
}

void Viewer::draw_nodes_panel(ImGuiCond layout, float status_h, float inspector_w, float nodes_h) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({0, display.y - status_h - nodes_h}, layout);
  ImGui::SetNextWindowSize({display.x - (show_inspector_ ? inspector_w : 0), nodes_h}, layout);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {2, 2});
  if (ImGui::Begin("Nodes", &show_nodes_, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    record_panel();
    canvas_.thumbnail = nullptr;
    if (show_previews_)
      canvas_.thumbnail = [this](const std::string& id) {
        return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(previews_->texture(id)));
      };
    canvas_.keys = keys_for(editor::KeyTarget::Canvas);
    CanvasResult r = canvas_.draw(*doc_, node_errors_);
    if (r.reload_library) reload_node_library();  // a group saved as a node: its type first
    if (!r.note.empty()) set_status(r.note, false);
    if (!r.message.empty()) set_status(r.message, true);
    if (r.copy) {
      ImGui::SetClipboardText(doc_->copy_selection().c_str());
      set_status("copied " + std::to_string(doc_->selection.size()) + " node(s)", false);
    }
    apply(r.commands, r.merge, r.group_label);
    if (r.seal) doc_->seal();
    if (!injected_throw_.empty()) throw std::runtime_error(std::exchange(injected_throw_, {}));
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void Viewer::draw_inspector_panel(ImGuiCond layout, float menu_h, float status_h, float inspector_w) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({display.x - inspector_w, menu_h}, layout);
  ImGui::SetNextWindowSize({inspector_w, display.y - menu_h - status_h}, layout);
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("Inspector", &show_inspector_)) {
    record_panel();
    std::string refused;
    InspectorResult r = draw_inspector_in_scope(*doc_, canvas_.group, timeline_.time(), refused);  // group_ui.h
    if (!refused.empty()) set_status(refused, true);
    doc_->focused_param.clear();  // focused once
    apply(r.commands, r.merge, "");
    if (r.seal) doc_->seal();
    InspectorResult code = code_editor_.draw(*doc_, fonts_.mono());  // a code node's body and params
    apply(code.commands, code.merge, "");
    if (code.seal) doc_->seal();
    if (doc_->selection.size() == 1)
      if (auto err = node_errors_.find(*doc_->selection.begin()); err != node_errors_.end()) {
        ImGui::Separator();
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored({1.0f, 0.45f, 0.45f, 1.0f}, "%s", err->second.c_str());
        ImGui::PopTextWrapPos();
      }
  }
  ImGui::End();
}

void Viewer::draw_problems_panel(float menu_h) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({10, menu_h + 10}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({std::min(560.0f, display.x * 0.5f), std::min(240.0f, display.y * 0.35f)},
                           ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.9f);
  if (ImGui::Begin("Problems", &show_problems_))
    if (auto target = draw_problems(problems_); target && !canvas_.group.show(*doc_, target->node).empty()) {
      doc_->focused_param = target->param;
      show_inspector_ = true;
      set_status("selected " + target->node + (target->param.empty() ? "" : "." + target->param), false);
    }
  ImGui::End();
}

// Help > Keyboard shortcuts: the tables of editor/model/shortcuts.h, which docs/viewer.md repeats.
void Viewer::draw_shortcuts_window(float menu_h) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({display.x * 0.5f, menu_h + 10}, ImGuiCond_FirstUseEver, {0.5f, 0.0f});
  ImGui::SetNextWindowSize({std::min(1100.0f, display.x - 20), std::min(690.0f, display.y - menu_h - 20)},
                           ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.95f);
  if (ImGui::Begin("Keyboard shortcuts", &show_shortcuts_)) {
    ImGui::TextDisabled("A key goes to the panel under the mouse; a text field being edited or a popup keeps them.");
    constexpr ImGuiTableFlags flags =
        ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
    if (ImGui::BeginTable("panels", 5, flags)) {
      for (const char* heading :
           {"key", "over the picture", "over the Nodes canvas", "over the inspector", "over the timeline"})
        ImGui::TableSetupColumn(heading);
      ImGui::TableHeadersRow();
      for (const editor::PanelShortcut& row : editor::panel_shortcuts())
        for (std::string_view cell : {row.key, row.picture, row.canvas, row.inspector, row.timeline}) {
          ImGui::TableNextColumn();
          ImGui::TextWrapped("%.*s", static_cast<int>(cell.size()), cell.data());
        }
      ImGui::EndTable();
    }
    ImGui::Spacing();
    ImGui::TextDisabled("Everywhere but in a text field being edited or a popup:");
    if (ImGui::BeginTable("global", 2, flags)) {
      ImGui::TableSetupColumn("key");
      ImGui::TableSetupColumn("does");
      ImGui::TableHeadersRow();
      for (const editor::GlobalShortcut& row : editor::global_shortcuts())
        for (std::string_view cell : {row.key, row.does}) {
          ImGui::TableNextColumn();
          ImGui::TextWrapped("%.*s", static_cast<int>(cell.size()), cell.data());
        }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

void Viewer::global_shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  // Anywhere but in a text field being edited or a popup (which take their keys).
  if (!io.WantTextInput && !keys_for(editor::KeyTarget::TextField) && !keys_for(editor::KeyTarget::Popup)) {
    const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Z, false)) shift ? redo() : undo();
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Y, false)) redo();
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S, false))
      (shift || doc_->path().empty()) ? void(want_save_as_ = true) : save({});
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_O, false)) want_open_ = true;
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_N, false)) request_new();
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Q, false)) glfwSetWindowShouldClose(window_, GLFW_TRUE);
    if (ctrl && shift && ImGui::IsKeyPressed(GLFW_KEY_M, false)) show_problems_ = !show_problems_;
    if (ctrl && !shift && ImGui::IsKeyPressed(GLFW_KEY_L, false)) toggle_library();
    if (ImGui::IsKeyPressed(GLFW_KEY_F12, false)) want_shot_ = true;
    if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) show_shortcuts_ = !show_shortcuts_;
  }
}

}  // namespace fx::viewer
