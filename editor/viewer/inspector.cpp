// SPDX-License-Identifier: MIT
// Inspector widgets per ParamType.
#include "viewer/inspector.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

#include "fx/group.h"
#include "model/keyframe_edits.h"
#include "model/param_range.h"

namespace fx::viewer {

namespace {
// A vector widget's floats as the param's components: the edited ones as their shortest decimal,
// the others exactly as they were (editor::edited_float).
std::vector<double> edited_floats(const float* f, int n, const std::vector<double>& before) {
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i)
    out[i] = editor::edited_float(f[i], i < static_cast<int>(before.size()) ? before[i] : 0.0);
  return out;
}

// Drag speed for an unbounded value: a hundredth of its size, at least 0.001.
float drag_speed(const ParamDef& p, const std::vector<double>& v) {
  if (p.has_range) return static_cast<float>(std::max(1e-4, (p.max - p.min) / 400.0));
  double m = 0.1;
  for (double c : v) m = std::max(m, std::abs(c));
  return static_cast<float>(m / 100.0);
}

// The key button before an animatable param's widget: a diamond, hollow when the param is not
// animated, dim when it is animated between keys, lit on a key. Returns whether it was clicked.
bool key_button(bool animated, bool on_key) {
  const float h = ImGui::GetFrameHeight();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const bool clicked = ImGui::InvisibleButton("##key", {h * 0.8f, h});
  const bool hovered = ImGui::IsItemHovered();
  const float r = h * 0.3f;
  const ImVec2 c{p.x + h * 0.4f, p.y + h * 0.5f};
  const ImVec2 a{c.x, c.y - r}, b{c.x + r, c.y}, d{c.x, c.y + r}, e{c.x - r, c.y};
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (on_key) dl->AddQuadFilled(a, b, d, e, IM_COL32(255, 200, 60, 255));
  else if (animated) dl->AddQuadFilled(a, b, d, e, IM_COL32(120, 100, 40, 255));
  dl->AddQuad(a, b, d, e, hovered ? IM_COL32(255, 255, 255, 255) : IM_COL32(170, 170, 170, 255), 1.5f);
  if (hovered)
    ImGui::SetTooltip(on_key     ? "on a key: click replaces it with this value"
                      : animated ? "animated: click keys this value at the current time"
                                 : "click to key this param at the current time");
  ImGui::SameLine(0.0f, 2.0f);
  return clicked;
}
}  // namespace

// With nothing selected the inspector edits the graph itself: its title (the window's title and
// the Library's name for it), description and author, as saved in the file.
InspectorResult draw_graph_info(const editor::EditorDocument& doc) {
  InspectorResult result;
  ImGui::TextDisabled("Select a node to edit its parameters. The graph:");
  editor::SetGraphInfo info{doc.graph().title, doc.graph().description, doc.graph().author};
  bool changed = ImGui::InputText("title", &info.title);
  const bool title_done = ImGui::IsItemDeactivatedAfterEdit();
  ImGui::TextDisabled("description");
  changed |= ImGui::InputTextMultiline("##description", &info.description, {-FLT_MIN, ImGui::GetTextLineHeight() * 5});
  const bool description_done = ImGui::IsItemDeactivatedAfterEdit();
  changed |= ImGui::InputText("author", &info.author);
  if (changed) {
    result.commands.push_back(std::move(info));
    result.merge = true;  // the keystrokes of one field are one undo step
  }
  result.seal = title_done || description_done || ImGui::IsItemDeactivatedAfterEdit();
  return result;
}

