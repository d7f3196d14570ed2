// SPDX-License-Identifier: MIT
// EditorDocument: commands, undo/redo by graph snapshots, connect rules, clipboard.
#include "model/editor_document.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "fx/graph_io.h"
#include "fx/group.h"
#include "model/canvas_geometry.h"
#include "model/keyframe_edits.h"

namespace fx::editor {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

[[noreturn]] void refuse(const std::string& message) { throw std::invalid_argument(message); }

Node& node_or_throw(Graph& g, const std::string& id) {
  Node* n = g.find(id);
  if (!n) refuse("no node '" + id + "'");
  return *n;
}

std::string join(const std::vector<std::string>& ids) {
  std::string s;
  for (const auto& id : ids) s += (s.empty() ? "" : ",") + id;
  return s;
}

bool has_cycle(const std::vector<Diagnostic>& ds) {
  return std::any_of(ds.begin(), ds.end(), [](const Diagnostic& d) { return d.kind == DiagnosticKind::Cycle; });
}

// Messages quote user text (ids, types); a status line holds one short line.
std::string bounded(std::string s, size_t limit = 200) {
  s = s.substr(0, s.find('\n'));
  if (s.size() > limit) s = s.substr(0, limit - 3) + "...";
  return s;
}

// Fresh ids in O(1) each: the ids in use, and per stem the next suffix to try, so pasting many
// copies of one id does not probe "x_2", "x_3", ... from the start every time.
class IdPool {
 public:
  explicit IdPool(const Graph& g) {
    taken_.reserve(g.nodes.size());
    for (const auto& n : g.nodes) taken_.insert(n.id);
  }
  std::string take(const std::string& base) {
    std::string stem;
    for (char c : base) stem += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
    if (stem.empty() || std::isdigit(static_cast<unsigned char>(stem[0]))) stem = "n_" + stem;
    if (stem.size() > 56) stem.resize(56);
    // A pasted "box_fold_2" continues from "box_fold", not "box_fold_2_2".
    if (auto us = stem.rfind('_');
        us != std::string::npos && us + 1 < stem.size() && std::all_of(stem.begin() + us + 1, stem.end(), ::isdigit))
      if (taken_.count(stem)) stem.resize(us);
    std::string id = stem;
    if (taken_.count(stem)) {
      int& k = next_.try_emplace(stem, 2).first->second;
      do id = stem + "_" + std::to_string(k++);
      while (taken_.count(id));
    }
    taken_.insert(id);
    return id;
  }

 private:
  std::unordered_set<std::string> taken_;
  std::unordered_map<std::string, int> next_;
};

std::vector<Node> copy_nodes(const Graph& g, const std::vector<std::string>& ids, std::vector<Link>& links) {
  std::vector<Node> nodes;
  for (const auto& n : g.nodes)
    if (std::find(ids.begin(), ids.end(), n.id) != ids.end()) nodes.push_back(n);
  for (const auto& l : g.links)
    if (std::find(ids.begin(), ids.end(), l.from.node) != ids.end() &&
        std::find(ids.begin(), ids.end(), l.to.node) != ids.end())
      links.push_back(l);
  return nodes;
}

// A node position to a hundredth of a canvas unit (far below a pixel at any zoom): the canvas's
// float mouse coordinates would otherwise leave 269.1000061035156 in the saved file.
double canvas_units(double v) { return std::round(v * 100.0) / 100.0; }

}  // namespace

