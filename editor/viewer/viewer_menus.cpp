// SPDX-License-Identifier: MIT
// The main menu, the path popups (Open, Save As, Screenshot, Export shader), and the prompts that
// guard the document: unsaved changes (Save / Discard / Cancel) and crash recovery.
#include "viewer/viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "model/auto_layout.h"

namespace fx::viewer {

void Viewer::draw_menu() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) request_new();
    if (ImGui::MenuItem("Open...", "Ctrl+O")) want_open_ = true;
    if (ImGui::BeginMenu("Open Recent", !recent_.empty())) {
      for (const auto& r : recent_)
        if (ImGui::MenuItem(r.c_str())) request_open(r);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S")) doc_->path().empty() ? void(want_save_as_ = true) : save({});
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) want_save_as_ = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot...", "F12")) want_shot_ = true;
    if (ImGui::MenuItem("Export shader...")) want_export_ = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) glfwSetWindowShouldClose(window_, GLFW_TRUE);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem(("Undo " + doc_->undo_label()).c_str(), "Ctrl+Z", false, doc_->can_undo())) undo();
    if (ImGui::MenuItem(("Redo " + doc_->redo_label()).c_str(), "Ctrl+Shift+Z", false, doc_->can_redo())) redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Add node...", "Space")) canvas_.open_add_menu();
    if (ImGui::MenuItem("Tidy layout")) {
      auto moves = editor::tidy_layout_commands(doc_->graph(), library_);
      if (moves.empty()) set_status("the layout is already tidy", false);
      apply(moves, false, "tidy layout");
      doc_->seal();
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Node editor", nullptr, &show_nodes_);
    ImGui::MenuItem("Inspector", nullptr, &show_inspector_);
    ImGui::MenuItem("Status line", nullptr, &show_status_);
    ImGui::MenuItem("Problems", "Ctrl+Shift+M", &show_problems_);
    ImGui::MenuItem("Timeline", "Space: play", &show_timeline_);
    ImGui::Separator();
    if (ImGui::MenuItem("Frame the fractal", "F")) frame_fractal();
    if (ImGui::MenuItem("Frame all nodes", "Home")) canvas_.fit_on_next_draw();
    ImGui::MenuItem("Param ports on nodes", nullptr, &canvas_.show_param_ports);
    ImGui::MenuItem("Node previews", nullptr, &show_previews_);
    if (ImGui::MenuItem("Frame selected nodes", "F (over the canvas)")) canvas_.frame_selected_on_next_draw();
    bool fly = camera_.mode == editor::Camera::Mode::Fly;
    if (ImGui::MenuItem("Fly camera", "V", &fly))
      camera_.mode = fly ? editor::Camera::Mode::Fly : editor::Camera::Mode::Orbit;
    // Last, so the items above keep the places that replayed tests (and users' hands) know.
    ImGui::Separator();
    if (ImGui::MenuItem("Library", "Ctrl+L", show_library_)) toggle_library();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Keyboard shortcuts", "F1", &show_shortcuts_);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void Viewer::draw_popups() {
  auto path_popup = [&](bool& want, const char* id, const char* button, auto&& action) {
    if (want) {
      ImGui::OpenPopup(id);
      std::string init = save_as_suggestion().string();
      if (std::string(id) == "Screenshot")
        init = (doc_->path().empty() ? fs::path("screenshot") : fs::path(doc_->path()).replace_extension("")).string() +
               "-shot.png";
      if (std::string(id) == "Export shader") init = fs::path(init).replace_extension(".frag").string();
      std::snprintf(path_buf_, sizeof path_buf_, "%s", init.c_str());
      want = false;
    }
    if (ImGui::BeginPopupModal(id, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::SetNextItemWidth(420);
      ImGui::InputText("path", path_buf_, sizeof path_buf_);
      browser_took_ = false;
      action();
      if (ImGui::Button(button) || ImGui::IsKeyPressed(GLFW_KEY_ENTER) || browser_took_) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return true;
      }
      ImGui::SameLine();
      if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
    }
    return false;
  };
  // Prompts asked for during the last frame open now, so the key that asked does not answer them.
  if (want_unsaved_prompt_) {
    ImGui::OpenPopup("Unsaved changes");
    want_unsaved_prompt_ = false;
  }
  if (want_recovery_prompt_) {
    ImGui::OpenPopup("Recover");
    want_recovery_prompt_ = false;
  }
  auto browse = [&] { browser_took_ = browser_.draw(path_buf_, sizeof path_buf_); };
  if (path_popup(want_open_, "Open", "Open", browse)) request_open(path_buf_);
  if (path_popup(want_save_as_, "Save As", "Save", browse)) {
    save(path_buf_);
    if (continue_after_save_as_ && !doc_->dirty()) continue_pending();
    continue_after_save_as_ = false;
  }
  if (continue_after_save_as_ && !want_save_as_ && !ImGui::IsPopupOpen("Save As")) {
    continue_after_save_as_ = false;  // Save As was cancelled: so is what waited on it
    pending_ = Pending::None;
  }
  if (path_popup(want_shot_, "Screenshot", "Render", [&] {
        ImGui::InputInt2("size", shot_size_);
        ImGui::InputInt("samples", &shot_samples_);
      }))
    screenshot(path_buf_, std::max(1, shot_size_[0]), std::max(1, shot_size_[1]), std::max(1, shot_samples_));
  // The exported targets of the codegen's table (fx/codegen_targets.h), as ImGui's "a\0b\0\0".
  std::vector<Target> exported;
  std::string choices;
  for (const TargetInfo& t : codegen_targets())
    if (t.exported) exported.push_back(t.target), choices += std::string(t.name) + '\0';
  if (path_popup(want_export_, "Export shader", "Export", [&] {
        ImGui::Combo("target", &export_target_, choices.c_str());
        ImGui::Checkbox("bake params into constants", &export_bake_);
      }))
    export_shader(path_buf_, exported.at(static_cast<size_t>(std::clamp(export_target_, 0, int(exported.size()) - 1))),
                  export_bake_);

  draw_unsaved_prompt();
  draw_recovery_prompt();
}

