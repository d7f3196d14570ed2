// The node canvas (after the canvas example in imgui_demo.cpp): links in one draw-list channel,
// node bodies over them in another; every edit leaves as a command.
#include "viewer/node_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fx::viewer {

using editor::Command;

namespace {
constexpr float kNodeWidth = 190.0f, kHeader = 22.0f, kRow = 17.0f, kPortRadius = 5.0f;

ImVec2 operator+(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
ImVec2 operator-(ImVec2 a, ImVec2 b) { return {a.x - b.x, a.y - b.y}; }
ImVec2 operator*(ImVec2 a, float s) { return {a.x * s, a.y * s}; }
float dist2(ImVec2 a, ImVec2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

ImVec2 bezier(ImVec2 p0, ImVec2 p1, ImVec2 p2, ImVec2 p3, float t) {
  float u = 1 - t;
  return p0 * (u * u * u) + p1 * (3 * u * u * t) + p2 * (3 * u * t * t) + p3 * (t * t * t);
}

// A link leaves an output to the right and enters an input from the left.
void link_curve(ImVec2 a, ImVec2 b, float zoom, ImVec2& c1, ImVec2& c2) {
  float dx = std::max(40.0f * zoom, std::abs(b.x - a.x) * 0.5f);
  c1 = {a.x + dx, a.y};
  c2 = {b.x - dx, b.y};
}

bool near_link(ImVec2 a, ImVec2 b, float zoom, ImVec2 m, float radius) {
  ImVec2 c1, c2;
  link_curve(a, b, zoom, c1, c2);
  for (int i = 0; i <= 24; ++i)
    if (dist2(bezier(a, c1, c2, b, i / 24.0f), m) < radius * radius) return true;
  return false;
}
}  // namespace

ImU32 port_color(PortType type) {
  switch (type) {
    case PortType::Sdf: return IM_COL32(90, 170, 255, 255);
    case PortType::Fold: return IM_COL32(255, 150, 60, 255);
    case PortType::Color: return IM_COL32(240, 210, 70, 255);
    case PortType::Light: return IM_COL32(250, 250, 200, 255);
    case PortType::Effect: return IM_COL32(190, 110, 240, 255);
    case PortType::Float: return IM_COL32(150, 150, 150, 255);
    case PortType::Vec3: return IM_COL32(110, 210, 150, 255);
    default: return IM_COL32(200, 200, 200, 255);
  }
}

ImVec2 NodeCanvas::to_screen(ImVec2 origin, const std::array<double, 2>& p) const {
  return origin + scroll + ImVec2{static_cast<float>(p[0]), static_cast<float>(p[1])} * zoom;
}
ImVec2 NodeCanvas::to_canvas(ImVec2 origin, ImVec2 s) const { return (s - origin - scroll) * (1.0f / zoom); }

void NodeCanvas::layout(const editor::EditorDocument& doc, ImVec2 origin, std::vector<Box>& boxes,
                        std::vector<Port>& ports) const {
  const Graph& g = doc.graph();
  auto linked = [&](const std::string& node, const std::string& port) {
    return std::any_of(g.links.begin(), g.links.end(), [&](const Link& l) { return l.to.node == node && l.to.port == port; });
  };
  for (const Node& n : g.nodes) {
    Box b;
    b.node = &n;
    b.def = doc.library().find(n.type);
    b.min = to_screen(origin, n.position);
    float y = b.min.y + kHeader * zoom + kRow * zoom * 0.5f;
    if (b.def) {
      if (b.def->output != PortType::None)
        ports.push_back({n.id, "out", b.def->output, true, false, false, {b.min.x + kNodeWidth * zoom, b.min.y + kHeader * zoom * 0.5f}});
      for (const auto& in : b.def->inputs) {
        ports.push_back({n.id, in.name, in.type, false, false, linked(n.id, in.name), {b.min.x, y}});
        y += kRow * zoom;
      }
      for (const auto& p : b.def->params)
        if (auto t = editor::param_port_type(p)) {
          ports.push_back({n.id, p.name, *t, false, true, linked(n.id, p.name), {b.min.x, y}});
          y += kRow * zoom;
        }
    }
    b.max = {b.min.x + kNodeWidth * zoom, y - kRow * zoom * 0.5f + 4.0f * zoom};
    boxes.push_back(b);
  }
}

CanvasResult NodeCanvas::draw(editor::EditorDocument& doc, const std::map<std::string, std::string>& errors) {
  CanvasResult result;
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImVec2 size = ImGui::GetContentRegionAvail();
  size.x = std::max(size.x, 50.0f);
  size.y = std::max(size.y, 50.0f);
  ImGui::InvisibleButton("canvas", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  const bool focused = ImGui::IsWindowFocused();
  const ImVec2 mouse = io.MousePos;

  if (fit_ && !doc.graph().nodes.empty()) {
    fit_ = false;
    float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
    for (const auto& n : doc.graph().nodes) {
      x0 = std::min(x0, float(n.position[0]));
      y0 = std::min(y0, float(n.position[1]));
      x1 = std::max(x1, float(n.position[0]) + kNodeWidth);
      y1 = std::max(y1, float(n.position[1]) + 140.0f);
    }
    zoom = std::clamp(std::min((size.x - 40) / (x1 - x0), (size.y - 30) / (y1 - y0)), 0.3f, 1.0f);
    scroll = {20.0f - x0 * zoom + std::max(0.0f, (size.x - 40 - (x1 - x0) * zoom) * 0.5f), 12.0f - y0 * zoom};
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin, origin + size, true);
  dl->AddRectFilled(origin, origin + size, IM_COL32(28, 28, 34, 230));
  const float grid = 32.0f * zoom;
  for (float x = std::fmod(scroll.x, grid); x < size.x; x += grid)
    dl->AddLine({origin.x + x, origin.y}, {origin.x + x, origin.y + size.y}, IM_COL32(200, 200, 200, 20));
  for (float y = std::fmod(scroll.y, grid); y < size.y; y += grid)
    dl->AddLine({origin.x, origin.y + y}, {origin.x + size.x, origin.y + y}, IM_COL32(200, 200, 200, 20));

  std::vector<Box> boxes;
  std::vector<Port> ports;
  layout(doc, origin, boxes, ports);
  const Graph& g = doc.graph();
  auto find_port = [&](const std::string& node, const std::string& name, bool output) -> const Port* {
    for (const auto& p : ports)
      if (p.node == node && p.name == name && p.output == output) return &p;
    return nullptr;
  };
  const float hit = (kPortRadius + 4.0f) * zoom;
  const Port* port_under = nullptr;
  for (const auto& p : ports)
    if (dist2(p.pos, mouse) < hit * hit) port_under = &p;
  const Box* box_under = nullptr;
  for (const auto& b : boxes)
    if (mouse.x >= b.min.x && mouse.x <= b.max.x && mouse.y >= b.min.y && mouse.y <= b.max.y) box_under = &b;
  const Link* link_under = nullptr;
  if (!port_under && !box_under)
    for (const auto& l : g.links) {
      const Port* a = find_port(l.from.node, "out", true);
      const Port* b = find_port(l.to.node, l.to.port, false);
      if (a && b && near_link(a->pos, b->pos, zoom, mouse, 6.0f)) link_under = &l;
    }

  // ---- mouse
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    press_ = mouse;
    if (port_under) {
      drag_ = Drag::Link;
      detaching_.reset();
      link_start_ = *port_under;
      if (!port_under->output && port_under->linked)
        for (const auto& l : g.links)
          if (l.to.node == port_under->node && l.to.port == port_under->name) {
            detaching_ = l;  // lift the link off this input and carry it from its source
            if (const Port* src = find_port(l.from.node, "out", true)) link_start_ = *src;
          }
      checks_.clear();
      for (const auto& p : ports) {
        if (p.output == link_start_.output || p.node == link_start_.node) continue;
        Endpoint from = link_start_.output ? Endpoint{link_start_.node, "out"} : Endpoint{p.node, "out"};
        Endpoint to = link_start_.output ? Endpoint{p.node, p.name} : Endpoint{link_start_.node, link_start_.name};
        if (detaching_ && detaching_->from == from && detaching_->to == to) {
          checks_[key(p)] = {true, "", detaching_};
          continue;
        }
        checks_[key(p)] = doc.check_connect(from, to);
      }
    } else if (box_under) {
      const std::string& id = box_under->node->id;
      if (io.KeyShift) {
        if (!doc.selection.erase(id)) doc.selection.insert(id);
      } else if (!doc.selection.count(id)) {
        doc.select_only(id);
      }
      drag_ = doc.selection.count(id) ? Drag::Nodes : Drag::None;
    } else {
      if (!io.KeyShift) doc.selection.clear();
      drag_ = Drag::Box;
    }
  }
  if (drag_ == Drag::Nodes && ImGui::IsMouseDown(ImGuiMouseButton_Left) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    result.commands.push_back(editor::MoveNodes{{doc.selection.begin(), doc.selection.end()},
                                                {io.MouseDelta.x / zoom, io.MouseDelta.y / zoom}});
    result.merge = true;
  }
  if ((ImGui::IsItemActive() || drag_ == Drag::Pan) &&
      (ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f) || ImGui::IsMouseDragging(ImGuiMouseButton_Right, 4.0f))) {
    scroll = scroll + io.MouseDelta;
    drag_ = Drag::Pan;
  }
  if (drag_ == Drag::Pan && !ImGui::IsMouseDown(ImGuiMouseButton_Middle) && !ImGui::IsMouseDown(ImGuiMouseButton_Right))
    drag_ = Drag::None;
  if (hovered && io.MouseWheel != 0.0f) {
    ImVec2 at = to_canvas(origin, mouse);
    zoom = std::clamp(zoom * std::pow(1.1f, io.MouseWheel), 0.3f, 2.5f);
    scroll = mouse - origin - at * zoom;
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    if (drag_ == Drag::Nodes) result.seal = true;
    if (drag_ == Drag::Link) {
      const Port* target = port_under && port_under->output != link_start_.output ? port_under : nullptr;
      if (target) {
        auto it = checks_.find(key(*target));
        Endpoint from = link_start_.output ? Endpoint{link_start_.node, "out"} : Endpoint{target->node, "out"};
        Endpoint to = link_start_.output ? Endpoint{target->node, target->name} : Endpoint{link_start_.node, link_start_.name};
        if (detaching_ && detaching_->from == from && detaching_->to == to) {
          // dropped back where it was: nothing changes
        } else if (it != checks_.end() && it->second.ok) {
          if (detaching_) {
            result.commands = {editor::Disconnect{*detaching_}, editor::Connect{from, to}};
            result.group_label = "relink " + from.node + " -> " + to.node + "." + to.port;
          } else {
            result.commands.push_back(editor::Connect{from, to});
          }
        } else {
          result.message = "cannot link " + from.node + ".out to " + to.node + "." + to.port + ": " +
                           (it != checks_.end() ? it->second.reason : "same node");
        }
      } else if (detaching_) {
        result.commands.push_back(editor::Disconnect{*detaching_});
      } else if (hovered && !port_under) {
        add_from_ = link_start_;
        add_at_ = to_canvas(origin, mouse);
        request_add_menu_ = true;
      }
    }
    if (drag_ == Drag::Box) {
      ImVec2 a{std::min(press_.x, mouse.x), std::min(press_.y, mouse.y)}, b{std::max(press_.x, mouse.x), std::max(press_.y, mouse.y)};
      for (const auto& box : boxes)
        if (box.max.x >= a.x && box.min.x <= b.x && box.max.y >= a.y && box.min.y <= b.y) doc.selection.insert(box.node->id);
    }
    if (drag_ != Drag::Pan) drag_ = Drag::None;
    detaching_.reset();
  }
  if (hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Right) && drag_ != Drag::Pan &&
      dist2(io.MouseClickedPos[ImGuiMouseButton_Right], mouse) < 16.0f) {
    if (box_under) {
      context_node_ = box_under->node->id;
      if (!doc.selection.count(context_node_)) doc.select_only(context_node_);
      ImGui::OpenPopup("node_menu");
    } else if (link_under) {
      result.commands.push_back(editor::Disconnect{*link_under});
    } else {
      add_from_.reset();
      add_at_ = to_canvas(origin, mouse);
      request_add_menu_ = true;
    }
  }