std::string command_label(const Command& command) {
  return std::visit(
      Overloaded{
          [](const AddNode& c) { return "add " + c.type; },
          [](const DeleteNodes& c) { return "delete " + join(c.ids); },
          [](const MoveNodes& c) { return "move " + join(c.ids); },
          [](const Connect& c) { return "connect " + c.from.node + " -> " + c.to.node + "." + c.to.port; },
          [](const Disconnect& c) {
            return "disconnect " + c.link.from.node + " -> " + c.link.to.node + "." + c.link.to.port;
          },
          [](const SetParam& c) { return "set " + c.node + "." + c.param; },
          [](const ResetParam& c) { return "reset " + c.node + "." + c.param; },
          [](const DuplicateNodes& c) { return "duplicate " + join(c.ids); },
          [](const Paste&) { return std::string("paste"); },
          [](const SetCamera&) { return std::string("camera"); },
          [](const ReplaceGraph& c) { return c.label; },
          [](const SetAnimation& c) { return c.label; },
          [](const SetGraphInfo&) { return std::string("graph info"); },
          [](const RenameNode& c) { return "rename " + c.from + " to " + c.to; },
      },
      command);
}

std::optional<PortType> param_port_type(const ParamDef& def) {
  switch (def.type) {
    case ParamType::Float:
    case ParamType::Int:
    case ParamType::Bool: return PortType::Float;
    case ParamType::Vec3:
    case ParamType::Color: return PortType::Vec3;
    default: return std::nullopt;
  }
}

std::string first_input_for(const NodeDef& def, PortType type) {
  for (const auto& in : def.inputs)
    if (in.type == type) return in.name;
  for (const auto& p : def.params)
    if (param_port_type(p) == type) return p.name;
  return "";
}

Value param_value(const Node& node, const ParamDef& def) {
  auto it = node.params.find(def.name);
  return it == node.params.end() ? def.default_value : it->second;
}

EditorDocument::EditorDocument(const NodeLibrary& library, Graph graph, std::filesystem::path path)
    : library_(&library), graph_(std::move(graph)), path_(std::move(path)) {}

std::string EditorDocument::fresh_id(const std::string& base) const { return IdPool(graph_).take(base); }

void EditorDocument::select_only(const std::string& id) {
  selection.clear();
  if (!id.empty()) selection.insert(id);
}

ConnectCheck EditorDocument::check_connect(const Endpoint& from, const Endpoint& to) const {
  ConnectCheck result;
  if (from.node == to.node) {
    result.reason = "a node cannot feed itself";
    return result;
  }
  if (!graph_.find(from.node) || !graph_.find(to.node)) {
    result.reason = "no node '" + (graph_.find(from.node) ? to.node : from.node) + "'";
    return result;
  }
  Graph candidate = graph_;
  auto& links = candidate.links;
  for (auto it = links.begin(); it != links.end(); ++it)
    if (it->to == to) {
      if (it->from == from) {
        result.reason = "already linked";
        return result;
      }
      result.replaces = *it;
      links.erase(it);
      break;
    }
  links.push_back({from, to});
  const std::string at = "/links/" + std::to_string(links.size() - 1);
  auto problems = validate_graph(candidate, *library_);
  for (const auto& d : problems)
    if (d.pointer == at || d.pointer.rfind(at + "/", 0) == 0) {
      result.reason = d.message;
      return result;
    }
  if (has_cycle(problems) && !has_cycle(validate_graph(graph_, *library_))) {
    for (const auto& d : problems)
      if (d.kind == DiagnosticKind::Cycle) result.reason = "would make a " + d.message;
    return result;
  }
  result.ok = true;
  return result;
}

std::vector<const NodeDef*> EditorDocument::compatible_node_types(PortType type, bool from_input) const {
  std::vector<const NodeDef*> out;
  for (const NodeDef* def : library_->all()) {
    bool ok = from_input ? def->output == type : !first_input_for(*def, type).empty();
    if (ok) out.push_back(def);
  }
  return out;
}

std::string EditorDocument::copy_selection() const {
  Graph clip;
  clip.title = "fxplorer clipboard";
  std::vector<std::string> ids(selection.begin(), selection.end());
  clip.nodes = copy_nodes(graph_, ids, clip.links);
  return serialize_graph(clip);
}

