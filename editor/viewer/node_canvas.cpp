// SPDX-License-Identifier: MIT
// The node canvas (after the canvas example in imgui_demo.cpp): links in one draw-list channel,
// node bodies over them in another; every edit leaves as a command.
#include "viewer/node_canvas.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <utility>

#include "fx/group.h"
#include "model/code_commands.h"
#include "model/group_commands.h"

namespace fx::viewer {

using editor::Command;

namespace {
constexpr float kNodeWidth = static_cast<float>(editor::kNodeWidth), kHeader = static_cast<float>(editor::kNodeHeader),
                kRow = static_cast<float>(editor::kNodeRow), kPortRadius = 5.0f;
constexpr float kTextSize = 13.0f;      // canvas text at zoom 1, in pixels
constexpr float kLinkHitPixels = 7.0f;  // how near the mouse must be to a link to pick it

ImVec2 operator+(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
ImVec2 operator-(ImVec2 a, ImVec2 b) { return {a.x - b.x, a.y - b.y}; }
ImVec2 operator*(ImVec2 a, float s) { return {a.x * s, a.y * s}; }
float dist2(ImVec2 a, ImVec2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }
editor::Point point(ImVec2 v) { return {v.x, v.y}; }
ImVec2 vec(editor::Point p) { return {static_cast<float>(p.x), static_cast<float>(p.y)}; }

editor::LinkCurve curve(ImVec2 a, ImVec2 b, float zoom) { return editor::link_curve(point(a), point(b), zoom); }
void draw_curve(ImDrawList* dl, const editor::LinkCurve& c, ImU32 color, float thickness) {
  dl->AddBezierCubic(vec(c.p0), vec(c.c1), vec(c.c2), vec(c.p3), color, thickness);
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

std::pair<ImFont*, float> NodeCanvas::font(float pixels) const {
  if (fonts_) return fonts_->nearest(pixels * zoom);
  return {ImGui::GetFont(), ImGui::GetFontSize() * std::clamp(zoom, 0.5f, 1.6f) * pixels / kTextSize};
}

void NodeCanvas::apply_fit(const editor::EditorDocument& doc, ImVec2 size) {
  const bool selected = fit_ == Fit::Selected && !doc.selection.empty();
  fit_ = Fit::None;
  auto box =
      editor::nodes_bounds(doc.graph(), doc.library(), selected ? doc.selection : std::set<std::string>{}, collapsed);
  if (!box) return;
  box->y1 += 20.0;  // room for an error line under the lowest node
  if (thumbnail) box->x0 -= kThumbnailWidth + kThumbnailGap;
  auto view = editor::frame_rect(*box, point(size), 16.0, kMinZoom, selected ? 1.6 : 1.25);
  zoom = static_cast<float>(view.zoom);
  scroll = vec(view.scroll);
}

void NodeCanvas::layout(const editor::EditorDocument& doc, ImVec2 origin, std::vector<Box>& boxes,
                        std::vector<Port>& ports) const {
  const Graph& g = doc.graph();
  // A value link in hand shows every param it could drive.
  const bool all_params =
      show_param_ports ||
      (drag_ == Drag::Link && (link_start_.type == PortType::Float || link_start_.type == PortType::Vec3));
  auto linked = [&](const std::string& node, const std::string& port) {
    return std::any_of(g.links.begin(), g.links.end(),
                       [&](const Link& l) { return l.to.node == node && l.to.port == port; });
  };
  for (const Node& n : g.nodes) {
    Box b;
    b.node = &n;
    b.def = node_def_of(n, doc.library());  // an inline group: the ports and params it presents
    b.min = to_screen(origin, n.position);
    const bool folded = collapsed.count(n.id) > 0;
    const float title_y = b.min.y + kHeader * zoom * 0.5f;
    // A collapsed node keeps every port, all on its title bar, so its links stay drawn.
    float y = b.min.y + kHeader * zoom + kRow * zoom * 0.5f;
    auto next_row = [&] {
      float at = folded ? title_y : y;
      y += kRow * zoom;
      return at;
    };
    const auto rows = editor::node_row_ports(n, b.def, g, all_params);
    if (b.def) {
      if (b.def->output != PortType::None)
        ports.push_back({n.id, "out", b.def->output, true, false, false, {b.min.x + kNodeWidth * zoom, title_y}});
      for (const auto& name : rows) {
        if (const PortDef* in = b.def->find_input(name)) {
          ports.push_back({n.id, name, in->type, false, false, linked(n.id, name), {b.min.x, next_row()}});
        } else if (const ParamDef* p = b.def->find_param(name)) {
          ports.push_back(
              {n.id, name, *editor::param_port_type(*p), false, true, linked(n.id, name), {b.min.x, next_row()}});
        }
      }
    }
    b.max = {b.min.x + kNodeWidth * zoom,
             b.min.y + static_cast<float>(editor::node_height(rows.size(), folded)) * zoom};
    boxes.push_back(b);
  }
}

// One frame of the canvas, in steps: what is under the mouse, the overview, mouse and keys (which
// make the commands), then drawing (links under nodes, nodes, ports, overview), tooltips and menus.
CanvasResult NodeCanvas::draw_level(editor::EditorDocument& doc, const std::map<std::string, std::string>& errors) {
  CanvasResult result;
  Frame f = begin_frame(doc);
  overview_input(f);
  mouse_input(doc, f, result);
  key_input(doc, f, result);
  f.dl->ChannelsSplit(2);
  f.dl->ChannelsSetCurrent(0);
  draw_links(doc.graph(), f);
  f.dl->ChannelsSetCurrent(1);
  draw_nodes(doc, f, errors);
  draw_ports(f);
  f.dl->ChannelsMerge();
  draw_overview(f);
  f.dl->PopClipRect();
  tooltips(f, errors);
  node_menu(doc, result);
  add_menu(doc, result);
  if (const std::optional<std::string> id = rename_popup_.draw())
    result.commands.push_back(editor::RenameNode{rename_popup_.for_id(), *id});
  return result;
}

// The level shown: the graph, or inside a group (Tab) the inner graph under a breadcrumb bar,
// drawn as a document of its own whose edits are lifted to `doc` as one ReplaceGraph each.
CanvasResult NodeCanvas::draw(editor::EditorDocument& doc, const std::map<std::string, std::string>& errors) {
  auto inner = group.open(doc);
  CanvasResult result;
  if (!inner) {
    result = draw_level(doc, errors);
  } else {
    const std::optional<size_t> up = draw_breadcrumb(group.path());
    std::string prefix;
    for (const auto& id : group.path()) prefix += id + "/";
    std::map<std::string, std::string> inner_errors;  // "hybrid/fold1" is "fold1" in here
    for (const auto& [node, message] : errors)
      if (node.rfind(prefix, 0) == 0) inner_errors[node.substr(prefix.size())] = message;
    auto thumbnails = std::exchange(thumbnail, nullptr);  // the previews are of the top graph's nodes
    result = draw_level(*inner, inner_errors);
    thumbnail = std::move(thumbnails);
    if (result.copy) {
      ImGui::SetClipboardText(inner->copy_selection().c_str());
      result.copy = false;
      result.note = "copied " + std::to_string(inner->selection.size()) + " node(s)";
    }
    try {
      auto lifted = group.lift(doc, *inner, result.commands, result.merge, result.group_label);
      result.commands.clear();
      result.group_label.clear();
      if (lifted) result.commands.push_back(std::move(*lifted));
    } catch (const std::invalid_argument& e) {
      result.commands.clear();
      result.message = e.what();
    }
    if (up) {
      group.leave(doc, *up);
      fit_ = Fit::All;
    }
  }
  save_group(doc, result);
  if (enter_) {
    if (group.enter(doc, *enter_)) {
      fit_ = Fit::All;
    } else {
      const Graph* shown = editor::graph_at(doc.graph(), group.path());
      const Node* n = shown ? shown->find(*enter_) : nullptr;
      result.message = n && group_of(*n, doc.library()) ? "'" + *enter_ + "' is the library node " + n->type +
                                                              ": Ctrl+Alt+G ungroups it to edit inside"
                                                        : "'" + *enter_ + "' is not a group: Tab enters a group node";
    }
    enter_.reset();
  }
  if (leave_ && group.inside()) {
    group.leave(doc, group.path().size() - 1);
    fit_ = Fit::All;
  }
  leave_ = false;
  return result;
}

// "Save group as node" once the popup has a name: the group file goes into the per-user node
// folder and the group node becomes an instance of the new type (after the viewer reloads the
// library: reload_library). Refusals (a name taken, a folder that cannot be written) go to the
// status line.
void NodeCanvas::save_group(editor::EditorDocument& top, CanvasResult& result) {
  const std::optional<std::string> name = save_popup_.draw();
  if (!name) return;
  try {
    std::filesystem::path written;
    result.commands.push_back(
        editor::save_group_as_node(top, save_popup_.for_id(), *name, user_node_folder(), group.path(), &written));
    result.group_label.clear();
    result.reload_library = true;
    result.note = "saved node type '" + *name + "' as " + written.string();
  } catch (const std::exception& e) {
    result.message = "cannot save the group as a node: " + std::string(e.what());
  }
}

// Tab on a selected group enters it; Tab or Esc inside a group goes up.
void NodeCanvas::group_keys(const editor::EditorDocument& doc) {
  const bool tab = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Tab), false);
  const Node* n = doc.selection.size() == 1 ? doc.graph().find(*doc.selection.begin()) : nullptr;
  if (tab && n && group_of(*n, doc.library())) enter_ = n->id;  // a library group: says why not
  else if (group.inside() && (tab || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false))) leave_ = true;
  else if (tab && n) enter_ = n->id;  // says it is not a group
}

const NodeCanvas::Port* NodeCanvas::Frame::find_port(const std::string& node, const std::string& name,
                                                     bool output) const {
  for (const auto& p : ports)
    if (p.node == node && p.name == name && p.output == output) return &p;
  return nullptr;
}

std::optional<editor::LinkCurve> NodeCanvas::Frame::link_ends(const Link& l, float zoom) const {
  const Port* a = find_port(l.from.node, "out", true);
  const Port* b = find_port(l.to.node, l.to.port, false);
  if (!a || !b) return std::nullopt;
  return curve(a->pos, b->pos, zoom);
}

// The canvas item filling the window, the fit, the background grid, the node layout and what lies
// under the mouse (a port, a node, a link, the collapse toggle, the overview).
NodeCanvas::Frame NodeCanvas::begin_frame(const editor::EditorDocument& doc) {
  Frame f;
  const ImGuiIO& io = ImGui::GetIO();
  f.origin = ImGui::GetCursorScreenPos();
  f.size = ImGui::GetContentRegionAvail();
  f.size.x = std::max(f.size.x, 50.0f);
  f.size.y = std::max(f.size.y, 50.0f);
  ImGui::InvisibleButton(
      "canvas", f.size,
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  f.hovered = ImGui::IsItemHovered();
  hovered_ = f.hovered;
  f.focused = ImGui::IsWindowFocused();
  f.mouse = io.MousePos;

  if (fit_ != Fit::None) apply_fit(doc, f.size);
  f.dl = ImGui::GetWindowDrawList();
  f.dl->PushClipRect(f.origin, f.origin + f.size, true);
  f.dl->AddRectFilled(f.origin, f.origin + f.size, IM_COL32(28, 28, 34, 230));
  const float grid = 32.0f * zoom;
  for (float x = std::fmod(scroll.x, grid); x < f.size.x; x += grid)
    f.dl->AddLine({f.origin.x + x, f.origin.y}, {f.origin.x + x, f.origin.y + f.size.y}, IM_COL32(200, 200, 200, 20));
  for (float y = std::fmod(scroll.y, grid); y < f.size.y; y += grid)
    f.dl->AddLine({f.origin.x, f.origin.y + y}, {f.origin.x + f.size.x, f.origin.y + y}, IM_COL32(200, 200, 200, 20));

  layout(doc, f.origin, f.boxes, f.ports);
  const Graph& g = doc.graph();
  const float hit = (kPortRadius + 4.0f) * zoom;
  for (const auto& p : f.ports)
    if (dist2(p.pos, f.mouse) < hit * hit) f.port_under = &p;
  for (const auto& b : f.boxes)
    if (f.mouse.x >= b.min.x && f.mouse.x <= b.max.x && f.mouse.y >= b.min.y && f.mouse.y <= b.max.y) f.box_under = &b;
  if (!f.port_under && !f.box_under && f.hovered) {
    double nearest = kLinkHitPixels;
    for (const auto& l : g.links)
      if (auto c = f.link_ends(l, zoom))
        if (double d = editor::distance_to_curve(*c, point(f.mouse)); d < nearest) nearest = d, f.link_under = &l;
  }
  f.on_collapse_toggle =
      f.box_under && f.mouse.y < f.box_under->min.y + kHeader * zoom && f.mouse.x < f.box_under->min.x + 16 * zoom;

  // The overview while zoomed in (overview_input: a click or drag on it centres the view there).
  if (auto all = editor::nodes_bounds(g, doc.library(), {}, collapsed))
    f.overview =
        editor::overview(*all,
                         {to_canvas(f.origin, f.origin).x, to_canvas(f.origin, f.origin).y,
                          to_canvas(f.origin, f.origin + f.size).x, to_canvas(f.origin, f.origin + f.size).y},
                         point(f.size), {std::min(200.0f, f.size.x * 0.3f), std::min(130.0f, f.size.y * 0.4f)});
  const ImVec2 local = f.mouse - f.origin;
  f.on_overview = f.overview && local.x >= f.overview->screen.x0 && local.x <= f.overview->screen.x1 &&
                  local.y >= f.overview->screen.y0 && local.y <= f.overview->screen.y1;
  return f;
}

// A click or drag on the overview centres the view there.
void NodeCanvas::overview_input(Frame& f) {
  const ImVec2 local = f.mouse - f.origin;
  if (f.hovered && f.on_overview && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) drag_ = Drag::Overview;
  if (drag_ == Drag::Overview) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && f.overview) {
      editor::Point c = f.overview->to_canvas(point(local));
      scroll = f.size * 0.5f - vec(c) * zoom;
    } else {
      drag_ = Drag::None;
    }
  }
}