InspectorResult draw_inspector(const editor::EditorDocument& doc, double seconds, bool graph_info) {
  InspectorResult result;
  if (doc.selection.empty() && graph_info) return draw_graph_info(doc);
  if (doc.selection.empty()) {
    ImGui::TextDisabled("Select a node to edit its parameters.");
    return result;
  }
  if (doc.selection.size() != 1) {
    ImGui::TextDisabled("%d nodes selected.", static_cast<int>(doc.selection.size()));
    return result;
  }
  const Node* node = doc.graph().find(*doc.selection.begin());
  const NodeDef* def = node ? node_def_of(*node, doc.library()) : nullptr;  // groups: their exposed params
  if (!def) return result;
  ImGui::Text("%s", node->id.c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("%s / %s", def->category.c_str(), def->name.c_str());
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("%s", def->doc.c_str());
  ImGui::TextDisabled(
      "Ctrl+click a slider to type a value (past the slider's span, up to the param's limits); right-click resets.");
  ImGui::PopTextWrapPos();
  ImGui::Separator();
  // Widgets leave room for the longest label, so none is cut off ("shadow_footprint").
  float label_width = 0.0f;
  for (const ParamDef& p : def->params) label_width = std::max(label_width, ImGui::CalcTextSize(p.name.c_str()).x);
  ImGui::PushItemWidth(-(label_width + ImGui::GetStyle().ItemInnerSpacing.x + 2.0f));
  for (const ParamDef& p : def->params) {
    ImGui::PushID(p.name.c_str());
    const Link* driver = nullptr;
    for (const auto& l : doc.graph().links)
      if (l.to.node == node->id && l.to.port == p.name) driver = &l;
    if (driver) {
      ImGui::Text("%s", p.name.c_str());
      ImGui::SameLine();
      ImGui::TextDisabled("driven by %s", driver->from.node.c_str());
      ImGui::PopID();
      continue;
    }
    // An animated param shows (and edits) its value at the timeline's time.
    const AnimationTrack* track = is_animatable(p.type) ? editor::find_track(doc.graph(), node->id, p.name) : nullptr;
    const bool on_key = track && editor::key_at(*track, seconds, editor::timing_of(doc.graph()).fps);
    Value current = editor::value_at(doc.graph(), *node, p, seconds);
    if (is_animatable(p.type) && key_button(track != nullptr, on_key))
      result.commands.push_back(editor::set_key(doc.graph(), doc.library(), node->id, p.name, seconds, current));
    if (track)
      ImGui::PushStyleColor(ImGuiCol_FrameBg,
                            on_key ? ImVec4(0.45f, 0.36f, 0.08f, 1.0f) : ImVec4(0.18f, 0.34f, 0.16f, 1.0f));
    std::vector<double> v = value_components(current, p.options);
    float f[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < v.size() && i < 4; ++i) f[i] = static_cast<float>(v[i]);
    const float lo = static_cast<float>(p.min), hi = static_cast<float>(p.max);
    bool changed = false;
    Value next = current;
    const char* label = p.name.c_str();
    if (p.name == doc.focused_param) ImGui::SetKeyboardFocusHere();  // a problem about it was clicked
    switch (p.type) {
      case ParamType::Float: {
        // Sliders span the soft range; a value typed past it (Ctrl+click) is kept up to the hard range.
        if (auto r = editor::slider_range(p, f[0])) {
          changed = ImGui::SliderFloat(label, f, static_cast<float>(r->lo), static_cast<float>(r->hi), "%.4g",
                                       r->logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
        } else {
          changed = ImGui::DragFloat(label, f, drag_speed(p, v));
        }
        next = editor::clamp_to_hard_range(p, editor::edited_float(f[0], v.empty() ? 0.0 : v[0]));
        break;
      }
      case ParamType::Int: {
        int i = static_cast<int>(v.empty() ? 0 : v[0]);
        auto r = editor::slider_range(p, i);
        if (r && (r->logarithmic || r->soft || r->hi - r->lo <= 256))
          changed = ImGui::SliderInt(label, &i, static_cast<int>(r->lo), static_cast<int>(r->hi), "%d",
                                     r->logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
        else changed = ImGui::DragInt(label, &i, 1.0f, static_cast<int>(p.min), static_cast<int>(p.max));
        next = std::round(editor::clamp_to_hard_range(p, i));
        break;
      }
      case ParamType::Bool: {
        bool b = std::holds_alternative<bool>(current) && std::get<bool>(current);
        changed = ImGui::Checkbox(label, &b);
        next = b;
        break;
      }
      case ParamType::Vec2:
      case ParamType::Vec3:
      case ParamType::Vec4: {
        int n = component_count(p.type);
        float speed = drag_speed(p, v);
        float dlo = p.has_range ? lo : 0.0f, dhi = p.has_range ? hi : 0.0f;
        changed = n == 2   ? ImGui::DragFloat2(label, f, speed, dlo, dhi, "%.4g")
                  : n == 3 ? ImGui::DragFloat3(label, f, speed, dlo, dhi, "%.4g")
                           : ImGui::DragFloat4(label, f, speed, dlo, dhi, "%.4g");
        next = edited_floats(f, n, v);
        break;
      }
      case ParamType::Color:
        changed = ImGui::ColorEdit3(label, f, ImGuiColorEditFlags_Float);
        next = edited_floats(f, 3, v);
        break;
      case ParamType::Enum: {
        int index = v.empty() ? 0 : static_cast<int>(v[0]);
        const std::string preview = index >= 0 && index < static_cast<int>(p.options.size()) ? p.options[index] : "?";
        if (ImGui::BeginCombo(label, preview.c_str())) {
          for (size_t k = 0; k < p.options.size(); ++k)
            if (ImGui::Selectable(p.options[k].c_str(), static_cast<int>(k) == index)) {
              next = p.options[k];
              changed = true;
            }
          ImGui::EndCombo();
        }
        break;
      }
    }
    if (track) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered() && !p.doc.empty())
      ImGui::SetTooltip("%s\n(right-click: reset to default)", p.doc.c_str());
    if (ImGui::IsItemClicked(ImGuiMouseButton_Right)) result.commands.push_back(editor::ResetParam{node->id, p.name});
    if (changed && track) {  // editing an animated param keys it at the current time (docs/viewer.md)
      result.commands.push_back(editor::set_key(doc.graph(), doc.library(), node->id, p.name, seconds, next));
      result.merge = true;
    } else if (changed) {
      result.commands.push_back(editor::SetParam{node->id, p.name, next});
      result.merge = true;
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) result.seal = true;
    ImGui::PopID();
  }
  ImGui::PopItemWidth();
  return result;
}

}  // namespace fx::viewer