void Viewer::request_open(const fs::path& path) {
  commit_camera();
  if (!doc_->dirty()) {
    open_file(path);
    return;
  }
  pending_ = Pending::Open;
  pending_path_ = path;
  want_unsaved_prompt_ = true;
}

// What waited on the unsaved-changes prompt, now that the changes are saved or discarded.
void Viewer::continue_pending() {
  const Pending what = pending_;
  pending_ = Pending::None;
  if (what == Pending::Close) glfwSetWindowShouldClose(window_, GLFW_TRUE);
  if (what == Pending::Open) open_file(pending_path_);
  if (what == Pending::New) new_document();
}

// Save / Discard / Cancel before anything replaces the document (open, open recent, a dropped
// file, closing). Cancel keeps the edits and their undo history.
void Viewer::draw_unsaved_prompt() {
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const std::string name = doc_->path().empty() ? "the graph" : doc_->path().filename().string();
  if (pending_ == Pending::Open)
    ImGui::Text("Save the changes to %s before opening %s?", name.c_str(), pending_path_.filename().string().c_str());
  else if (pending_ == Pending::New) ImGui::Text("Save the changes to %s before starting a new graph?", name.c_str());
  else ImGui::Text("Save the changes to %s before closing?", name.c_str());
  const bool keys = !ImGui::GetIO().WantTextInput;
  if (ImGui::Button("Save (Enter)") || (keys && ImGui::IsKeyPressed(GLFW_KEY_ENTER, false))) {
    ImGui::CloseCurrentPopup();
    if (doc_->path().empty()) {
      want_save_as_ = true;
      continue_after_save_as_ = true;
    } else {
      save({});
      if (!doc_->dirty()) continue_pending();
      else pending_ = Pending::None;  // the save failed (the status says why): stay
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard (D)") || (keys && ImGui::IsKeyPressed(GLFW_KEY_D, false))) {
    ImGui::CloseCurrentPopup();
    remove_recovery();
    if (pending_ == Pending::Close) doc_->mark_saved();
    set_status("discarded the unsaved changes", false);
    continue_pending();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel (Esc)") || (keys && ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false))) {
    ImGui::CloseCurrentPopup();
    pending_ = Pending::None;
    set_status("kept the unsaved changes", false);
  }
  ImGui::EndPopup();
}

void Viewer::draw_recovery_prompt() {
  if (!ImGui::BeginPopupModal("Recover", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (!offered_recovery_) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  const auto& r = *offered_recovery_;
  const std::string name = r.document.empty() ? std::string("an untitled graph") : r.document.filename().string();
  ImGui::Text("Recover unsaved changes to %s from %s?", name.c_str(), editor::describe_time(r.saved_at).c_str());
  if (!r.document.empty()) ImGui::TextDisabled("%s", r.document.string().c_str());
  const bool keys = !ImGui::GetIO().WantTextInput;
  if (ImGui::Button("Recover (Enter)") || (keys && ImGui::IsKeyPressed(GLFW_KEY_ENTER, false))) {
    ImGui::CloseCurrentPopup();
    try {
      recover(r);
    } catch (const InputError& e) {
      set_status(
          "cannot recover: " + (e.diagnostics().empty() ? std::string(e.what()) : e.diagnostics().front().to_string()),
          true);
    }
    offered_recovery_.reset();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard (D)") || (keys && ImGui::IsKeyPressed(GLFW_KEY_D, false))) {
    ImGui::CloseCurrentPopup();
    std::error_code ec;
    fs::remove(r.file, ec);
    set_status("discarded the recovered changes", false);
    offered_recovery_.reset();
  }
  ImGui::EndPopup();
}

}  // namespace fx::viewer
