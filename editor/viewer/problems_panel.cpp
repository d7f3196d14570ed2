// SPDX-License-Identifier: MIT
// The problems panel and the list behind it.
#include "viewer/problems_panel.h"

#include <imgui.h>

#include <algorithm>
#include <map>

namespace fx::viewer {

void ProblemList::set(const std::string& source, const std::vector<Diagnostic>& diagnostics) {
  std::erase_if(items_, [&](const Problem& p) { return p.source == source; });
  for (const auto& d : diagnostics) items_.push_back({source, d});
}

std::map<std::string, std::string> ProblemList::by_node() const {
  std::map<std::string, std::string> out;
  for (const auto& p : items_)
    if (!p.diagnostic.node_id.empty()) out.emplace(p.diagnostic.node_id, p.diagnostic.message);
  return out;
}

std::string param_in_pointer(const std::string& pointer) {
  const std::string marker = "/params/";
  auto at = pointer.find(marker);
  if (at == std::string::npos || pointer.rfind("/nodes/", 0) != 0) return "";
  std::string name = pointer.substr(at + marker.size());
  return name.substr(0, name.find('/'));
}

std::optional<ProblemTarget> draw_problems(const ProblemList& problems) {
  std::optional<ProblemTarget> clicked;
  if (problems.empty()) {
    ImGui::TextDisabled("No problems.");
    return clicked;
  }
  int row = 0;
  for (const Problem& p : problems.items()) {
    ImGui::PushID(row++);
    const Diagnostic& d = p.diagnostic;
    // Where first, so rows line up: the node, then the field, then what is wrong.
    std::string where = d.node_id.empty() ? std::string("graph") : d.node_id;
    if (!d.pointer.empty()) where += "  " + d.pointer;
    if (d.line > 0) where += "  line " + std::to_string(d.line);
    ImGui::TextColored({1.0f, 0.55f, 0.4f, 1.0f}, "[%s]", p.source.c_str());
    ImGui::SameLine();
    const bool selectable = !d.node_id.empty();
    if (ImGui::Selectable(where.c_str(), false, selectable ? 0 : ImGuiSelectableFlags_Disabled) && selectable)
      clicked = ProblemTarget{d.node_id, param_in_pointer(d.pointer)};
    ImGui::Indent();
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(d.message.c_str());
    ImGui::PopTextWrapPos();
    ImGui::Unindent();
    ImGui::PopID();
  }
  return clicked;
}

}  // namespace fx::viewer