std::optional<SetCamera> graph_camera(const Graph& graph, const NodeLibrary& library) {
  const Node* render = graph.find(graph.output);
  const NodeDef* def = render ? library.find(render->type) : nullptr;
  const ParamDef* position = def ? def->find_param("camera_position") : nullptr;
  const ParamDef* target = def ? def->find_param("camera_target") : nullptr;
  if (!position || !target) return std::nullopt;
  auto vec3 = [&](const ParamDef& p) {
    auto v = value_components(param_value(*render, p));
    return std::array<double, 3>{v.size() > 0 ? v[0] : 0.0, v.size() > 1 ? v[1] : 0.0, v.size() > 2 ? v[2] : 0.0};
  };
  const ParamDef* up = def->find_param("camera_up");
  return SetCamera{vec3(*position), vec3(*target), up ? vec3(*up) : std::array<double, 3>{0.0, 1.0, 0.0}};
}

void put_camera(Graph& graph, const SetCamera& camera) {
  if (Node* render = graph.find(graph.output)) {
    render->params["camera_position"] = std::vector<double>(camera.position.begin(), camera.position.end());
    render->params["camera_target"] = std::vector<double>(camera.target.begin(), camera.target.end());
  }
}

std::optional<SetCamera> EditorDocument::camera() const { return graph_camera(graph_, *library_); }

Change EditorDocument::apply_one(Graph& g, const Command& command) {
  return std::visit(
      Overloaded{
          [&](const AddNode& c) {
            const NodeDef* def = c.code ? c.code.get() : library_->find(c.type);
            if (!def) refuse("unknown node type '" + c.type + "'");
            if (def->output == PortType::None && !g.output.empty() && g.find(g.output))
              refuse("the graph already has an output node ('" + g.output + "')");
            std::string id = c.id.empty() ? fresh_id(c.type) : c.id;
            if (!is_identifier_safe(id)) refuse("id '" + id + "' is not identifier-safe");
            if (g.find(id)) refuse("a node '" + id + "' already exists");
            g.nodes.push_back({id, c.type, {}, {canvas_units(c.position[0]), canvas_units(c.position[1])}});
            g.nodes.back().group_hash = def->group_hash;  // a library group: the version it was added at
            g.nodes.back().code = c.code;
            if (def->output == PortType::None) g.output = id;
            if (c.free_space) place_pasted(g, {id}, std::nullopt);
            selection = {id};
            return Change::Topology;
          },
          [&](const DeleteNodes& c) {
            for (const auto& id : c.ids) {
              node_or_throw(g, id);
              if (id == g.output) refuse("'" + id + "' is the output node that roots the graph; it cannot be deleted");
            }
            auto gone = [&](const std::string& id) { return std::find(c.ids.begin(), c.ids.end(), id) != c.ids.end(); };
            std::erase_if(g.nodes, [&](const Node& n) { return gone(n.id); });
            std::erase_if(g.links, [&](const Link& l) { return gone(l.from.node) || gone(l.to.node); });
            std::erase_if(g.exposed, [&](const std::string& e) { return gone(e.substr(0, e.find('.'))); });
            if (g.animation)  // their tracks go too: a track of a missing node is an invalid graph
              std::erase_if(g.animation->tracks, [&](const AnimationTrack& t) { return gone(t.node); });
            for (const auto& id : c.ids) selection.erase(id);
            return Change::Topology;
          },
          [&](const MoveNodes& c) {
            for (const auto& id : c.ids) {
              Node& n = node_or_throw(g, id);
              n.position[0] = canvas_units(n.position[0] + c.delta[0]);
              n.position[1] = canvas_units(n.position[1] + c.delta[1]);
            }
            return Change::Layout;
          },
          [&](const Connect& c) {
            ConnectCheck check = check_connect(c.from, c.to);
            if (!check.ok)
              refuse("cannot link " + c.from.node + ".out to " + c.to.node + "." + c.to.port + ": " + check.reason);
            if (check.replaces) std::erase(g.links, *check.replaces);
            g.links.push_back({c.from, c.to});
            return Change::Topology;
          },
          [&](const Disconnect& c) {
            if (std::erase(g.links, c.link) == 0) refuse("no such link");
            return Change::Topology;
          },
          [&](const SetParam& c) {
            Node& n = node_or_throw(g, c.node);
            const NodeDef* def = node_def_of(n, *library_);  // a group's exposed params too
            const ParamDef* p = def ? def->find_param(c.param) : nullptr;
            if (!p) refuse("node '" + c.node + "' has no param '" + c.param + "'");
            Graph probe;
            probe.nodes.push_back(n);
            probe.nodes.back().params = {{c.param, c.value}};
            for (const auto& d : validate_graph(probe, *library_))
              if (d.pointer == "/nodes/0/params/" + c.param) refuse(d.message);
            n.params[c.param] = c.value;
            return Change::Params;
          },
          [&](const ResetParam& c) {
            Node& n = node_or_throw(g, c.node);
            n.params.erase(c.param);
            return Change::Params;
          },
          [&](const DuplicateNodes& c) {
            Graph clip;
            clip.nodes = copy_nodes(g, c.ids, clip.links);
            return apply_one(g, Paste{serialize_graph(clip), c.offset, std::nullopt, c.free_space});
          },
          [&](const Paste& c) { return paste_into(g, c); },
          [&](const SetCamera& c) {
            const auto current = camera();
            if (!current) refuse("the output node has no camera");
            if (current->position == c.position && current->target == c.target) return Change::None;
            apply_one(g,
                      SetParam{g.output, "camera_position", std::vector<double>(c.position.begin(), c.position.end())});
            apply_one(g, SetParam{g.output, "camera_target", std::vector<double>(c.target.begin(), c.target.end())});
            return Change::Camera;
          },
          [&](const ReplaceGraph& c) {
            g = c.graph;
            std::erase_if(selection, [&](const std::string& id) { return !g.find(id); });
            return Change::Topology | Change::Params | Change::Layout;
          },
          [&](const SetAnimation& c) { return apply_animation(g, *library_, c); },
          [&](const SetGraphInfo& c) {
            if (g.title == c.title && g.description == c.description && g.author == c.author) return Change::None;
            g.title = c.title;
            g.description = c.description;
            g.author = c.author;
            return Change::Layout;  // no pixel depends on it
          },
          [&](const RenameNode& c) { return rename_node(g, c); },
      },
      command);
}