  // ---- keys (canvas focused, not typing)
  if (focused && !io.WantTextInput) {
    std::vector<std::string> sel(doc.selection.begin(), doc.selection.end());
    // Edits fire on the press only: a held key does not repeat them.
    if (!sel.empty() && (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false) ||
                         ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Backspace), false) ||
                         (!io.KeyCtrl && ImGui::IsKeyPressed('X', false))))
      result.commands.push_back(editor::DeleteNodes{sel});
    if (io.KeyCtrl && ImGui::IsKeyPressed('D', false) && !sel.empty()) result.commands.push_back(editor::DuplicateNodes{sel});
    if (io.KeyCtrl && ImGui::IsKeyPressed('C', false) && !sel.empty()) result.copy = true;
    if (io.KeyCtrl && ImGui::IsKeyPressed('V', false))
      if (const char* clip = ImGui::GetClipboardText()) result.commands.push_back(editor::Paste{clip});
    if (io.KeyCtrl && ImGui::IsKeyPressed('A'))
      for (const auto& n : g.nodes) doc.selection.insert(n.id);
    if (!io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space)) && hovered) {
      add_from_.reset();
      add_at_ = to_canvas(origin, mouse);
      request_add_menu_ = true;
    }
  }

  // ---- draw: links under nodes
  dl->ChannelsSplit(2);
  dl->ChannelsSetCurrent(0);
  for (const auto& l : g.links) {
    const Port* a = find_port(l.from.node, "out", true);
    const Port* b = find_port(l.to.node, l.to.port, false);
    if (!a || !b) continue;
    if (detaching_ && *detaching_ == l && drag_ == Drag::Link) continue;
    ImVec2 c1, c2;
    link_curve(a->pos, b->pos, zoom, c1, c2);
    ImU32 col = port_color(a->type);
    if (&l == link_under) col = IM_COL32(255, 255, 255, 255);
    dl->AddBezierCubic(a->pos, c1, c2, b->pos, col, 2.5f * zoom);
  }
  if (drag_ == Drag::Link) {
    ImVec2 a = link_start_.output ? link_start_.pos : mouse, b = link_start_.output ? mouse : link_start_.pos;
    ImVec2 c1, c2;
    link_curve(a, b, zoom, c1, c2);
    dl->AddBezierCubic(a, c1, c2, b, port_color(link_start_.type), 2.5f * zoom);
  }

  dl->ChannelsSetCurrent(1);
  ImFont* font = ImGui::GetFont();
  const float text_size = ImGui::GetFontSize() * std::clamp(zoom, 0.5f, 1.6f);
  for (const auto& b : boxes) {
    const bool selected = doc.selection.count(b.node->id) > 0;
    auto err = errors.find(b.node->id);
    dl->AddRectFilled(b.min, b.max, IM_COL32(52, 54, 62, 240), 5.0f * zoom);
    ImU32 header = b.def ? (b.def->output == PortType::None ? IM_COL32(120, 60, 60, 255) : port_color(b.def->output)) : IM_COL32(200, 0, 0, 255);
    ImU32 header_dim = (header & 0x00FFFFFF) | (150u << 24);
    dl->AddRectFilled(b.min, {b.max.x, b.min.y + kHeader * zoom}, header_dim, 5.0f * zoom, ImDrawFlags_RoundCornersTop);
    std::string title = b.node->id + (b.def && b.node->id != b.def->name ? "  (" + b.def->name + ")" : "");
    dl->AddText(font, text_size, {b.min.x + 6 * zoom, b.min.y + 3 * zoom}, IM_COL32(255, 255, 255, 255), title.c_str());
    ImU32 border = err != errors.end() ? IM_COL32(255, 60, 60, 255) : selected ? IM_COL32(255, 200, 80, 255) : IM_COL32(90, 90, 100, 255);
    dl->AddRect(b.min, b.max, border, 5.0f * zoom, 0, err != errors.end() || selected ? 2.5f : 1.0f);
    if (err != errors.end()) {
      // A badge on the header's corner, readable at any zoom (the problems panel lists it).
      const ImVec2 badge{b.max.x - 2 * zoom, b.min.y + 2 * zoom};
      dl->AddCircleFilled(badge, std::max(5.0f, 7.0f * zoom), IM_COL32(230, 40, 40, 255));
      dl->AddText(font, std::max(9.0f, text_size), {badge.x - 2.5f * std::max(1.0f, zoom), badge.y - 6.0f * std::max(1.0f, zoom)},
                  IM_COL32(255, 255, 255, 255), "!");
      std::string msg = err->second.size() > 90 ? err->second.substr(0, 87) + "..." : err->second;
      dl->AddText(font, text_size * 0.9f, {b.min.x, b.max.y + 3 * zoom}, IM_COL32(255, 110, 110, 255), msg.c_str());
    }
  }
  for (const auto& p : ports) {
    ImU32 col = port_color(p.type);
    float r = kPortRadius * zoom;
    if (drag_ == Drag::Link && p.output != link_start_.output) {
      auto it = checks_.find(key(p));
      if (it != checks_.end()) {
        if (it->second.ok) {
          dl->AddCircle(p.pos, r + 4 * zoom, IM_COL32(120, 255, 120, 255), 12, 2.0f);
          r *= 1.3f;
        } else {
          col = (col & 0x00FFFFFF) | (70u << 24);
        }
      }
    }
    if (p.linked || p.output) dl->AddCircleFilled(p.pos, r, col);
    else dl->AddCircle(p.pos, r, col, 12, 2.0f);
    if (!p.output) {
      ImU32 text_col = p.param ? IM_COL32(170, 170, 170, 255) : IM_COL32(230, 230, 230, 255);
      dl->AddText(font, text_size * 0.9f, {p.pos.x + 10 * zoom, p.pos.y - text_size * 0.5f}, text_col, p.name.c_str());
    }
  }
  if (drag_ == Drag::Box)
    dl->AddRect(press_, mouse, IM_COL32(255, 200, 80, 200)), dl->AddRectFilled(press_, mouse, IM_COL32(255, 200, 80, 30));
  dl->ChannelsMerge();
  dl->PopClipRect();

  // Tooltips: why a port refuses the link in hand; a node's error and doc.
  if (drag_ == Drag::Link && port_under) {
    auto it = checks_.find(key(*port_under));
    if (it != checks_.end() && !it->second.ok) ImGui::SetTooltip("%s", it->second.reason.c_str());
  } else if (port_under && drag_ == Drag::None) {
    ImGui::SetTooltip("%s.%s : %s", port_under->node.c_str(), port_under->name.c_str(),
                      std::string(port_type_name(port_under->type)).c_str());
  } else if (box_under && drag_ == Drag::None && box_under->def) {
    auto err = errors.find(box_under->node->id);
    if (err != errors.end()) ImGui::SetTooltip("%s\n\n%s", box_under->def->doc.c_str(), err->second.c_str());
  }

  if (ImGui::BeginPopup("node_menu")) {
    std::vector<std::string> sel(doc.selection.begin(), doc.selection.end());
    if (ImGui::MenuItem("Duplicate", "Ctrl+D")) result.commands.push_back(editor::DuplicateNodes{sel});
    if (ImGui::MenuItem("Copy", "Ctrl+C")) result.copy = true;
    if (ImGui::MenuItem("Delete", "Del")) result.commands.push_back(editor::DeleteNodes{sel});
    if (ImGui::MenuItem("Disconnect all")) {
      for (const auto& l : g.links)
        if (doc.selection.count(l.from.node) || doc.selection.count(l.to.node)) result.commands.push_back(editor::Disconnect{l});
      result.group_label = "disconnect";
    }
    ImGui::EndPopup();
  }
  add_menu(doc, result);
  return result;
}

