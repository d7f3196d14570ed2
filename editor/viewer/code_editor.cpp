// SPDX-License-Identifier: MIT
// The code node's editor in the inspector (viewer/code_editor.h).
#include "viewer/code_editor.h"

#include <imgui.h>
#include <imgui_internal.h>  // the active item's id (editing()), the field's scroll (line numbers)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "fx/code_node.h"
#include "fx/glsl_validator.h"
#include "fx/graph_validation.h"
#include "model/code_commands.h"

namespace fx::viewer {

namespace {

// Quiet time after the last keystroke before the text is checked: a burst of typing is one check.
constexpr std::chrono::milliseconds kDebounce{300};

// ImGui grows the std::string it edits through this callback (no fixed buffer, no size limit
// below the node's own kMaxCodeBodyBytes, which validation enforces).
int resize_string(ImGuiInputTextCallbackData* data) {
  if (data->EventFlag == ImGuiInputTextFlags_CallbackResize) {
    auto* text = static_cast<std::string*>(data->UserData);
    text->resize(static_cast<size_t>(data->BufTextLen));
    data->Buf = text->data();
  }
  return 0;
}

bool input_multiline(const char* label, std::string& text, const ImVec2& size) {
  if (text.capacity() < 64) text.reserve(64);
  const bool changed = ImGui::InputTextMultiline(label, text.data(), text.capacity() + 1, size,
                                                 ImGuiInputTextFlags_AllowTabInput | ImGuiInputTextFlags_CallbackResize,
                                                 resize_string, &text);
  // ImGui keeps the buffer NUL-terminated; a shorter text leaves the string's size behind.
  if (changed) text.resize(std::char_traits<char>::length(text.c_str()));
  return changed;
}

// The gutter's width for `text`: its line count's digits (two at least) in the current font.
float gutter_width(const std::string& text) {
  const int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  const int digits = std::max(2, static_cast<int>(std::to_string(lines).size()));
  return ImGui::CalcTextSize("0").x * static_cast<float>(digits) + 2.0f * ImGui::GetStyle().ItemInnerSpacing.x;
}

// Line numbers left of the multiline field just drawn (the last item), in its font and scrolled
// with it, so an error's "line 3" can be found; lines with an error are red. ImGui 1.86 keeps the
// field's scroll in a child window named "<parent>/<label>_<id>".
void draw_line_numbers(const std::string& text, const char* label, float gutter, const std::vector<int>& error_lines) {
  const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  char child_name[256];
  std::snprintf(child_name, sizeof child_name, "%s/%s_%08X", ImGui::GetCurrentWindow()->Name, label,
                ImGui::GetItemID());
  const ImGuiWindow* child = ImGui::FindWindowByName(child_name);
  const float scroll = child != nullptr ? child->Scroll.y : 0.0f;
  const float line_h = ImGui::GetFontSize(), pad = ImGui::GetStyle().FramePadding.y;
  const int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect({min.x - gutter, min.y}, {min.x, max.y}, true);
  const int first = std::max(0, static_cast<int>((scroll - pad) / line_h));
  for (int i = first; i < lines; ++i) {
    const float y = min.y + pad + static_cast<float>(i) * line_h - scroll;
    if (y > max.y) break;
    const std::string number = std::to_string(i + 1);
    const bool bad = std::find(error_lines.begin(), error_lines.end(), i + 1) != error_lines.end();
    const float x = min.x - ImGui::GetStyle().ItemInnerSpacing.x - ImGui::CalcTextSize(number.c_str()).x;
    dl->AddText({x, y}, bad ? IM_COL32(255, 115, 115, 255) : ImGui::GetColorU32(ImGuiCol_TextDisabled), number.c_str());
  }
  dl->PopClipRect();
}

bool ready(const std::future<CodeEditor::Check>& f) {
  return f.valid() && f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

}  // namespace

bool CodeEditor::editing() const { return field_id_ != 0 && ImGui::GetActiveID() == field_id_; }

CodeEditor::Check check_code_body(Graph graph, const NodeLibrary& library, const std::string& id, std::string body) {
  CodeEditor::Check check;
  check.node_id = id;
  check.body = body;
  Node* node = graph.find(id);
  if (!node || !node->code) return check;
  node->code = with_code_body(*node->code, std::move(body));
  // Problems before glslang (a $param the node does not declare, a body over the size limit).
  for (const Diagnostic& d : validate_graph(graph, library))
    if (d.node_id == id) check.errors.push_back({0, d.message});
  if (!check.errors.empty()) return check;
  try {
    const GeneratedShader shader = generate_shader(graph, library, {Target::Glsl, false});
    const ValidationResult result = validate_generated(shader);
    for (const ShaderMessage& e : result.errors) {
      const GeneratedShader::LineOrigin* origin = shader.origin_of_line(e.line);
      if (origin && origin->code_body && origin->node_id == id) check.errors.push_back({origin->line, e.message});
      else if (!origin || origin->node_id == id) check.errors.push_back({0, e.message});
    }
    // An error elsewhere (another node) is not this body's: it does not stop the edit.
    check.ok = check.errors.empty();
  } catch (const InputError&) {
    // The graph cannot be generated for a reason outside this node (a required input left
    // unconnected): the body itself is fine as far as it can be checked.
    check.ok = true;
  }
  return check;
}

CodeEditor::~CodeEditor() {
  if (pending_.valid()) pending_.wait();
}

void CodeEditor::start_check(const editor::EditorDocument& doc) {
  // A copy of the graph and the library: the worker never reads what the UI thread changes.
  pending_ = std::async(std::launch::async, check_code_body, doc.graph(), doc.library(), node_id_, text_);
  edited_ = false;
}

InspectorResult CodeEditor::draw(const editor::EditorDocument& doc, ImFont* mono) {
  InspectorResult result;
  const std::string id = doc.selection.size() == 1 ? *doc.selection.begin() : std::string();
  const Node* node = id.empty() ? nullptr : doc.graph().find(id);
  if (!node || !node->code) {
    node_id_.clear();
    shown_.reset();
    return result;
  }
  // Another node, or the document's body changed under the editor (undo, redo, a reload) while
  // nothing typed waits: show the document's text.
  if (id != node_id_ || (node->code != shown_ && !edited_ && !pending_.valid())) {
    if (id != node_id_) last_ = {};
    node_id_ = id;
    text_ = node->code->instance_glsl;
    edited_ = false;
    param_problem_.clear();
  }
  shown_ = node->code;

  // A finished check: a body that compiles becomes the document's (merged into the burst's step).
  if (ready(pending_)) {
    last_ = pending_.get();
    if (last_.node_id == node_id_) {
      if (last_.ok) {
        std::cerr << "fxplorer view: code '" << node_id_ << "' compiles\n";
        if (last_.body != node->code->instance_glsl) {
          std::string problem;
          if (auto command = editor::set_code_body(doc, node_id_, last_.body, problem)) {
            result.commands.push_back(std::move(*command));
            result.merge = true;
            result.seal = !field_active_;  // typed, left the field, then checked: the burst is over
          } else {
            last_.ok = false;
            last_.errors.push_back({0, problem});
          }
        }
      } else {
        for (const BodyError& e : last_.errors)
          std::cerr << "fxplorer view: code '" << node_id_ << "' body line " << e.line << ": " << e.message << "\n";
      }
    }
    if (restart_) {  // typed during the check: check the newest text now
      edited_ = true;
      restart_ = false;
    }
  }
  const auto now = std::chrono::steady_clock::now();
  if (edited_ && now - last_edit_ >= kDebounce) {
    if (pending_.valid()) {  // one check at a time; the newest text next
      restart_ = true;
      edited_ = false;
    } else {
      start_check(doc);
    }
  }

  ImGui::Separator();
  ImGui::Text("Code");
  ImGui::SameLine();
  ImGui::TextDisabled("(%s: %s)", std::string(port_type_name(node->code->output)).c_str(),
                      "$param, @input(...); checked as you type");
  const float line_h = ImGui::GetTextLineHeightWithSpacing();
  const float errors_h = line_h * static_cast<float>(std::min<size_t>(last_.errors.size(), 6) + 4);
  const float height = std::max(line_h * 6.0f, ImGui::GetContentRegionAvail().y - errors_h - line_h * 6.0f);
  ImGui::PushFont(mono);
  const float gutter = gutter_width(text_);
  ImGui::Indent(gutter);
  if (input_multiline("##code", text_, {-1.0f, height})) {
    edited_ = true;
    last_edit_ = now;
  }
  ImGui::Unindent(gutter);
  std::vector<int> error_lines;
  if (last_.node_id == node_id_)
    for (const BodyError& e : last_.errors) error_lines.push_back(e.line);
  draw_line_numbers(text_, "##code", gutter, error_lines);
  ImGui::PopFont();
  // Typing, then leaving the field, ends the burst: the next typing is a new undo step.
  field_active_ = ImGui::IsItemActive();
  field_id_ = ImGui::GetItemID();
  if (ImGui::IsItemDeactivated()) result.seal = true;

  const bool checking = edited_ || pending_.valid() || restart_;
  if (checking) {
    ImGui::TextDisabled("checking...");
  } else if (last_.node_id == node_id_ && !last_.errors.empty()) {
    ImGui::TextColored({1.0f, 0.45f, 0.45f, 1.0f}, "does not compile (the last valid body draws):");
    ImGui::PushTextWrapPos(0.0f);
    for (size_t k = 0; k < last_.errors.size() && k < 6; ++k) {
      const BodyError& e = last_.errors[k];
      if (e.line > 0) ImGui::TextColored({1.0f, 0.6f, 0.5f, 1.0f}, "line %d: %s", e.line, e.message.c_str());
      else ImGui::TextColored({1.0f, 0.6f, 0.5f, 1.0f}, "%s", e.message.c_str());
    }
    ImGui::PopTextWrapPos();
  } else if (last_.node_id == node_id_ && last_.ok) {
    ImGui::TextColored({0.5f, 0.9f, 0.5f, 1.0f}, "compiles");
  }
  draw_params(doc, result);
  return result;
}

void CodeEditor::draw_params(const editor::EditorDocument& doc, InspectorResult& result) {
  const NodeDef& def = *shown_;
  ImGui::Separator();
  ImGui::TextDisabled("params (each a uniform: $name in the body)");
  std::string problem;
  for (const ParamDef& p : def.params) {
    ImGui::PushID(p.name.c_str());
    ImGui::Text("%s", p.name.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("%s", std::string(param_type_name(p.type)).c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) {
      if (auto c = editor::remove_code_param(doc, node_id_, p.name, problem)) result.commands.push_back(std::move(*c));
      else param_problem_ = "cannot remove '" + p.name + "': " + problem;
    }
    if (p.type == ParamType::Float) {  // its range and default on a line of their own
      float range[2] = {static_cast<float>(p.min), static_cast<float>(p.max)};
      float def_value = static_cast<float>(value_components(p.default_value).at(0));
      ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.4f);
      // Typed, applied on Enter: a declaration is part of the program (a new range is a new
      // shader), so it is rebuilt once per edit, not per drag step.
      const bool range_changed = ImGui::InputFloat2("min, max", range, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue);
      ImGui::SameLine();
      ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);
      const bool default_changed =
          ImGui::InputFloat("default", &def_value, 0.0f, 0.0f, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue);
      ImGui::PopItemWidth();
      ImGui::PopItemWidth();
      if (range_changed || default_changed) {
        NodeDef next = def;
        ParamDef& q =
            *std::find_if(next.params.begin(), next.params.end(), [&](const ParamDef& x) { return x.name == p.name; });
        q.min = std::min(range[0], range[1]);
        q.max = std::max(range[0], range[1]);
        q.has_range = true;
        q.default_value = std::clamp(static_cast<double>(def_value), q.min, q.max);
        if (auto c = editor::set_code_def(doc, node_id_, next, "declare params of", problem)) {
          c->merge_key.clear();  // each declaration its own undo step
          result.commands.push_back(std::move(*c));
        } else {
          param_problem_ = problem;
        }
      }
    }
    ImGui::PopID();
  }
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::InputText("##new_param", new_param_, sizeof new_param_);
  ImGui::PopItemWidth();
  ImGui::SameLine();
  if (ImGui::Button("add float param")) {
    ParamDef p;
    p.name = new_param_;
    p.type = ParamType::Float;
    p.default_value = 1.0;
    p.min = 0.0;
    p.max = 10.0;
    p.has_range = true;
    if (auto c = editor::add_code_param(doc, node_id_, p, problem)) {
      result.commands.push_back(std::move(*c));
      param_problem_.clear();
    } else {
      param_problem_ = "cannot add '" + p.name + "': " + problem;
    }
  }
  if (!param_problem_.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored({1.0f, 0.45f, 0.45f, 1.0f}, "%s", param_problem_.c_str());
    ImGui::PopTextWrapPos();
  }
}

}  // namespace fx::viewer