// Mouse on the canvas: presses pick ports (a link drag), toggles, nodes (selection, a move) or empty
// space (a box); drags move, link, pan or cut; releases connect, select or open menus.
void NodeCanvas::mouse_input(editor::EditorDocument& doc, Frame& f, CanvasResult& result) {
  ImGuiIO& io = ImGui::GetIO();
  const Graph& g = doc.graph();
  if (f.hovered && !f.on_overview && drag_ != Drag::Overview && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    press_ = f.mouse;
    if (f.port_under) {
      drag_ = Drag::Link;
      detaching_.reset();
      link_start_ = *f.port_under;
      if (!f.port_under->output && f.port_under->linked)
        for (const auto& l : g.links)
          if (l.to.node == f.port_under->node && l.to.port == f.port_under->name) {
            detaching_ = l;  // lift the link off this input and carry it from its source
            if (const Port* src = f.find_port(l.from.node, "out", true)) link_start_ = *src;
          }
      checks_.clear();
      for (const auto& p : f.ports) {
        if (p.output == link_start_.output || p.node == link_start_.node) continue;
        Endpoint from = link_start_.output ? Endpoint{link_start_.node, "out"} : Endpoint{p.node, "out"};
        Endpoint to = link_start_.output ? Endpoint{p.node, p.name} : Endpoint{link_start_.node, link_start_.name};
        if (detaching_ && detaching_->from == from && detaching_->to == to) {
          checks_[key(p)] = {true, "", detaching_};
          continue;
        }
        checks_[key(p)] = doc.check_connect(from, to);
      }
    } else if (f.on_collapse_toggle) {
      if (!collapsed.erase(f.box_under->node->id)) collapsed.insert(f.box_under->node->id);
      drag_ = Drag::None;
    } else if (f.box_under) {
      const std::string& id = f.box_under->node->id;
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
  // Not on the press frame: its mouse delta is the travel before the click (the whole way to the
  // node when frames are slow), not a drag.
  if (drag_ == Drag::Nodes && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
      !ImGui::IsMouseClicked(ImGuiMouseButton_Left) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    result.commands.push_back(editor::MoveNodes{{doc.selection.begin(), doc.selection.end()},
                                                {io.MouseDelta.x / zoom, io.MouseDelta.y / zoom}});
    result.merge = true;
  }
  if (f.hovered && io.KeyCtrl && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    drag_ = Drag::Cut;  // Ctrl+right-drag: a knife stroke across links
    press_ = f.mouse;
  }
  if (drag_ == Drag::Cut && !ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
    for (const auto& l : g.links)
      if (auto c = f.link_ends(l, zoom); c && editor::segment_crosses_curve(*c, point(press_), point(f.mouse)))
        result.commands.push_back(editor::Disconnect{l});
    if (!result.commands.empty()) result.group_label = "cut " + std::to_string(result.commands.size()) + " link(s)";
    drag_ = Drag::None;
    f.cut_released = true;
  }
  if (drag_ != Drag::Cut && (ImGui::IsItemActive() || drag_ == Drag::Pan) &&
      (ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f) || ImGui::IsMouseDragging(ImGuiMouseButton_Right, 4.0f))) {
    scroll = scroll + io.MouseDelta;
    drag_ = Drag::Pan;
  }
  if (drag_ == Drag::Pan && !ImGui::IsMouseDown(ImGuiMouseButton_Middle) && !ImGui::IsMouseDown(ImGuiMouseButton_Right))
    drag_ = Drag::None;
  if (f.hovered && io.MouseWheel != 0.0f) {
    ImVec2 at = to_canvas(f.origin, f.mouse);
    zoom = std::clamp(zoom * std::pow(1.1f, io.MouseWheel), 0.3f, 2.5f);
    scroll = f.mouse - f.origin - at * zoom;
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    if (drag_ == Drag::Nodes) result.seal = true;
    if (drag_ == Drag::Link) {
      const Port* target = f.port_under && f.port_under->output != link_start_.output ? f.port_under : nullptr;
      if (target) {
        auto it = checks_.find(key(*target));
        Endpoint from = link_start_.output ? Endpoint{link_start_.node, "out"} : Endpoint{target->node, "out"};
        Endpoint to =
            link_start_.output ? Endpoint{target->node, target->name} : Endpoint{link_start_.node, link_start_.name};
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
      } else if (f.hovered && !f.port_under) {
        add_from_ = link_start_;
        if (link_start_.output) {  // the new node's first input row under the mouse
          add_at_ = to_canvas(f.origin, f.mouse) - ImVec2{0.0f, kHeader + kRow * 0.5f};
        } else {  // it feeds the input the drag began at: put it upstream, to the left
          editor::Point at = editor::place_left_of_input(point(to_canvas(f.origin, link_start_.pos)));
          add_at_ = vec(at);
        }
        request_add_menu_ = true;
      }
    }
    if (drag_ == Drag::Box) {
      ImVec2 a{std::min(press_.x, f.mouse.x), std::min(press_.y, f.mouse.y)},
          b{std::max(press_.x, f.mouse.x), std::max(press_.y, f.mouse.y)};
      for (const auto& box : f.boxes)
        if (box.max.x >= a.x && box.min.x <= b.x && box.max.y >= a.y && box.min.y <= b.y)
          doc.selection.insert(box.node->id);
    }
    if (drag_ != Drag::Pan) drag_ = Drag::None;
    detaching_.reset();
  }
  if (f.hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Right) && drag_ != Drag::Pan && !f.cut_released &&
      dist2(io.MouseClickedPos[ImGuiMouseButton_Right], f.mouse) < 16.0f) {
    if (f.box_under) {
      context_node_ = f.box_under->node->id;
      if (!doc.selection.count(context_node_)) doc.select_only(context_node_);
      ImGui::OpenPopup("node_menu");
    } else if (f.link_under) {
      result.commands.push_back(editor::Disconnect{*f.link_under});
    } else {
      add_from_.reset();
      add_at_ = to_canvas(f.origin, f.mouse);
      request_add_menu_ = true;
    }
  }
}

