// SPDX-License-Identifier: MIT
#pragma once
// The node canvas: draws the document's graph with ImDrawList and turns mouse and keys into
// commands (imnodes-style: the canvas owns no graph state; the caller applies what it returns).
#include <imgui.h>

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "model/canvas_geometry.h"
#include "model/editor_document.h"
#include "model/group_commands.h"
#include "viewer/fonts.h"
#include "viewer/group_ui.h"

namespace fx::viewer {

struct CanvasResult {
  std::vector<editor::Command> commands;  // applied one undo step each...
  bool merge = false;                     // ...folded into the previous step (drags)
  std::string group_label;                // ...or, when set, all together as one step
  bool seal = false;                      // a drag ended
  std::string message;                    // a refusal to show the user ("cannot link ...")
  bool copy = false;                      // put doc.copy_selection() on the clipboard
  bool reload_library = false;            // a group was saved as a node file: reload first, then apply
  std::string note;                       // a status that is not an error ("saved node type ...")
};

class NodeCanvas {
 public:
  // Draws into the current ImGui window, filling its content region. `errors` maps node ids (or
  // paths inside groups, "hybrid/fold1") to the message shown on them (validation, glslang or
  // driver errors). Inside a group (Tab) it shows the inner graph under a breadcrumb bar and its
  // edits come back as one ReplaceGraph of `doc` each (group_commands.h, GroupScope).
  CanvasResult draw(editor::EditorDocument& doc, const std::map<std::string, std::string>& errors);
  // Where the canvas is in the group hierarchy; the inspector shows the same level.
  editor::GroupScope group;
  void open_add_menu() { request_add_menu_ = true; }
  // Home / View > Frame all nodes, and F over the canvas: the selection (all when none).
  void fit_on_next_draw() { fit_ = Fit::All; }
  void frame_selected_on_next_draw() { fit_ = Fit::Selected; }
  void set_fonts(const CanvasFonts* fonts) { fonts_ = fonts; }
  // The mouse was over the canvas on the last draw (F frames nodes there, the fractal elsewhere).
  bool hovered() const;
  // Collapsed nodes show their title bar only (canvas state, not saved in the graph).
  std::set<std::string> collapsed;
  // Every drivable param as a port row, linked or not (View > Param ports).
  bool show_param_ports = false;
  // Whether this frame's keys are the canvas's: the viewer routes keys to the panel under the
  // mouse (editor/model/key_routing.h).
  bool keys = true;
  // A node's thumbnail (View > Node previews), drawn left of its title; 0 = none. Unset = off.
  std::function<ImTextureID(const std::string& node_id)> thumbnail;
  static constexpr float kThumbnailWidth = 72.0f, kThumbnailHeight = 48.0f, kThumbnailGap = 6.0f;

  ImVec2 scroll{40.0f, 40.0f};
  float zoom = 0.8f;
  static constexpr float kMinZoom = 0.3f, kMaxZoom = 2.5f;

 private:
  enum class Drag { None, Nodes, Link, Box, Pan, Cut, Overview };
  enum class Fit { None, All, Selected };
  struct Port {
    std::string node, name;
    PortType type = PortType::Sdf;
    bool output = false, param = false, linked = false;
    ImVec2 pos;
  };
  struct Box {
    const Node* node = nullptr;
    const NodeDef* def = nullptr;
    ImVec2 min, max;
  };
  // What one draw works from, built by begin_frame.
  struct Frame {
    ImVec2 origin, size, mouse;
    bool hovered = false, focused = false;
    ImDrawList* dl = nullptr;
    std::vector<Box> boxes;
    std::vector<Port> ports;
    const Port* port_under = nullptr;
    const Box* box_under = nullptr;
    const Link* link_under = nullptr;
    bool on_collapse_toggle = false;
    std::optional<editor::Overview> overview;
    bool on_overview = false;
    bool cut_released = false;  // a Ctrl+right cut ended this frame (its release opens no menu)
    const Port* find_port(const std::string& node, const std::string& name, bool output) const;
    std::optional<editor::LinkCurve> link_ends(const Link& l, float zoom) const;
  };
  Drag drag_ = Drag::None;
  Port link_start_;                                     // where a link drag began (output, or input when reversed)
  std::optional<Link> detaching_;                       // the link lifted off an input
  std::map<std::string, editor::ConnectCheck> checks_;  // per "node.port", for the current drag
  ImVec2 press_;
  bool request_add_menu_ = false;
  Fit fit_ = Fit::All;  // a new document shows every node
  const CanvasFonts* fonts_ = nullptr;
  int highlight_ = 0;  // the add menu's keyboard choice
  bool hovered_ = false;
  ImVec2 add_at_;                 // canvas coordinates of the new node
  std::optional<Port> add_from_;  // link dropped on empty space: filter + connect
  char search_[64] = "";
  bool search_active_ = false;  // the search box has the keyboard (focused_text_field)
  std::string context_node_;
  SaveGroupPopup save_popup_;
  RenamePopup rename_popup_;
  mutable std::string hover_id_;  // the node box the mouse rests on, and since when (its tooltip)
  mutable double hover_since_ = 0;
  std::optional<std::string> enter_;  // Tab on a group node: enter it after this frame
  bool leave_ = false;                // Tab / Esc inside a group: up one level after this frame

  ImVec2 to_screen(ImVec2 origin, const std::array<double, 2>& p) const;
  ImVec2 to_canvas(ImVec2 origin, ImVec2 screen) const;
  void layout(const editor::EditorDocument& doc, ImVec2 origin, std::vector<Box>& boxes,
              std::vector<Port>& ports) const;
  static std::string key(const Port& p) { return p.node + "." + p.name; }
  Frame begin_frame(const editor::EditorDocument& doc);
  void overview_input(Frame& f);
  void mouse_input(editor::EditorDocument& doc, Frame& f, CanvasResult& result);
  void key_input(editor::EditorDocument& doc, const Frame& f, CanvasResult& result);
  void draw_links(const Graph& g, const Frame& f) const;
  void draw_nodes(const editor::EditorDocument& doc, const Frame& f,
                  const std::map<std::string, std::string>& errors) const;
  void draw_ports(const Frame& f) const;
  void draw_overview(const Frame& f) const;
  void tooltips(const Frame& f, const std::map<std::string, std::string>& errors) const;
  void node_menu(editor::EditorDocument& doc, CanvasResult& result);
  void add_menu(editor::EditorDocument& doc, CanvasResult& result);
  void apply_fit(const editor::EditorDocument& doc, ImVec2 size);
  std::pair<ImFont*, float> font(float pixels_at_zoom_1) const;
  CanvasResult draw_level(editor::EditorDocument& doc, const std::map<std::string, std::string>& errors);
  void group_keys(const editor::EditorDocument& doc);
  void save_group(editor::EditorDocument& top, CanvasResult& result);
};

ImU32 port_color(PortType type);

}  // namespace fx::viewer