Change EditorDocument::rename_node(Graph& g, const RenameNode& c) {
  node_or_throw(g, c.from);
  if (c.to == c.from) return Change::None;
  if (!is_identifier_safe(c.to))
    refuse("'" + c.to + "' is not a node id: 1 to 64 letters, digits and _, not starting with a digit");
  if (g.find(c.to)) refuse("a node '" + c.to + "' already exists");
  std::set<std::pair<std::string, std::string>> known;  // (pointer, message) of problems already there
  for (const auto& d : validate_graph(g, *library_)) known.insert({d.pointer, d.message});
  Graph renamed = g;
  node_or_throw(renamed, c.from).id = c.to;
  for (Link& l : renamed.links) {
    if (l.from.node == c.from) l.from.node = c.to;
    if (l.to.node == c.from) l.to.node = c.to;
  }
  if (renamed.output == c.from) renamed.output = c.to;
  if (renamed.animation)
    for (AnimationTrack& t : renamed.animation->tracks)
      if (t.node == c.from) t.node = c.to;
  for (std::string& e : renamed.exposed)
    if (e.rfind(c.from + ".", 0) == 0) e = c.to + e.substr(c.from.size());
  // Two ids that differ only in runs of _ name the same GLSL identifiers: validate_graph says so.
  for (const auto& d : validate_graph(renamed, *library_))
    if (!known.count({d.pointer, d.message})) refuse("cannot rename: " + d.to_string());
  g = std::move(renamed);
  if (selection.erase(c.from)) selection.insert(c.to);
  return Change::Topology | Change::Layout;  // the uniforms are named after the id
}