// Groups (model/group_commands.h): group the selection or ungroup the selected group (in the graph
// shown: inside a group the canvas's document is the inner graph's). A refusal becomes the
// canvas's message.
namespace {
void group_edit(editor::EditorDocument& doc, bool ungroup, CanvasResult& result) {
  try {
    if (!ungroup) {
      editor::ReplaceGraph grouped = editor::group_selection(doc);
      // The new group becomes the selection (the inspector shows its expose boxes).
      for (const Node& n : grouped.graph.nodes)
        if (!doc.graph().find(n.id)) doc.select_only(n.id);
      result.commands.push_back(std::move(grouped));
    } else {
      for (const auto& id : doc.selection)
        if (const Node* n = doc.graph().find(id); n && group_of(*n, doc.library())) {
          result.commands.push_back(editor::ungroup(doc, id));
          break;
        }
    }
  } catch (const std::exception& e) {
    result.message = e.what();
  }
}
}  // namespace

// Keys the viewer routes to the canvas (pressed with the mouse over it) while nothing takes text.
void NodeCanvas::key_input(editor::EditorDocument& doc, const Frame& f, CanvasResult& result) {
  ImGuiIO& io = ImGui::GetIO();
  const Graph& g = doc.graph();
  if (keys && !io.WantTextInput) {
    std::vector<std::string> sel(doc.selection.begin(), doc.selection.end());
    // Edits fire on the press only: a held key does not repeat them.
    if (!sel.empty() && (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false) ||
                         ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Backspace), false) ||
                         (!io.KeyCtrl && ImGui::IsKeyPressed('X', false))))
      result.commands.push_back(editor::DeleteNodes{sel});
    // Duplicates and pastes land where they overlap no node: a paste in the middle of the view.
    if (io.KeyCtrl && ImGui::IsKeyPressed('D', false) && !sel.empty())
      result.commands.push_back(editor::DuplicateNodes{sel, {40.0, 40.0}, true});
    if (io.KeyCtrl && ImGui::IsKeyPressed('G', false) && !sel.empty()) group_edit(doc, io.KeyAlt, result);
    if (!io.KeyCtrl) group_keys(doc);
    if (io.KeyCtrl && ImGui::IsKeyPressed('C', false) && !sel.empty()) result.copy = true;
    if (io.KeyCtrl && ImGui::IsKeyPressed('V', false))
      if (const char* clip = ImGui::GetClipboardText()) {
        const ImVec2 centre = to_canvas(f.origin, {f.origin.x + 0.5f * f.size.x, f.origin.y + 0.5f * f.size.y});
        result.commands.push_back(editor::Paste{clip, {0.0, 0.0}, std::array<double, 2>{centre.x, centre.y}, true});
      }
    if (io.KeyCtrl && ImGui::IsKeyPressed('A'))
      for (const auto& n : g.nodes) doc.selection.insert(n.id);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home), false)) fit_ = Fit::All;
    if (!io.KeyCtrl && f.hovered && ImGui::IsKeyPressed('F', false)) fit_ = Fit::Selected;
    // F2: rename the node under the mouse, else the one selected node.
    if (ImGui::IsKeyPressed(GLFW_KEY_F2, false)) {
      if (f.box_under) rename_popup_.open(f.box_under->node->id);
      else if (sel.size() == 1) rename_popup_.open(sel.front());
    }
    if (!io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space)) && f.hovered) {
      add_from_.reset();
      add_at_ = to_canvas(f.origin, f.mouse);
      request_add_menu_ = true;
    }
  }
}