void NodeCanvas::add_menu(editor::EditorDocument& doc, CanvasResult& result) {
  if (request_add_menu_) {
    ImGui::OpenPopup("add_node");
    search_[0] = '\0';
    request_add_menu_ = false;
  }
  if (!ImGui::BeginPopup("add_node")) return;
  std::vector<const NodeDef*> defs;
  if (add_from_) {
    defs = doc.compatible_node_types(add_from_->type, /*from_input=*/!add_from_->output);
    ImGui::TextDisabled("nodes that fit %s.%s (%s)", add_from_->node.c_str(), add_from_->name.c_str(),
                        std::string(port_type_name(add_from_->type)).c_str());
  } else {
    defs = doc.library().all();
    ImGui::TextDisabled("add node");
  }
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::InputTextWithHint("##search", "search name or category", search_, sizeof search_);
  std::string filter = search_;
  std::transform(filter.begin(), filter.end(), filter.begin(), ::tolower);
  std::string category;
  const NodeDef* chosen = nullptr;
  const NodeDef* first = nullptr;
  ImGui::BeginChild("##list", {300, 320});
  for (const NodeDef* def : defs) {
    if (def->output == PortType::None) continue;
    if (!filter.empty() && def->name.find(filter) == std::string::npos && def->category.find(filter) == std::string::npos) continue;
    if (!first) first = def;
    if (def->category != category) {
      category = def->category;
      ImGui::TextColored({0.6f, 0.7f, 1.0f, 1.0f}, "%s", category.c_str());
    }
    if (ImGui::Selectable(("  " + def->name).c_str())) chosen = def;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", def->doc.c_str());
  }
  ImGui::EndChild();
  if (!chosen && first && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) chosen = first;
  if (chosen) {
    std::string id = doc.fresh_id(chosen->name);
    editor::AddNode add{chosen->name, {add_at_.x, add_at_.y}, id};
    if (add_from_) {
      Endpoint from = add_from_->output ? Endpoint{add_from_->node, "out"} : Endpoint{id, "out"};
      Endpoint to = add_from_->output ? Endpoint{id, editor::first_input_for(*chosen, add_from_->type)}
                                      : Endpoint{add_from_->node, add_from_->name};
      result.commands = {add, editor::Connect{from, to}};
      result.group_label = "add " + chosen->name;
    } else {
      result.commands.push_back(add);
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace fx::viewer