// The pasted block centred at `centre` (when given), then moved on to where it overlaps none of
// the nodes that were there (canvas_geometry.h's free_place_offset); positions to a hundredth.
void EditorDocument::place_pasted(Graph& g, const std::set<std::string>& pasted,
                                  const std::optional<std::array<double, 2>>& centre) const {
  std::optional<Rect> block = nodes_bounds(g, *library_, pasted);
  if (!block) return;
  double dx = 0, dy = 0;
  if (centre) {
    dx = (*centre)[0] - 0.5 * (block->x0 + block->x1);
    dy = (*centre)[1] - 0.5 * (block->y0 + block->y1);
  }
  std::vector<Rect> taken;
  for (const Node& n : g.nodes)
    if (!pasted.count(n.id)) taken.push_back(node_rect(n, g, *library_));
  const Rect moved{block->x0 + dx, block->y0 + dy, block->x1 + dx, block->y1 + dy};
  const Point free = free_place_offset(moved, taken);
  for (Node& n : g.nodes)
    if (pasted.count(n.id))
      n.position = {canvas_units(n.position[0] + dx + free.x), canvas_units(n.position[1] + dy + free.y)};
}

// The clipboard goes through the graph reader (every shape problem named by its pointer; nesting
// past kMaxJsonDepth refused while parsing, so nothing recurses on anyone's text) and the
// merged graph through validate_graph: a paste that would add any problem is refused whole.
Change EditorDocument::paste_into(Graph& g, const Paste& c) {
  const std::string not_nodes = "the clipboard does not hold fxplorer nodes";
  if (c.clipboard.size() > kMaxGraphFileBytes) refuse(not_nodes + " (it is larger than a graph file may be)");
  Graph clip;
  try {
    clip = parse_graph_fragment(c.clipboard, "clipboard");
  } catch (const InputError& e) {
    const std::string first = e.diagnostics().empty() ? e.what() : e.diagnostics().front().to_string();
    const bool json = first.find("invalid JSON") == std::string::npos;
    refuse(json ? bounded("cannot paste: " + first) : not_nodes);
  }
  std::set<std::pair<std::string, std::string>> known;  // (pointer, message) of problems already there
  for (const auto& d : validate_graph(g, *library_)) known.insert({d.pointer, d.message});

  IdPool ids(g);
  const bool has_output = !g.output.empty() && g.find(g.output);
  std::map<std::string, std::string> renamed;
  std::set<std::string> left_out;  // a pasted output node when the graph has one
  std::set<std::string> pasted;
  for (size_t i = 0; i < clip.nodes.size(); ++i) {
    Node n = std::move(clip.nodes[i]);
    const NodeDef* def = library_->find(n.type);
    if (def && def->output == PortType::None && has_output) {
      left_out.insert(n.id);
      continue;
    }
    if (renamed.count(n.id) || left_out.count(n.id))
      refuse(bounded("cannot paste: two clipboard nodes have the id '" + n.id + "'"));
    const std::string id = ids.take(n.id.empty() ? n.type : n.id);
    renamed[n.id] = id;
    n.id = id;
    n.position = {n.position[0] + c.offset[0], n.position[1] + c.offset[1]};
    if (def && def->output == PortType::None) g.output = id;
    pasted.insert(id);
    g.nodes.push_back(std::move(n));
  }
  for (size_t k = 0; k < clip.links.size(); ++k) {
    Link l = clip.links[k];
    if (left_out.count(l.from.node) || left_out.count(l.to.node)) continue;  // into the output left out
    auto from = renamed.find(l.from.node), to = renamed.find(l.to.node);
    if (from == renamed.end() || to == renamed.end())
      refuse(bounded("cannot paste: clipboard link /links/" + std::to_string(k) + " names node '" +
                     (from == renamed.end() ? l.from.node : l.to.node) + "', which the clipboard does not hold"));
    g.links.push_back({{from->second, l.from.port}, {to->second, l.to.port}});
  }
  if (pasted.empty()) refuse("nothing to paste");
  if (c.centre_at || c.free_space) place_pasted(g, pasted, c.centre_at);
  for (const auto& d : validate_graph(g, *library_))
    if (!known.count({d.pointer, d.message})) refuse(bounded("cannot paste: " + d.to_string()));
  selection = pasted;
  return Change::Topology;
}