// Links under the nodes; the one under the mouse lit, those a cut stroke crosses red.
void NodeCanvas::draw_links(const Graph& g, const Frame& f) const {
  for (const auto& l : g.links) {
    const Port* a = f.find_port(l.from.node, "out", true);
    const Port* b = f.find_port(l.to.node, l.to.port, false);
    if (!a || !b) continue;
    if (detaching_ && *detaching_ == l && drag_ == Drag::Link) continue;
    const editor::LinkCurve c = curve(a->pos, b->pos, zoom);
    ImU32 col = port_color(a->type);
    if (&l == f.link_under) col = IM_COL32(255, 255, 255, 255);
    if (drag_ == Drag::Cut && editor::segment_crosses_curve(c, point(press_), point(f.mouse)))
      col = IM_COL32(255, 80, 80, 255);
    draw_curve(f.dl, c, col, std::max(1.5f, 2.5f * zoom));
  }
  if (drag_ == Drag::Link) {
    ImVec2 a = link_start_.output ? link_start_.pos : f.mouse, b = link_start_.output ? f.mouse : link_start_.pos;
    draw_curve(f.dl, curve(a, b, zoom), port_color(link_start_.type), std::max(1.5f, 2.5f * zoom));
  }
  if (drag_ == Drag::Cut) f.dl->AddLine(press_, f.mouse, IM_COL32(255, 80, 80, 255), 1.5f);
}

