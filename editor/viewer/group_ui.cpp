// SPDX-License-Identifier: MIT
// The group parts of the canvas and the inspector (group_ui.h).
#include "viewer/group_ui.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "fx/group.h"

namespace fx::viewer {

namespace {

// ImGui 1.86 selects all of a single-line field's text when code gives it the keyboard, so a key
// typed after that replaces what was typed before it. Until the field has been active for a frame,
// typed characters are taken here (out of ImGui's queue) and the cursor is put after them.
struct EarlyTyping {
  bool was_active = false;
  bool collapse = false;  // put the cursor at the end on the frame the field takes the keyboard
};
int cursor_to_end_once(ImGuiInputTextCallbackData* data) {
  auto* early = static_cast<EarlyTyping*>(data->UserData);
  if (!early->was_active && early->collapse)
    data->CursorPos = data->SelectionStart = data->SelectionEnd = data->BufTextLen;
  return 0;
}
// Appends the characters typed this frame to `buf` (replacing it first when `replace`) and takes
// them out of ImGui's queue. Returns whether there were any.
bool take_typed(char* buf, size_t size, bool replace) {
  ImVector<ImWchar>& queue = ImGui::GetIO().InputQueueCharacters;
  size_t len = replace ? 0 : std::strlen(buf);
  bool any = false;
  for (ImWchar c : queue)
    if (c > ' ' && c < 127 && len + 1 < size) {
      buf[len++] = static_cast<char>(c);
      any = true;
    }
  if (any) buf[len] = '\0';
  queue.resize(0);
  return any;
}

// The name popups' frame (Save group as node, Rename node): opened on the frame after it was
// asked for, then the modal begun. False while it is not open.
bool begin_name_popup(const char* title, bool& want_open) {
  if (want_open) {
    ImGui::OpenPopup(title);
    want_open = false;
  }
  return ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
}

// Their buttons, then the popup's end: `confirm` or Enter in the field returns `text` when it is
// not empty; Cancel or Escape closes without.
std::optional<std::string> end_name_popup(const char* confirm, bool enter, const char* text) {
  std::optional<std::string> chosen;
  if ((ImGui::Button(confirm) || enter) && text[0]) {
    chosen = text;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return chosen;
}

}  // namespace

bool focused_text_field(const char* id, const char* hint, char* buf, size_t size, bool& active,
                        ImGuiInputTextFlags flags) {
  if (ImGui::IsWindowAppearing()) {
    ImGui::SetKeyboardFocusHere();
    active = false;
  }
  EarlyTyping early{active, false};
  if (!active) early.collapse = take_typed(buf, size, false) || buf[0] != '\0';
  const bool result = ImGui::InputTextWithHint(id, hint, buf, size, flags | ImGuiInputTextFlags_CallbackAlways,
                                               cursor_to_end_once, &early);
  active = ImGui::IsItemActive();
  return result;
}

std::optional<size_t> draw_breadcrumb(const editor::GroupPath& path) {
  std::optional<size_t> clicked;
  ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, {4, 1});
  for (size_t depth = 0; depth < path.size(); ++depth) {
    ImGui::PushID(static_cast<int>(depth));
    if (ImGui::SmallButton(depth == 0 ? "graph" : path[depth - 1].c_str())) clicked = depth;
    ImGui::PopID();
    ImGui::SameLine(0.0f, 4.0f);
    ImGui::TextUnformatted(">");
    ImGui::SameLine(0.0f, 4.0f);
  }
  ImGui::TextColored({1.0f, 0.8f, 0.35f, 1.0f}, "%s", path.empty() ? "graph" : path.back().c_str());
  ImGui::SameLine(0.0f, 16.0f);
  ImGui::TextDisabled("inside a group: Tab or Esc goes up");
  ImGui::PopStyleVar();
  return clicked;
}

void SaveGroupPopup::open(const std::string& group_id) {
  id_ = group_id;
  want_open_ = true;
  name_[0] = '\0';
}

std::optional<std::string> SaveGroupPopup::draw() {
  if (!begin_name_popup("Save group as node", want_open_)) return std::nullopt;
  ImGui::Text("Group '%s' as a node type in %s", id_.c_str(), user_node_folder().string().c_str());
  const bool enter = focused_text_field("##name", "node type name (letters, digits, _)", name_, sizeof name_, active_,
                                        ImGuiInputTextFlags_EnterReturnsTrue);
  return end_name_popup("Save", enter, name_);
}

void RenamePopup::open(const std::string& node_id) {
  id_ = node_id;
  want_open_ = true;
  typed_ = false;
  std::snprintf(name_, sizeof name_, "%s", node_id.c_str());
}

std::optional<std::string> RenamePopup::draw() {
  if (!begin_name_popup("Rename node", want_open_)) return std::nullopt;
  ImGui::Text("New id for '%s' (letters, digits and _; its links follow)", id_.c_str());
  if (ImGui::IsWindowAppearing()) {
    ImGui::SetKeyboardFocusHere();
    active_ = false;
  }
  // Until the field has the keyboard, what is typed replaces the old id (as typing over the
  // selected id does once it has), and the keys after it add to it.
  EarlyTyping early{active_, false};
  if (!active_ && take_typed(name_, sizeof name_, !typed_)) typed_ = true;
  early.collapse = typed_;
  const bool enter = ImGui::InputText("##id", name_, sizeof name_,
                                      ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackAlways,
                                      cursor_to_end_once, &early);
  active_ = ImGui::IsItemActive();
  return end_name_popup("OK", enter, name_);
}

namespace {

// One row per param of the inner nodes of group `id` (at `path` in `top`; only node `only` when
// set): the expose box, and for an exposed param its name, range and doc (Enter applies).
void expose_rows(const editor::EditorDocument& top, const editor::GroupPath& path, const std::string& id,
                 const Group& group, const std::string& only, std::vector<editor::Command>& out) {
  ImGui::PushID("expose");
  for (const Node& n : group.graph.nodes) {
    if (!only.empty() && n.id != only) continue;
    const NodeDef* def = node_def_of(n, top.library());
    if (!def || def->params.empty()) continue;
    if (only.empty()) ImGui::TextDisabled("%s", n.id.c_str());
    for (const ParamDef& p : def->params) {
      ImGui::PushID((n.id + "." + p.name).c_str());
      const Endpoint target{n.id, p.name};
      auto it =
          std::find_if(group.params.begin(), group.params.end(), [&](const GroupParam& g) { return g.to == target; });
      bool on = it != group.params.end();
      if (ImGui::Checkbox(p.name.c_str(), &on)) out.push_back(editor::set_exposed(top, id, target, on, path));
      if (it != group.params.end()) {
        ImGui::Indent();
        GroupParam updated = *it;
        char name[64], doc[256];
        std::snprintf(name, sizeof name, "%s", it->name.c_str());
        std::snprintf(doc, sizeof doc, "%s", it->doc.c_str());
        bool edited = ImGui::InputText("name", name, sizeof name, ImGuiInputTextFlags_EnterReturnsTrue);
        if (p.type == ParamType::Float || p.type == ParamType::Int) {
          float range[2] = {static_cast<float>(it->range ? (*it->range)[0] : p.min),
                            static_cast<float>(it->range ? (*it->range)[1] : p.max)};
          if (ImGui::InputFloat2("range", range, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue)) {
            updated.range = std::array<double, 2>{range[0], range[1]};
            edited = true;
          }
        }
        edited |= ImGui::InputText("doc", doc, sizeof doc, ImGuiInputTextFlags_EnterReturnsTrue);
        updated.name = name;
        updated.doc = doc;
        if (edited) out.push_back(editor::edit_exposed(top, id, it->name, updated, path));
        ImGui::Unindent();
      }
      ImGui::PopID();
    }
  }
  ImGui::PopID();
}

}  // namespace

InspectorResult draw_inspector_in_scope(editor::EditorDocument& top, editor::GroupScope& scope, double seconds,
                                        std::string& message) {
  auto inner = scope.open(top);
  editor::EditorDocument& shown = inner ? *inner : top;
  if (inner) inner->focused_param = top.focused_param;
  InspectorResult r = draw_inspector(shown, seconds, /*graph_info=*/!inner);
  std::vector<editor::Command> exposes;
  try {
    const Node* n = shown.selection.size() == 1 ? shown.graph().find(*shown.selection.begin()) : nullptr;
    if (n && n->group) {
      ImGui::Separator();
      ImGui::TextUnformatted("Expose on the group (default: the current value)");
      expose_rows(top, scope.path(), n->id, *n->group, "", exposes);
    }
    if (inner && n) {
      const editor::GroupPath parent(scope.path().begin(), scope.path().end() - 1);
      const Node* g = editor::graph_at(top.graph(), parent)->find(scope.path().back());
      ImGui::Separator();
      ImGui::Text("Expose on group '%s'", g->id.c_str());
      expose_rows(top, parent, g->id, *g->group, n->id, exposes);
    }
    if (inner) {
      auto lifted = scope.lift(top, *inner, r.commands, r.merge);
      r.commands.clear();
      if (lifted) r.commands.push_back(std::move(*lifted));
    }
  } catch (const std::invalid_argument& e) {
    message = e.what();
    r.commands.clear();
    exposes.clear();
  }
  r.commands.insert(r.commands.end(), exposes.begin(), exposes.end());
  return r;
}

}  // namespace fx::viewer