namespace {
std::string merge_key(const Command& command) {
  if (auto* s = std::get_if<SetParam>(&command)) return "param:" + s->node + "." + s->param;
  if (auto* m = std::get_if<MoveNodes>(&command)) return "move:" + join(m->ids);
  if (std::holds_alternative<SetCamera>(command)) return "camera";
  if (auto* a = std::get_if<SetAnimation>(&command)) return a->merge_key;
  if (auto* r = std::get_if<ReplaceGraph>(&command)) return r->merge_key;
  if (std::holds_alternative<SetGraphInfo>(command)) return "graph info";
  return "";
}
}  // namespace

void EditorDocument::push(Step step, bool merge) {
  step.revision = next_revision_++;
  step.selection_after = selection;
  if (merge && !sealed_ && cursor_ == history_.size() && cursor_ > 0 && !step.merge_key.empty() &&
      history_.back().merge_key == step.merge_key) {
    Step& last = history_.back();
    last.after = std::move(step.after);
    last.change = last.change | step.change;
    last.revision = step.revision;
    last.selection_after = step.selection_after;
  } else {
    history_.resize(cursor_);
    history_.push_back(std::move(step));
    cursor_ = history_.size();
  }
  revision_ = history_.back().revision;
  sealed_ = !merge;
}

Change EditorDocument::apply(const Command& command, bool merge) {
  Graph g = graph_;
  auto selection_before = selection;
  Change change;
  try {
    change = apply_one(g, command);
  } catch (...) {
    selection = selection_before;
    throw;
  }
  if (change == Change::None) return change;
  Step step{command_label(command), merge ? merge_key(command) : "", graph_, g, change, {}, 0};
  graph_ = std::move(g);
  push(std::move(step), merge);
  return change;
}

Change EditorDocument::apply_group(const std::vector<Command>& commands, const std::string& label) {
  Graph before = graph_;
  auto selection_before = selection;
  Change change = Change::None;
  try {
    for (const auto& c : commands) {
      Graph g = graph_;
      change = change | apply_one(g, c);
      graph_ = std::move(g);  // later commands (connect) check against the earlier ones' result
    }
  } catch (...) {
    graph_ = std::move(before);
    selection = selection_before;
    throw;
  }
  push({label, "", std::move(before), graph_, change, {}, 0}, false);
  return change;
}

std::string EditorDocument::undo_label() const { return can_undo() ? history_[cursor_ - 1].label : ""; }
std::string EditorDocument::redo_label() const { return can_redo() ? history_[cursor_].label : ""; }

Change EditorDocument::undo() {
  if (!can_undo()) return Change::None;
  Step& s = history_[--cursor_];
  graph_ = s.before;
  std::erase_if(selection, [&](const std::string& id) { return !graph_.find(id); });
  revision_ = cursor_ == 0 ? 0 : history_[cursor_ - 1].revision;
  sealed_ = true;
  return s.change;
}

Change EditorDocument::redo() {
  if (!can_redo()) return Change::None;
  Step& s = history_[cursor_++];
  graph_ = s.after;
  selection = s.selection_after;
  revision_ = s.revision;
  sealed_ = true;
  return s.change;
}

void EditorDocument::save(const std::filesystem::path& path, const std::string& generator) {
  if (!path.empty()) path_ = path;
  if (path_.empty()) throw std::runtime_error("no file name to save to");
  if (!generator.empty()) graph_.generator = generator;  // informational: no undo step, no edit
  save_graph_file(graph_, path_);
  mark_saved();
}

}  // namespace fx::editor