void NodeCanvas::draw_nodes(const editor::EditorDocument& doc, const Frame& f,
                            const std::map<std::string, std::string>& errors) const {
  const auto [title_font, title_size] = font(kTextSize);
  const auto [label_font, label_size] = font(kTextSize * 0.9f);
  for (const auto& b : f.boxes) {
    const bool selected = doc.selection.count(b.node->id) > 0;
    auto err = errors.find(b.node->id);
    f.dl->AddRectFilled(b.min, b.max, IM_COL32(52, 54, 62, 240), 5.0f * zoom);
    ImU32 header = b.def ? (b.def->output == PortType::None ? IM_COL32(120, 60, 60, 255) : port_color(b.def->output))
                         : IM_COL32(200, 0, 0, 255);
    ImU32 header_dim = (header & 0x00FFFFFF) | (150u << 24);
    const bool folded = collapsed.count(b.node->id) > 0;
    f.dl->AddRectFilled(b.min, {b.max.x, b.min.y + kHeader * zoom}, header_dim, 5.0f * zoom,
                        folded ? ImDrawFlags_RoundCornersAll : ImDrawFlags_RoundCornersTop);
    // The collapse toggle: a triangle pointing down (open) or right (collapsed).
    const ImVec2 t{b.min.x + 8 * zoom, b.min.y + kHeader * zoom * 0.5f};
    const float r = 3.5f * zoom;
    if (folded)
      f.dl->AddTriangleFilled({t.x - r * 0.6f, t.y - r}, {t.x - r * 0.6f, t.y + r}, {t.x + r, t.y},
                              IM_COL32(255, 255, 255, 200));
    else
      f.dl->AddTriangleFilled({t.x - r, t.y - r * 0.6f}, {t.x + r, t.y - r * 0.6f}, {t.x, t.y + r},
                              IM_COL32(255, 255, 255, 200));
    std::string title = b.node->id + (b.def && b.node->id != b.def->name ? "  (" + b.def->name + ")" : "");
    const ImVec4 title_clip{b.min.x, b.min.y, b.max.x - 4 * zoom, b.min.y + kHeader * zoom};
    f.dl->AddText(title_font, title_size, {b.min.x + 16 * zoom, b.min.y + (kHeader * zoom - title_size) * 0.5f},
                  IM_COL32(255, 255, 255, 255), title.c_str(), nullptr, 0.0f, &title_clip);
    if (ImTextureID image = thumbnail && !folded ? thumbnail(b.node->id) : nullptr) {
      const ImVec2 t1{b.min.x - kThumbnailGap * zoom, b.min.y + kThumbnailHeight * zoom};
      f.dl->AddImage(image, {t1.x - kThumbnailWidth * zoom, b.min.y}, t1);
      f.dl->AddRect({t1.x - kThumbnailWidth * zoom, b.min.y}, t1, IM_COL32(90, 90, 100, 255));
    }
    ImU32 border = err != errors.end() ? IM_COL32(255, 60, 60, 255)
                   : selected          ? IM_COL32(255, 200, 80, 255)
                                       : IM_COL32(90, 90, 100, 255);
    f.dl->AddRect(b.min, b.max, border, 5.0f * zoom, 0, err != errors.end() || selected ? 2.5f : 1.0f);
    if (err != errors.end()) {
      // A badge on the header's corner, readable at any zoom (the problems panel lists it).
      const ImVec2 badge{b.max.x - 2 * zoom, b.min.y + 2 * zoom};
      f.dl->AddCircleFilled(badge, std::max(5.0f, 7.0f * zoom), IM_COL32(230, 40, 40, 255));
      const float bang = std::max(9.0f, title_size);
      f.dl->AddText(title_font, bang, {badge.x - bang * 0.2f, badge.y - bang * 0.5f}, IM_COL32(255, 255, 255, 255),
                    "!");
      std::string msg = err->second.size() > 90 ? err->second.substr(0, 87) + "..." : err->second;
      f.dl->AddText(label_font, label_size, {b.min.x, b.max.y + 3 * zoom}, IM_COL32(255, 110, 110, 255), msg.c_str());
    }
  }
}

