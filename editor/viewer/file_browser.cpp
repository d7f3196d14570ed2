// SPDX-License-Identifier: MIT
// The browser list; relisted when the folder changes or a second has passed (files written meanwhile).
#include "viewer/file_browser.h"

#include <imgui.h>

#include <cstdio>

namespace fx::viewer {

namespace fs = std::filesystem;

namespace {
void set_path(char* buffer, size_t size, const fs::path& p) { std::snprintf(buffer, size, "%s", p.string().c_str()); }
}  // namespace

bool FileBrowser::draw(char* path, size_t size) {
  fs::path typed(path);
  std::error_code ec;
  fs::path folder = fs::is_directory(typed, ec) ? typed : typed.parent_path();
  if (folder.empty()) folder = ".";
  const std::string key = fs::absolute(folder, ec).lexically_normal().string();
  if (key != listed_ || std::chrono::steady_clock::now() - listed_at_ > std::chrono::seconds(1)) {
    listing_ = editor::list_folder(folder);
    listed_ = key;
    listed_at_ = std::chrono::steady_clock::now();
  }
  const std::string file = fs::is_directory(typed, ec) ? std::string() : typed.filename().string();
  bool take = false;
  if (ImGui::Button("..")) set_path(path, size, listing_.folder.parent_path() / file);
  ImGui::SameLine();
  ImGui::TextDisabled("%s", listing_.folder.string().c_str());
  ImGui::BeginChild("##files", {420, 220}, true);
  if (!listing_.error.empty()) ImGui::TextColored({1.0f, 0.45f, 0.45f, 1.0f}, "%s", listing_.error.c_str());
  for (const auto& e : listing_.entries) {
    const std::string label = e.folder ? e.name + "/" : e.name;
    if (ImGui::Selectable(label.c_str(), !e.folder && e.name == file, ImGuiSelectableFlags_AllowDoubleClick)) {
      if (e.folder) {
        set_path(path, size, listing_.folder / e.name / file);  // keep the file name (Save As)
      } else {
        set_path(path, size, listing_.folder / e.name);
        take = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
      }
    }
  }
  ImGui::EndChild();
  return take;
}

}  // namespace fx::viewer