// Ports (those that accept the link in hand ringed green, the others dimmed), input labels, the
// selection box.
void NodeCanvas::draw_ports(const Frame& f) const {
  const auto [label_font, label_size] = font(kTextSize * 0.9f);
  for (const auto& p : f.ports) {
    ImU32 col = port_color(p.type);
    float r = kPortRadius * zoom;
    if (drag_ == Drag::Link && p.output != link_start_.output) {
      auto it = checks_.find(key(p));
      if (it != checks_.end()) {
        if (it->second.ok) {
          f.dl->AddCircle(p.pos, r + 4 * zoom, IM_COL32(120, 255, 120, 255), 12, 2.0f);
          r *= 1.3f;
        } else {
          col = (col & 0x00FFFFFF) | (70u << 24);
        }
      }
    }
    if (p.linked || p.output) f.dl->AddCircleFilled(p.pos, r, col);
    else f.dl->AddCircle(p.pos, r, col, 12, 2.0f);
    if (!p.output && !collapsed.count(p.node)) {
      ImU32 text_col = p.param ? IM_COL32(170, 170, 170, 255) : IM_COL32(230, 230, 230, 255);
      f.dl->AddText(label_font, label_size, {p.pos.x + 10 * zoom, p.pos.y - label_size * 0.5f}, text_col,
                    p.name.c_str());
    }
  }
  if (drag_ == Drag::Box)
    f.dl->AddRect(press_, f.mouse, IM_COL32(255, 200, 80, 200)),
        f.dl->AddRectFilled(press_, f.mouse, IM_COL32(255, 200, 80, 30));
}

void NodeCanvas::draw_overview(const Frame& f) const {
  if (f.overview) {
    const ImVec2 o0 = f.origin + vec({f.overview->screen.x0, f.overview->screen.y0}),
                 o1 = f.origin + vec({f.overview->screen.x1, f.overview->screen.y1});
    f.dl->AddRectFilled(o0 - ImVec2{3, 3}, o1 + ImVec2{3, 3}, IM_COL32(10, 10, 14, 220), 3.0f);
    for (const auto& b : f.boxes) {
      const auto p0 = f.overview->to_screen(point(to_canvas(f.origin, b.min))),
                 p1 = f.overview->to_screen(point(to_canvas(f.origin, b.max)));
      ImU32 col = b.def ? (b.def->output == PortType::None ? IM_COL32(160, 80, 80, 255) : port_color(b.def->output))
                        : IM_COL32(200, 0, 0, 255);
      f.dl->AddRectFilled(f.origin + vec(p0), f.origin + vec(p1), (col & 0x00FFFFFF) | (200u << 24));
    }
    const auto v0 = f.overview->to_screen(point(to_canvas(f.origin, f.origin))),
               v1 = f.overview->to_screen(point(to_canvas(f.origin, f.origin + f.size)));
    f.dl->AddRect(f.origin + vec(v0), f.origin + vec(v1), IM_COL32(255, 255, 255, 200), 0.0f, 0, 1.5f);
  }
}

// Tooltips: why a port refuses the link in hand; a node's error and doc.
void NodeCanvas::tooltips(const Frame& f, const std::map<std::string, std::string>& errors) const {
  if (drag_ == Drag::Link && f.port_under) {
    auto it = checks_.find(key(*f.port_under));
    if (it != checks_.end() && !it->second.ok) ImGui::SetTooltip("%s", it->second.reason.c_str());
  } else if (f.port_under && drag_ == Drag::None) {
    ImGui::SetTooltip("%s.%s : %s", f.port_under->node.c_str(), f.port_under->name.c_str(),
                      std::string(port_type_name(f.port_under->type)).c_str());
  } else if (f.box_under && drag_ == Drag::None && f.box_under->def) {
    // A node's type and doc once the mouse rests on it for half a second (at once with an error).
    const std::string& id = f.box_under->node->id;
    const double now = ImGui::GetTime();
    if (id != hover_id_ || ImGui::GetIO().MouseDelta.x != 0 || ImGui::GetIO().MouseDelta.y != 0)
      hover_id_ = id, hover_since_ = now;
    auto err = errors.find(id);
    const std::string& type = f.box_under->node->type;
    if (err != errors.end())
      ImGui::SetTooltip("%s (%s)\n%s\n\n%s", id.c_str(), type.c_str(), f.box_under->def->doc.c_str(),
                        err->second.c_str());
    else if (now - hover_since_ >= 0.5)
      ImGui::SetTooltip("%s (%s)\n%s\n\nF2 renames", id.c_str(), type.c_str(), f.box_under->def->doc.c_str());
  } else {
    hover_id_.clear();
  }
}

void NodeCanvas::node_menu(editor::EditorDocument& doc, CanvasResult& result) {
  const Graph& g = doc.graph();
  if (ImGui::BeginPopup("node_menu")) {
    std::vector<std::string> sel(doc.selection.begin(), doc.selection.end());
    if (ImGui::MenuItem("Duplicate", "Ctrl+D"))
      result.commands.push_back(editor::DuplicateNodes{sel, {40.0, 40.0}, true});
    if (ImGui::MenuItem("Copy", "Ctrl+C")) result.copy = true;
    if (ImGui::MenuItem("Group", "Ctrl+G")) group_edit(doc, false, result);
    if (const Node* n = g.find(context_node_); n && group_of(*n, doc.library())) {
      if (ImGui::MenuItem("Ungroup", "Ctrl+Alt+G")) group_edit(doc, true, result);
      if (n->group && ImGui::MenuItem("Save group as node")) save_popup_.open(n->id);
      if (n->group && ImGui::MenuItem("Enter group", "Tab")) enter_ = n->id;
    }
    if (sel.size() == 1 && ImGui::MenuItem("Rename", "F2")) rename_popup_.open(sel.front());
    if (ImGui::MenuItem("Delete", "Del")) result.commands.push_back(editor::DeleteNodes{sel});
    if (ImGui::MenuItem("Disconnect all")) {
      for (const auto& l : g.links)
        if (doc.selection.count(l.from.node) || doc.selection.count(l.to.node))
          result.commands.push_back(editor::Disconnect{l});
      result.group_label = "disconnect";
    }
    ImGui::EndPopup();
  }
}

void NodeCanvas::add_menu(editor::EditorDocument& doc, CanvasResult& result) {
  if (request_add_menu_) {
    ImGui::OpenPopup("add_node");
    search_[0] = '\0';
    highlight_ = 0;
    request_add_menu_ = false;
  }
  if (!ImGui::BeginPopup("add_node")) return;
  std::vector<const NodeDef*> defs;
  if (add_from_) {
    defs = doc.compatible_node_types(add_from_->type, /*from_input=*/!add_from_->output);
    for (const NodeDef& code : editor::code_menu_entries())  // "Code (sdf)" and co. (model/code_commands.h)
      if (!add_from_->output && code.output == add_from_->type) defs.push_back(&code);
    ImGui::TextDisabled("nodes that fit %s.%s (%s)", add_from_->node.c_str(), add_from_->name.c_str(),
                        std::string(port_type_name(add_from_->type)).c_str());
  } else {
    defs = doc.library().all();
    for (const NodeDef& code : editor::code_menu_entries()) defs.push_back(&code);
    ImGui::TextDisabled("add node");
  }
  // The search box takes the keyboard only after it is drawn: what is typed until then is kept (the
  // key that opened the menu, Space, is not part of a name).
  if (focused_text_field("##search", "type to search; arrows + Enter pick", search_, sizeof search_, search_active_))
    highlight_ = 0;
  std::string filter = search_;
  std::transform(filter.begin(), filter.end(), filter.begin(), ::tolower);
  std::vector<const NodeDef*> shown;
  for (const NodeDef* def : defs) {
    if (def->output == PortType::None) continue;
    if (!filter.empty() && def->name.find(filter) == std::string::npos &&
        def->category.find(filter) == std::string::npos)
      continue;
    shown.push_back(def);
  }
  const int count = static_cast<int>(shown.size());
  bool moved = false;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow)))
    highlight_ = std::min(highlight_ + 1, count - 1), moved = true;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow))) highlight_ = std::max(highlight_ - 1, 0), moved = true;
  highlight_ = std::clamp(highlight_, 0, std::max(0, count - 1));
  std::string category;
  const NodeDef* chosen = nullptr;
  ImGui::BeginChild("##list", {300, 320});
  for (int i = 0; i < count; ++i) {
    const NodeDef* def = shown[i];
    if (def->category != category) {
      category = def->category;
      ImGui::TextColored({0.6f, 0.7f, 1.0f, 1.0f}, "%s", category.c_str());
    }
    if (ImGui::Selectable(("  " + def->name).c_str(), i == highlight_)) chosen = def;
    if (i == highlight_ && moved) ImGui::SetScrollHereY();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", def->doc.c_str());
  }
  ImGui::EndChild();
  if (!chosen && count > 0 &&
      (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
       ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter))))
    chosen = shown[highlight_];
  if (chosen) {
    std::string id = doc.fresh_id(chosen->name);
    editor::AddNode add{chosen->name, {add_at_.x, add_at_.y}, id};
    add.free_space = true;  // where the menu opened, or the nearest place below that is free
    if (editor::make_code_add(*chosen, doc, add)) id = add.id;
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

bool NodeCanvas::hovered() const { return hovered_; }

}  // namespace fx::viewer
